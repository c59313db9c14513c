"""On-line GLAS's report (Figure 6.2, the standard task): aggregate the runs, judge, write.

The runs are gathered by :mod:`triune.experiments.glas_online`; here they are summed up as
data (:func:`aggregate`, :func:`numbers`), set against the thesis (:func:`judge`) and told in
words (:func:`write`), each from the numbers alone.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Any

import numpy as np

from triune.envs import STIMULI
from triune.experiments._registry import Check
from triune.glas import SolutionTree, tree_text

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


@dataclass(frozen=True)
class Aggregate:
    """What the runs of Figure 6.2's agents and of the standard task's learners add up to."""

    runs: list[dict[str, Any]]
    task_runs: dict[str, list[Any]]
    iterations: int
    by_iteration: list[list[float]]
    median_f: list[float]
    final_f: float
    settle: int
    final_nodes: list[int]
    like: int
    accuracy: list[float]
    targets: list[float]
    first_full: list[int | None]
    summary_task: dict[str, dict[str, Any]]
    median_targets: list[float]
    targets_from: int | None
    median_nodes: list[float]
    share: list[float]
    first_accuracy: float
    epsilon: list[float]
    chapter_5_accuracy: float
    rare: int


def aggregate(
    runs: list[dict[str, Any]], task_runs: dict[str, list[Any]], iterations: int
) -> Aggregate:
    """The medians, quartiles and counts of the runs, per iteration and per learner."""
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
    median_nodes = [statistics.median(r["nodes"][i] for r in runs) for i in range(iterations)]
    share = [statistics.median(r["positive_share"][i] for r in runs) for i in range(iterations)]
    first_accuracy = statistics.median(r["accuracy"][0] for r in runs)
    epsilon = [runs[0]["exploration"][0], runs[0]["exploration"][-1]]
    chapter_5_accuracy = statistics.median(r["chapter_5_accuracy"] for r in runs)
    rare = sum(holds_rare_contexts(SolutionTree.from_json(r["final_tree"])) for r in runs)
    return Aggregate(
        runs=runs,
        task_runs=task_runs,
        iterations=iterations,
        by_iteration=by_iteration,
        median_f=median_f,
        final_f=final_f,
        settle=settle,
        final_nodes=final_nodes,
        like=like,
        accuracy=accuracy,
        targets=targets,
        first_full=first_full,
        summary_task=summary_task,
        median_targets=median_targets,
        targets_from=targets_from,
        median_nodes=median_nodes,
        share=share,
        first_accuracy=first_accuracy,
        epsilon=epsilon,
        chapter_5_accuracy=chapter_5_accuracy,
        rare=rare,
    )


def numbers(a: Aggregate, seeds: list[int], budget: int, task_seeds: list[int]) -> dict[str, Any]:
    """Every number of the report, as ``results.json`` holds it."""
    runs, task_runs, iterations, by_iteration = a.runs, a.task_runs, a.iterations, a.by_iteration
    median_f, settle, final_nodes, like = a.median_f, a.settle, a.final_nodes, a.like
    accuracy, targets, first_full, summary_task = (
        a.accuracy,
        a.targets,
        a.first_full,
        a.summary_task,
    )
    median_targets, targets_from, median_nodes, share = (
        a.median_targets,
        a.targets_from,
        a.median_nodes,
        a.share,
    )
    return {
        "literature": [list(row) for row in LITERATURE],
        "figure_6_2": {
            "seeds": seeds,
            "iterations": iterations,
            "every": 100,
            "median_normalized_fitness": median_f,
            "quartiles_normalized_fitness": [_quartiles(v) for v in by_iteration],
            "median_nodes": median_nodes,
            "median_target_accuracy": median_targets,
            "targets_right_from_iteration": targets_from,
            "median_positive_share": share,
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


def fitness_explained(a: Aggregate) -> str:
    """Why the normalized fitness F_i rises as it does, in words from the numbers."""
    median_f, final_f, targets_from, share = a.median_f, a.final_f, a.targets_from, a.share
    first_accuracy, epsilon = a.first_accuracy, a.epsilon
    return (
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


def judge(a: Aggregate, budget: int) -> list[Check]:
    """The report's checks against the thesis (and our own targets)."""
    return [*_figure_checks(a), *_task_checks(a, budget)]


def _figure_checks(a: Aggregate) -> list[Check]:
    """Figure 6.2's checks against section 6.3."""
    runs, iterations, median_f, final_f = a.runs, a.iterations, a.median_f, a.final_f
    settle, final_nodes, like, accuracy = a.settle, a.final_nodes, a.like, a.accuracy
    targets, targets_from, median_nodes = a.targets, a.targets_from, a.median_nodes
    chapter_5_accuracy, rare = a.chapter_5_accuracy, a.rare
    why_f = fitness_explained(a)
    return [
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
    ]


def _task_checks(a: Aggregate, budget: int) -> list[Check]:
    """The standard task's checks: GLAS within our budget, Q-learning unable to learn it."""
    summary_task = a.summary_task
    glas = summary_task["GLAS"]
    return [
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


def write(a: Aggregate, seeds: list[int], budget: int, task_seeds: list[int]) -> str:
    """The report's prose, from the numbers."""
    runs, iterations, median_f, final_f = a.runs, a.iterations, a.median_f, a.final_f
    settle, final_nodes, like, accuracy = a.settle, a.final_nodes, a.like, a.accuracy
    first_full, summary_task, chapter_5_accuracy = (
        a.first_full,
        a.summary_task,
        a.chapter_5_accuracy,
    )
    why_f = fitness_explained(a)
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
        "trains its LSTM with supervision, as our LSTM does. They count outer loops to "
        "archibrain's strong criterion, not to the two-epoch criterion of the table above, so "
        "they are not comparable with it; the experiment `glas-strong` runs GLAS and our LSTM "
        "to the strong criterion beside them.",
        "",
        "| learner | outer loops to the strong criterion | succeeding runs |",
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
    return "\n".join(lines)
