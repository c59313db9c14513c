"""On-line GLAS on tasks it has never seen, against the supervised LSTM on the same seeds.

The thesis asks, as future work, how GLAS scales and generalizes. Here the agent of
chapter 6, with its default settings, learns 1-2-AX with up to 1, 2, 4 (the standard task) and
8 inner pairs an outer loop, AX-CPT, and 1-2-3-AX (a third digit, under which C then Z is the
target), each until no greedy error in two consecutive epochs of 25 outer loops, or a budget.
The supervised LSTM runs in the same harness on the same seeds, and so does GLAS with the
resetting walk (an intermediate node seeing a stimulus none of its children holds moves on as
an end node does).

Then four discrete memory tasks of popgym 1.0.7 (easy): RepeatPrevious, RepeatFirst,
CountRecall and Autoencode, scored by the suite's own rewards (an episode's return lies in
[-1, 1]); they give no labels, so the LSTM learns from the reward (REINFORCE), and a random
policy gives the floor. Runs only when named.
"""

from __future__ import annotations

import statistics
from functools import partial
from typing import TYPE_CHECKING, Any

from triune.experiments._registry import Check, Context, Outcome, register
from triune.experiments.glas_strong import RESETTING, contenders, median_or_none, never_text

if TYPE_CHECKING:  # the extras are imported inside the runs, so that listing needs none
    from triune.baselines import EpisodicLearner

TASKS = {
    "1-2-AX, 1 inner loop": ("OneTwoAXLoopsEnv", {"inner_loops": 1}),
    "1-2-AX, 1-2 inner loops": ("OneTwoAXLoopsEnv", {"inner_loops": 2}),
    "1-2-AX, 1-4 inner loops (standard)": ("OneTwoAXLoopsEnv", {"inner_loops": 4}),
    "1-2-AX, 1-8 inner loops": ("OneTwoAXLoopsEnv", {"inner_loops": 8}),
    "AX-CPT": ("AXCPTEnv", {}),
    "1-2-3-AX": ("OneTwoThreeAXEnv", {}),
}
"""Each task: the environment class of :mod:`triune.envs` and its options."""
LEARNERS = ("GLAS", RESETTING, "LSTM")
POPGYM = {
    "RepeatPrevious": "popgym-RepeatPreviousEasy-v0",
    "RepeatFirst": "popgym-RepeatFirstEasy-v0",
    "CountRecall": "popgym-CountRecallEasy-v0",
    "Autoencode": "popgym-AutoencodeEasy-v0",
}
"""popgym's easy discrete memory tasks, by name."""
SOLVED = 0.9
"""A popgym task is solved when the score (mean return of the last episodes) reaches this."""


def make_env(kind: str, options: dict[str, Any]) -> Any:
    """The task's environment, in episodes that do not end (epochs are counted in ``info``)."""
    import triune.envs

    return getattr(triune.envs, kind)(**options, outer_loops=25, epochs=10**9)


def _run(item: tuple[str, str, int, int]) -> Any:
    """One learner on one task from one seed (picklable, for the context's processes)."""
    learner, task, budget, seed = item
    kind, options = TASKS[task]
    return contenders()[learner](seed, budget, "standard", partial(make_env, kind, options))


@register(
    "glas-tasks",
    title="On-line GLAS on 1-2-AX variants, AX-CPT and 1-2-3-AX, against the LSTM",
    reproduces="the thesis' future work: GLAS' scalability and generalization",
    extras=("gym", "baselines", "popgym"),
    named_only=True,
)
def run(context: Context) -> Outcome:
    """Every task, both learners, the same seeds."""
    from triune.baselines import EPISODIC_LEARNERS

    seeds = [context.seed + i for i in range(1 if context.quick else 10)]
    budget = 300 if context.quick else 2000
    items = [(learner, task, budget, s) for learner in LEARNERS for task in TASKS for s in seeds]
    episodes = 10 if context.quick else 100
    pop_seeds = seeds[:1] if context.quick else seeds[:5]
    pop_items: list[tuple[EpisodicLearner, str, int, int]] = [
        (learner, task, s, episodes)
        for learner in EPISODIC_LEARNERS
        for task in POPGYM.values()
        for s in pop_seeds
    ]
    with context.progress.task(
        f"{len(TASKS)} tasks × {len(LEARNERS)} learners × {len(seeds)} seeds, then "
        f"{len(POPGYM)} popgym tasks × {len(EPISODIC_LEARNERS)} learners × {len(pop_seeds)} seeds",
        total=len(items) + len(pop_items),
    ) as task_bar:
        popgym_results = context.map(_run_popgym, pop_items, task_bar)
        results = context.map(_run, items, task_bar)
    popgym = _popgym_table(popgym_results)
    table = _task_table(items, results, len(seeds))
    failed = [t for t in TASKS if table[t]["GLAS"]["reached"] == 0]
    checks = _checks(table, popgym, len(seeds), budget, episodes)
    return Outcome(
        _summary(table, seeds, budget, failed, context.quick)
        + "\n\n"
        + _popgym_summary(popgym, pop_seeds, episodes),
        {
            "seeds": seeds,
            "budget_outer_loops": budget,
            "tasks": table,
            "popgym": {"seeds": pop_seeds, "episodes": episodes, "tasks": popgym},
        },
        [],
        checks,
    )


def _task_table(
    items: list[tuple[str, str, int, int]], results: list[Any], per: int
) -> dict[str, dict[str, dict[str, Any]]]:
    """Each task's row for each learner, from the runs of ``per`` seeds each, in order."""
    table: dict[str, dict[str, dict[str, Any]]] = {task: {} for task in TASKS}
    firsts = items[::per]  # one (learner, task) a chunk of seeds
    for (learner, task, _, _), result in zip(firsts, _chunks(results, per), strict=True):
        loops = [r.loops_to_criterion for r in result if r.reached]
        nodes = [r.nodes for r in result if r.nodes is not None]
        table[task][learner] = {
            "reached": len(loops),
            "runs": len(result),
            "median_loops": median_or_none(loops),
            "loops": [r.loops_to_criterion for r in result],
            "median_seconds": statistics.median(r.seconds for r in result),
            "median_nodes": median_or_none(nodes),
            "nodes": [r.nodes for r in result],
        }
    return table


def _checks(
    table: dict[str, dict[str, dict[str, Any]]],
    popgym: dict[str, dict[str, dict[str, Any]]],
    seed_count: int,
    budget: int,
    episodes: int,
) -> list[Check]:
    """Every task learned from every seed, the standard task as in glas-online, popgym."""
    from triune.baselines import SCORED

    solved = [t for t in TASKS if table[t]["GLAS"]["reached"] == seed_count]
    solved_resetting = [t for t in TASKS if table[t][RESETTING]["reached"] == seed_count]
    unsolved = [t for t in TASKS if t not in solved]
    standard = table["1-2-AX, 1-4 inner loops (standard)"]["GLAS"]
    checks = [
        Check(
            "tasks GLAS learns from every seed within the budget",
            f"all {len(TASKS)}",
            f"{len(solved)} of {len(TASKS)}"
            + (f" (not: {'; '.join(unsolved)})" if unsolved else ""),
            len(solved) == len(TASKS),
            f"no greedy error in two consecutive epochs of 25 outer loops, within {budget:,}",
            reference_source="ours",
        ),
        Check(
            f"tasks {RESETTING} learns from every seed within the budget",
            f"all {len(TASKS)}",
            f"{len(solved_resetting)} of {len(TASKS)}"
            + (
                f" (not: {'; '.join(t for t in TASKS if t not in solved_resetting)})"
                if len(solved_resetting) < len(TASKS)
                else ""
            ),
            len(solved_resetting) == len(TASKS),
            "as for the published walk",
            reference_source="ours",
        ),
        Check(
            "GLAS on the standard task, as in glas-online (median outer loops)",
            "at most 500",
            never_text(standard["median_loops"]),
            standard["median_loops"] is not None and standard["median_loops"] <= 500,
            "the same harness and seeds as the experiment glas-online's standard task",
            reference_source="ours",
        ),
    ]
    beaten = [
        n
        for n, row in popgym.items()
        if row["GLAS"]["median_score"] > row["random"]["median_score"]
    ]
    solved_popgym = [n for n, row in popgym.items() if row["GLAS"]["median_score"] >= SOLVED]
    checks.append(
        Check(
            "popgym tasks on which GLAS scores above the random policy (median over seeds)",
            f"all {len(POPGYM)}",
            f"{len(beaten)} of {len(POPGYM)}" + (f" ({', '.join(beaten)})" if beaten else ""),
            len(beaten) == len(POPGYM),
            f"the mean return of the last {SCORED} of {episodes} episodes; "
            f"solved (at least {SOLVED}): {', '.join(solved_popgym) or 'none'}",
            reference_source="ours",
        )
    )
    return checks


def _run_popgym(item: tuple[EpisodicLearner, str, int, int]) -> Any:
    """One learner on one popgym task from one seed (picklable, for the processes)."""
    from triune.baselines import run_episodes

    learner, task, seed, episodes = item
    return run_episodes(learner, task, seed, episodes)


def _popgym_table(results: list[Any]) -> dict[str, dict[str, dict[str, Any]]]:
    names = {task: name for name, task in POPGYM.items()}
    table: dict[str, dict[str, dict[str, Any]]] = {name: {} for name in POPGYM}
    grouped: dict[tuple[str, str], list[Any]] = {}
    for r in results:
        grouped.setdefault((names[r.task], r.learner), []).append(r)
    for (name, learner), runs in grouped.items():
        nodes = [r.nodes for r in runs if r.nodes is not None]
        table[name][learner] = {
            "scores": [r.score for r in runs],
            "median_score": float(statistics.median(r.score for r in runs)),
            "first_return": float(statistics.median(r.returns[0] for r in runs)),
            "median_seconds": statistics.median(r.seconds for r in runs),
            "median_nodes": median_or_none(nodes),
        }
    return table


def _popgym_summary(
    table: dict[str, dict[str, dict[str, Any]]], seeds: list[int], episodes: int
) -> str:
    from triune.baselines import SCORED

    lines = [
        f"**popgym (easy).** {len(seeds)} seed(s), {episodes} episodes each; the score is the "
        f"mean return of the last {SCORED} episodes (the suite's own rewards; 1 is every answer "
        "right), medians over seeds.",
        "",
        "| task | GLAS | GLAS tree nodes | GLAS, resetting walk | its tree nodes "
        "| LSTM from reward | random |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name, row in table.items():
        glas, resetting = row["GLAS"], row[RESETTING]
        lines.append(
            f"| {name} | {glas['median_score']:.3f} | {never_text(glas['median_nodes'])} | "
            f"{resetting['median_score']:.3f} | {never_text(resetting['median_nodes'])} | "
            f"{row['LSTM (reward)']['median_score']:.3f} | "
            f"{row['random']['median_score']:.3f} |"
        )
    solved = [name for name, row in table.items() if row["GLAS"]["median_score"] >= SOLVED]
    lines += [
        "",
        f"GLAS solves (a score of at least {SOLVED}): {', '.join(solved) or 'none of them'}.",
    ]
    return "\n".join(lines)


def _chunks(values: list[Any], size: int) -> list[list[Any]]:
    return [values[i : i + size] for i in range(0, len(values), size)]


def _summary(
    table: dict[str, dict[str, dict[str, Any]]],
    seeds: list[int],
    budget: int,
    failed: list[str],
    quick: bool,
) -> str:
    lines = [
        f"On-line GLAS (default settings: the published walk), GLAS with the resetting walk and "
        f"the supervised LSTM, {len(seeds)} seeds each, until no greedy error in two consecutive "
        f"epochs of 25 outer loops or {budget:,} outer loops. Each cell: the seeds that met it, "
        "the median outer loops over them, and for GLAS the median tree nodes.",
        "",
        "| task | GLAS | GLAS, resetting walk | LSTM | GLAS median s | LSTM median s |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for task, row in table.items():
        g, lstm = row["GLAS"], row["LSTM"]
        cells = [
            f"{r['reached']} of {r['runs']}, {never_text(r['median_loops'])}"
            + (f", N {never_text(r['median_nodes'])}" if r["median_nodes"] is not None else "")
            for r in (g, row[RESETTING], lstm)
        ]
        lines.append(
            f"| {task} | {' | '.join(cells)} | {g['median_seconds']:.1f} | "
            f"{lstm['median_seconds']:.1f} |"
        )
    if failed:
        lines += ["", f"GLAS met the criterion from no seed on: {'; '.join(failed)}."]
    if quick:
        lines += ["", "This is the quick configuration: 1 seed and a budget of 300 outer loops."]
    return "\n".join(lines)
