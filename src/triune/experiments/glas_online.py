"""On-line GLAS (thesis chapter 6): Figure 6.2, and the standard 1-2-AX task against baselines.

1. On the thesis' random stream, with N_e = 100, the agent of Figure 6.1 learns
   from scratch: the normalized fitness F_i of its tree and the N it chose, per
   iteration, over many seeds (Figure 6.2).
2. On the standard generator (with C and Z), GLAS, tabular Q-learning and (with
   torch) a supervised LSTM run in one harness until no greedy error in two
   consecutive epochs of 25 outer loops, or a budget.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import Any

import numpy as np

from triune.experiments._glas_online_figures import figure_6_2
from triune.experiments._glas_online_report import (
    CHAPTER_5_TREE,
    THESIS_N,
    aggregate,
    judge,
    numbers,
    write,
)
from triune.experiments._registry import Context, Outcome, register
from triune.glas import AgentConfig, OnlineAgent, SolutionTree, Walker


def behaves_like_chapter_5(tree: SolutionTree, seed: int, stimuli: int = 2000) -> bool:
    """Whether ``tree`` chooses the same actions as the chapter-5 tree on a fresh thesis stream."""
    from triune.envs.onetwoax import OneTwoAXEnv  # the extra gym

    env = OneTwoAXEnv("thesis", episode_length=stimuli)
    observation, _ = env.reset(seed=seed)
    ours, theirs = Walker(tree, 7), Walker(CHAPTER_5_TREE, 7)
    for _ in range(stimuli):
        s = int(observation)
        if ours.step(s) != theirs.step(s):
            return False
        observation, _, terminated, truncated, _ = env.step(1)
        if terminated or truncated:
            break
    return True


def positive_share(events: list[tuple[int, int, float]], count: int) -> float:
    """P = Σ r⁺ / Σ |r| over the first ``count`` events: the most F_i can be.

    f_i = ρ − (N + 1) + n_start / (N + 1) < ρ ≤ Σ r⁺, since a tree earns only the rewards of the
    events whose logged action it repeats; so F_i = f_i / Σ |r| < P. In 1-2-AX a positive
    reward means the logged action was correct.
    """
    rewards = np.asarray([r for _, _, r in events[:count]], dtype=np.float64)
    total = float(np.abs(rewards).sum())
    return float(rewards[rewards > 0].sum() / total) if total else 0.0


def figure_6_2_run(seed: int, iterations: int) -> dict[str, Any]:
    """One agent on the thesis stream for ``iterations`` learning iterations."""
    from triune.envs.onetwoax import OneTwoAXEnv  # the extra gym

    agent = OnlineAgent(OneTwoAXEnv("thesis", episode_length=10**9), AgentConfig(seed=seed))
    rows = [i for i in agent.iterate(iterations)]
    final = rows[-1].tree
    events = agent.mind.memory("sequence").info
    chapter_5 = agent.accuracies(CHAPTER_5_TREE)
    return {
        "seed": seed,
        "normalized_fitness": [r.normalized_fitness for r in rows],
        "nodes": [r.nodes for r in rows],
        "exploration": [r.exploration for r in rows],
        "accuracy": [r.accuracy for r in rows],
        "target_accuracy": [r.target_accuracy for r in rows],
        "seconds": [r.seconds for r in rows],
        "positive_share": [positive_share(events, r.events) for r in rows],
        "chapter_5_accuracy": chapter_5[0],
        "chapter_5_target_accuracy": chapter_5[1],
        "final_tree": final.to_json(),
        "like_chapter_5": behaves_like_chapter_5(final, 10_000 + seed),
    }


FIGURE_6_2 = "Figure 6.2"
"""The name of a run of Figure 6.2's agent among the runs of the learners."""


def _contend(
    contenders: dict[str, Callable[[int, int], Any]],
    budget: int,
    iterations: int,
    item: tuple[str, int],
) -> Any:
    """One run: Figure 6.2's agent, or a learner on the standard task (picklable)."""
    name, seed = item
    if name == FIGURE_6_2:
        return figure_6_2_run(seed, iterations)
    return contenders[name](seed, budget)


@register(
    "glas-online",
    title="On-line GLAS learning 1-2-AX from scratch, and against baselines",
    reproduces="Figure 6.2, section 6.3; the standard 1-2-AX task of the PBWM literature",
    extras=("gym",),
)
def run(context: Context) -> Outcome:
    """Figure 6.2 over seeds, then the standard task for GLAS and the baselines."""
    from triune.baselines import learners

    seeds = [context.seed + i for i in range(3 if context.quick else 20)]
    iterations = 8 if context.quick else 15
    budget = 400 if context.quick else 3000
    task_seeds = seeds[:2] if context.quick else seeds
    contenders = learners()
    # One map for every run, the longest kinds first (the LSTM's, then Figure 6.2's agents,
    # then the other learners'), so that no process waits at a barrier between kinds.
    names = list(reversed(contenders))
    items: list[tuple[str, int]] = [(names[0], s) for s in task_seeds]
    items += [(FIGURE_6_2, s) for s in seeds]
    items += [(name, s) for name in names[1:] for s in task_seeds]
    with context.progress.task(
        f"Figure 6.2 ({len(seeds)} agents) and the standard task ({len(contenders)} learners × "
        f"{len(task_seeds)} seeds)",
        total=len(items),
    ) as task:
        results = context.map(partial(_contend, contenders, budget, iterations), items, task)
    runs = [r for (name, _), r in zip(items, results, strict=True) if name == FIGURE_6_2]
    task_runs: dict[str, list[Any]] = {name: [] for name in contenders}
    for (name, _), result in zip(items, results, strict=True):
        if name != FIGURE_6_2:
            task_runs[name].append(result)

    totals = aggregate(runs, task_runs, iterations)
    figures = figure_6_2(context, totals.by_iteration, runs, task_runs, iterations, THESIS_N)
    summary = write(totals, seeds, budget, task_seeds)
    return Outcome(
        summary=summary,
        numbers=numbers(totals, seeds, budget, task_seeds),
        figures=figures,
        checks=judge(totals, budget),
    )
