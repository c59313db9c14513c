"""On-line GLAS (thesis chapter 6): Figure 6.2, and the standard 1-2-AX task against baselines.

1. On the thesis' random stream, with N_e = 100, the agent of Figure 6.1 learns
   from scratch: the normalized fitness F_i of its tree and the N it chose, per
   iteration, over many seeds (Figure 6.2).
2. On the standard generator (with C and Z), GLAS, tabular Q-learning and (with
   torch) a supervised LSTM run in one harness until no greedy error in two
   consecutive epochs of 25 outer loops, or a budget.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from functools import partial
from typing import Any

import numpy as np

from triune.envs import STIMULI
from triune.experiments._glas_online_figures import figure_6_2
from triune.experiments._registry import Check, Context, Outcome, register
from triune.glas import AgentConfig, OnlineAgent, SolutionTree, Walker, tree_text

CHAPTER_5_TREE = SolutionTree([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])
LITERATURE = [
    ("HER (archibrain)", "746 ± 509", "95 of 100"),
    ("DNC (archibrain)", "731 ± 138", "not given"),
    ("LSTM, supervised (archibrain)", "1,566 ± 371", "not given"),
    ("AuGMEnT (archibrain)", "fails", "0"),
]
SETTLES_NEAR = 5
"""Section 6.3: "the algorithm seems to converge around the 5th iteration"."""
THESIS_FIRST_N = 2
"""Section 6.3: "the initial solution has fewer nodes (N = 2 nodes in this case)"."""
THESIS_N = 7
"""Section 6.3: "from iteration 2 onward ... N = 7"."""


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


def holds_rare_contexts(tree: SolutionTree) -> bool:
    """Whether ``tree`` has a node for Y right after A, or for X right after B."""
    a, b, x, y = (STIMULI.index(name) for name in "ABXY")
    return any(
        (s, tree.stimuli[p - 1]) in ((y, a), (x, b))
        for s, p in zip(tree.stimuli[1:], tree.parents[1:], strict=True)
    )


def _median_text(values: list[int | None]) -> str:
    known = [v for v in values if v is not None]
    return f"{statistics.median(known):g}" if known else "never"


def _quartiles(values: list[float]) -> tuple[float, float, float]:
    q = np.percentile(values, [25, 50, 75])
    return float(q[0]), float(q[1]), float(q[2])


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

    by_iteration = [[r["normalized_fitness"][i] for r in runs] for i in range(iterations)]
    median_f = [statistics.median(v) for v in by_iteration]
    final_f = median_f[-1]
    settle = next(i + 1 for i, f in enumerate(median_f) if f >= 0.95 * final_f)
    final_nodes = [r["nodes"][-1] for r in runs]
    like = sum(r["like_chapter_5"] for r in runs)
    accuracy = [r["accuracy"][-1] for r in runs]
    targets = [r["target_accuracy"][-1] for r in runs]
    first_full = [
        next((i + 1 for i, t in enumerate(r["target_accuracy"]) if t == 1.0), None) for r in runs
    ]
    summary_task = {}
    for name, results in task_runs.items():
        loops = [r.loops_to_criterion for r in results if r.reached]
        summary_task[name] = {
            "reached": len(loops),
            "runs": len(results),
            "median_loops": statistics.median(loops) if loops else None,
            "quartiles": _quartiles(loops) if loops else None,
            "mean_loops": float(np.mean(loops)) if loops else None,
            "std_loops": float(np.std(loops)) if loops else None,
            "median_seconds": statistics.median(r.seconds for r in results),
        }
    median_targets = [
        statistics.median(r["target_accuracy"][i] for r in runs) for i in range(iterations)
    ]
    targets_from = next(
        (i + 1 for i in range(iterations) if all(t == 1.0 for t in median_targets[i:])),
        None,
    )
    numbers = {
        "figure_6_2": {
            "seeds": seeds,
            "iterations": iterations,
            "every": 100,
            "median_normalized_fitness": median_f,
            "quartiles_normalized_fitness": [_quartiles(v) for v in by_iteration],
            "median_nodes": [
                statistics.median(r["nodes"][i] for r in runs) for i in range(iterations)
            ],
            "median_target_accuracy": median_targets,
            "targets_right_from_iteration": targets_from,
            "median_positive_share": [
                statistics.median(r["positive_share"][i] for r in runs) for i in range(iterations)
            ],
            "settles_at_iteration": settle,
            "final_nodes": final_nodes,
            "like_chapter_5": like,
            "final_accuracy": accuracy,
            "final_target_accuracy": targets,
            "first_iteration_all_targets_right": first_full,
            "runs": runs,
        },
        "standard_task": {
            "budget_outer_loops": budget,
            "seeds": task_seeds,
            "summary": summary_task,
            "runs": {name: [r.to_json() for r in results] for name, results in task_runs.items()},
        },
    }
    glas = summary_task["GLAS"]
    median_nodes = [statistics.median(r["nodes"][i] for r in runs) for i in range(iterations)]
    share = [statistics.median(r["positive_share"][i] for r in runs) for i in range(iterations)]
    first_accuracy = statistics.median(r["accuracy"][0] for r in runs)
    epsilon = [runs[0]["exploration"][0], runs[0]["exploration"][-1]]
    chapter_5_accuracy = statistics.median(r["chapter_5_accuracy"] for r in runs)
    rare = sum(holds_rare_contexts(SolutionTree.from_json(r["final_tree"])) for r in runs)
    why_f = (
        f"F_i measures how much of the reward in all events so far the tree could claim, and "
        f"no tree can claim more than P_i, the share of positive reward, because it earns only "
        f"the events whose logged action it repeats: P_i rises from {share[0]:.3f} to "
        f"{share[-1]:.3f} (median) as exploration ε falls from {epsilon[0]:g} to {epsilon[1]:g} "
        f"and the early random actions are diluted, and F_i follows ({median_f[0]:.3f} to "
        f"{final_f:.3f}), while the trees answer {first_accuracy:.1%} of a fresh stream right "
        "at iteration 1 (median) and "
        + (
            f"every target from iteration {targets_from} on"
            if targets_from is not None
            else "not yet every target at the last iteration"
        )
        + "; the thesis does not say how its agent explored"
    )
    checks = [
        Check(
            "iteration at which the median F_i reaches 95% of its final value",
            f"about the {SETTLES_NEAR}th (section 6.3)",
            settle,
            abs(settle - SETTLES_NEAR) <= 1,
            f"agrees within one iteration; median F_i {median_f[settle - 1]:.3f} there, "
            f"{final_f:.3f} at iteration {iterations}"
            + ("" if abs(settle - SETTLES_NEAR) <= 1 else f". {why_f}"),
        ),
        Check(
            "iteration from which the median tree answers every target right",
            f"about the {SETTLES_NEAR}th (section 6.3: converges, producing the chapter-5 "
            "solution)",
            "never" if targets_from is None else targets_from,
            targets_from is not None and abs(targets_from - SETTLES_NEAR) <= 1,
            "agrees within one iteration; targets are the stimuli whose correct action is R, the "
            "part of the task that needs memory",
        ),
        Check(
            "N of the first tree (median)",
            THESIS_FIRST_N,
            f"{median_nodes[0]:g}",
            median_nodes[0] == THESIS_FIRST_N,
            "our first iteration sweeps N = 2..9 on the first 100 events and keeps the fittest"
            + (
                f"; there N = {median_nodes[0]:g} is the fittest, and the thesis does not say how "
                "its first N was chosen"
                if median_nodes[0] != THESIS_FIRST_N
                else ""
            ),
        ),
        Check(
            "N from iteration 2 on (median per iteration)",
            f"{THESIS_N} from iteration 2 on",
            ", ".join(f"{n:g}" for n in median_nodes[1:]),
            all(n == THESIS_N for n in median_nodes[1:]),
            f"final trees: median {statistics.median(final_nodes):g} "
            f"(range {min(final_nodes)}–{max(final_nodes)})"
            + (
                f"; ours grow past {THESIS_N} as events accumulate: {rare} of {len(runs)} final "
                "trees hold a node for Y right after A or X right after B, contexts the "
                "chapter-5 tree leaves to its walk"
                if any(n > THESIS_N for n in median_nodes[1:])
                else ""
            ),
        ),
        Check(
            "final trees acting exactly like the chapter-5 tree (2,000 fresh stimuli)",
            "the chapter-5 tree (section 6.3)",
            f"{like} of {len(runs)}",
            like >= len(runs) / 2,
            "agrees when at least half do"
            + (
                f"; ours answer {statistics.median(accuracy):.1%} of a fresh stream right, the "
                f"chapter-5 tree {chapter_5_accuracy:.1%} of the same streams (medians)"
                if like < len(runs) / 2
                else ""
            ),
        ),
        Check(
            "targets the final trees answer right (median)",
            "every target",
            f"{statistics.median(targets):.0%} (all stimuli: {statistics.median(accuracy):.1%})",
            statistics.median(targets) == 1.0,
            "on a fresh stream of 1,000 stimuli; targets are about 3% of the thesis stream, so "
            "answering L to everything is already about 97% right",
            reference_source="ours",
        ),
        Check(
            f"GLAS on the standard task: median outer loops to criterion, seeds reaching it "
            f"within {budget}",
            "at most 500, and 19 of 20",
            f"{glas['median_loops']}, {glas['reached']} of {glas['runs']}",
            bool(
                glas["median_loops"] is not None
                and glas["median_loops"] <= 500
                and glas["reached"] >= 0.95 * glas["runs"]
            ),
            "no greedy error in two consecutive epochs of 25 outer loops",
            reference_source="ours",
        ),
        Check(
            "tabular Q-learning on the current stimulus (no memory)",
            "cannot learn the task (section 5.2)",
            f"{summary_task['Q-learning']['reached']} of "
            f"{summary_task['Q-learning']['runs']} reach it",
            summary_task["Q-learning"]["reached"] == 0,
        ),
    ]
    figures = figure_6_2(context, by_iteration, runs, task_runs, iterations, THESIS_N)
    lines = [
        f"**Figure 6.2.** {len(seeds)} agents learned the thesis' random stream from scratch, "
        f"learning a tree every 100 events for {iterations} iterations. The median normalized "
        f"fitness went from {median_f[0]:.3f} to {final_f:.3f} and was within 5% of its final "
        f"value from iteration {settle} (the thesis: convergence around iteration "
        f"{SETTLES_NEAR}). Each agent first answered every target right at iteration "
        f"{_median_text(first_full)} (median over seeds). The final trees have "
        f"{statistics.median(final_nodes):g} nodes (median; the thesis' has {THESIS_N}), "
        f"{like} of {len(runs)} act exactly like the chapter-5 tree, and answer "
        f"{statistics.median(accuracy):.1%} of a fresh stream correctly (the chapter-5 tree: "
        f"{chapter_5_accuracy:.1%}).",
        "",
        f"What F_i shows: {why_f}.",
        "",
        f"**The standard task** (outer loops of a digit and 1–4 pairs with C and Z; criterion: no "
        f"greedy error in two consecutive epochs of 25 outer loops; budget {budget} outer loops; "
        f"seeds {task_seeds[0]}–{task_seeds[-1]}):",
        "",
        "| learner | reached | outer loops to criterion: median (quartiles) | mean ± sd "
        "| median seconds |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, s in summary_task.items():
        quart = (
            "never reached"
            if s["quartiles"] is None
            else f"{s['median_loops']:g} ({s['quartiles'][0]:g}–{s['quartiles'][2]:g})"
        )
        mean = (
            "never reached"
            if s["mean_loops"] is None
            else f"{s['mean_loops']:.0f} ± {s['std_loops']:.0f}"
        )
        lines.append(
            f"| {name} | {s['reached']} of {s['runs']} | {quart} | {mean} "
            f"| {s['median_seconds']:.1f} |"
        )
    if "LSTM (supervised)" not in summary_task:
        lines += [
            "",
            "The LSTM baseline needs torch (`pip install 'triune[baselines]'`); it was not run.",
        ]
    lines += [
        "",
        "Figures reported for re-implementations in the archibrain project (Martinolli, "
        "Gerstner and Gilra), not run here: archibrain resets memory between outer loops and "
        "trains its LSTM with supervision, as our LSTM does.",
        "",
        "| learner | outer loops to criterion | succeeding runs |",
        "|---|---:|---:|",
    ]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in LITERATURE]
    best = runs[0]
    lines += [
        "",
        f"The final tree of seed {best['seed']}:",
        "",
        "```",
        tree_text(
            SolutionTree.from_json(best["final_tree"]).with_names(list("U12ABXY"), list("ILR"))
        ),
        "```",
    ]
    return Outcome(summary="\n".join(lines), numbers=numbers, figures=figures, checks=checks)
