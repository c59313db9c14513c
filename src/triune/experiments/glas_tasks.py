"""On-line GLAS on tasks it has never seen, against the supervised LSTM on the same seeds.

The thesis asks, as future work, how GLAS scales and generalizes. Here the agent of
chapter 6, with its default settings, learns 1-2-AX with up to 1, 2, 4 (the standard task) and
8 inner pairs an outer loop, AX-CPT, and 1-2-3-AX (a third digit, under which C then Z is the
target), each until no greedy error in two consecutive epochs of 25 outer loops, or a budget.
The supervised LSTM runs in the same harness on the same seeds. Runs only when named.
"""

from __future__ import annotations

import statistics
from functools import partial
from typing import Any

from triune.experiments._registry import Check, Context, Outcome, register

TASKS = {
    "1-2-AX, 1 inner loop": ("OneTwoAXLoopsEnv", {"inner_loops": 1}),
    "1-2-AX, 1-2 inner loops": ("OneTwoAXLoopsEnv", {"inner_loops": 2}),
    "1-2-AX, 1-4 inner loops (standard)": ("OneTwoAXLoopsEnv", {"inner_loops": 4}),
    "1-2-AX, 1-8 inner loops": ("OneTwoAXLoopsEnv", {"inner_loops": 8}),
    "AX-CPT": ("AXCPTEnv", {}),
    "1-2-3-AX": ("OneTwoThreeAXEnv", {}),
}
"""Each task: the environment class of :mod:`triune.envs` and its options."""
LEARNERS = ("GLAS", "LSTM")


def make_env(kind: str, options: dict[str, Any]) -> Any:
    """The task's environment, in episodes that do not end (epochs are counted in ``info``)."""
    import triune.envs

    return getattr(triune.envs, kind)(**options, outer_loops=25, epochs=10**9)


def _run(item: tuple[str, str, int, int]) -> Any:
    """One learner on one task from one seed (picklable, for the context's processes)."""
    from triune.baselines import run_glas, run_lstm

    learner, task, budget, seed = item
    kind, options = TASKS[task]
    env = partial(make_env, kind, options)
    return (run_glas if learner == "GLAS" else run_lstm)(seed, budget, "standard", env)


def _median(values: list[float]) -> float | None:
    return float(statistics.median(values)) if values else None


def _text(value: float | None) -> str:
    return "never" if value is None else f"{value:g}"


@register(
    "glas-tasks",
    title="On-line GLAS on 1-2-AX variants, AX-CPT and 1-2-3-AX, against the LSTM",
    reproduces="the thesis' future work: GLAS' scalability and generalization",
    extras=("gym", "baselines"),
    named_only=True,
)
def run(context: Context) -> Outcome:
    """Every task, both learners, the same seeds."""
    seeds = [context.seed + i for i in range(1 if context.quick else 10)]
    budget = 300 if context.quick else 2000
    items = [(learner, task, budget, s) for learner in LEARNERS for task in TASKS for s in seeds]
    with context.progress.task(
        f"{len(TASKS)} tasks × {len(LEARNERS)} learners × {len(seeds)} seeds", total=len(items)
    ) as task_bar:
        results = context.map(_run, items, task_bar.advance)
    table: dict[str, dict[str, dict[str, Any]]] = {task: {} for task in TASKS}
    firsts = items[:: len(seeds)]  # one (learner, task) a chunk of seeds
    for (learner, task, _, _), result in zip(firsts, _chunks(results, len(seeds)), strict=True):
        loops = [r.loops_to_criterion for r in result if r.reached]
        nodes = [r.nodes for r in result if r.nodes is not None]
        table[task][learner] = {
            "reached": len(loops),
            "runs": len(result),
            "median_loops": _median(loops),
            "loops": [r.loops_to_criterion for r in result],
            "median_seconds": statistics.median(r.seconds for r in result),
            "median_nodes": _median(nodes),
            "nodes": [r.nodes for r in result],
        }
    solved = [t for t in TASKS if table[t]["GLAS"]["reached"] == len(seeds)]
    unsolved = [t for t in TASKS if t not in solved]
    failed = [t for t in TASKS if table[t]["GLAS"]["reached"] == 0]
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
            "GLAS on the standard task, as in glas-online (median outer loops)",
            "at most 500",
            _text(standard["median_loops"]),
            standard["median_loops"] is not None and standard["median_loops"] <= 500,
            "the same harness and seeds as the experiment glas-online's standard task",
            reference_source="ours",
        ),
    ]
    return Outcome(
        _summary(table, seeds, budget, failed, context.quick),
        {"seeds": seeds, "budget_outer_loops": budget, "tasks": table},
        [],
        checks,
    )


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
        f"On-line GLAS (default settings) and the supervised LSTM, {len(seeds)} seeds each, "
        f"until no greedy error in two consecutive epochs of 25 outer loops or {budget:,} outer "
        "loops.",
        "",
        "| task | GLAS met it | GLAS median outer loops | GLAS median tree nodes | GLAS median s "
        "| LSTM met it | LSTM median outer loops | LSTM median s |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for task, row in table.items():
        g, lstm = row["GLAS"], row["LSTM"]
        lines.append(
            f"| {task} | {g['reached']} of {g['runs']} | {_text(g['median_loops'])} | "
            f"{_text(g['median_nodes'])} | {g['median_seconds']:.1f} | "
            f"{lstm['reached']} of {lstm['runs']} | {_text(lstm['median_loops'])} | "
            f"{lstm['median_seconds']:.1f} |"
        )
    if failed:
        lines += ["", f"GLAS met the criterion from no seed on: {'; '.join(failed)}."]
    if quick:
        lines += ["", "This is the quick configuration: 1 seed and a budget of 300 outer loops."]
    return "\n".join(lines)
