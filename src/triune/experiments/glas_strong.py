"""On-line GLAS and the LSTM on the standard 1-2-AX task under the strong criterion.

The later literature stops a learner on the standard task (with C and Z) only after 1,000
consecutive correct greedy answers, each judged as its stimulus is presented. The medians
below were recomputed from the archibrain project's convergence files (100 runs each):
HER 598 outer loops (mean 709; 95 of 100 converge), DNC 722, the LSTM 1,517, and the
reward-only hybrid AuGMEnT about 26,000 to 28,000. GLAS (default settings) and our
supervised LSTM run in the same harness as the two-epoch criterion, on the same seeds.
"""

from __future__ import annotations

import statistics
from typing import Any

from triune.experiments._registry import Check, Context, Outcome, register

GOAL = 250
"""Our goal: GLAS' median outer loops to the strong criterion."""
LITERATURE = {"HER": 598, "DNC": 722, "LSTM": 1517}
"""Median outer loops to the strong criterion in the archibrain convergence files."""
AUGMENT = "about 26,000–28,000"
LSTM_FACTOR = 2
"""Our LSTM agrees with the literature's when its median is within this factor of 1,517."""


def _last_error_loop(curve: list[float], loops_per_epoch: int) -> int | None:
    """The outer loop ending the last epoch with an error (``None`` if none had one)."""
    epochs = [e for e, share in enumerate(curve) if share > 0]
    return (epochs[-1] + 1) * loops_per_epoch if epochs else None


def median_or_none(values: list[int] | list[float]) -> float | None:
    """The median, or ``None`` when there is nothing (no seed met the criterion)."""
    return float(statistics.median(values)) if values else None


@register(
    "glas-strong",
    title="On-line GLAS and the LSTM under the strong criterion: 1,000 correct in a row",
    reproduces="the standard 1-2-AX task of the later literature (HER, DNC, LSTM)",
    extras=("gym", "baselines"),
)
def run(context: Context) -> Outcome:
    """GLAS and the LSTM to 1,000 consecutive correct greedy answers, over seeds."""
    from triune.baselines import LOOPS_PER_EPOCH

    seeds = [context.seed + i for i in range(1 if context.quick else 20)]
    budgets = {"GLAS": 800 if context.quick else 3000, "LSTM": 2000 if context.quick else 6000}
    # The LSTM's runs are the longer: they go first, so no process waits on one at the end.
    pairs = [(name, seed) for name in ("LSTM", "GLAS") for seed in seeds]
    with context.progress.task(
        f"strong criterion, 2 learners × {len(seeds)} seeds", total=len(pairs)
    ) as task:
        results = context.map(_contend, [(n, budgets[n], s) for n, s in pairs], task.advance)
    by_name: dict[str, list[Any]] = {"GLAS": [], "LSTM": []}
    for (name, _), result in zip(pairs, results, strict=True):
        by_name[name].append(result)
    summary: dict[str, dict[str, Any]] = {}
    for name, runs in by_name.items():
        loops = [r.loops_to_criterion for r in runs if r.reached]
        last_errors = [_last_error_loop(r.curve, LOOPS_PER_EPOCH) for r in runs]
        summary[name] = {
            "budget_outer_loops": budgets[name],
            "reached": len(loops),
            "runs": len(runs),
            "median_loops": median_or_none(loops),
            "loops": [r.loops_to_criterion for r in runs],
            "min_loops": min(loops) if loops else None,
            "max_loops": max(loops) if loops else None,
            "median_seconds": statistics.median(r.seconds for r in runs),
            "last_error_by_loop": last_errors,
        }
    glas, lstm = summary["GLAS"], summary["LSTM"]
    checks = [
        Check(
            "GLAS: seeds meeting the strong criterion within the budget",
            f"every one of {glas['runs']}",
            f"{glas['reached']} of {glas['runs']} (budget {glas['budget_outer_loops']:,})",
            glas["reached"] == glas["runs"],
            "1,000 consecutive correct greedy answers, each judged as it is presented",
            reference_source="ours",
        ),
        Check(
            "GLAS: median outer loops to the strong criterion",
            f"at most {GOAL}",
            never_text(glas["median_loops"]),
            glas["median_loops"] is not None and glas["median_loops"] <= GOAL,
            "over the seeds that met it",
            reference_source="ours",
        ),
        Check(
            "GLAS against HER, the fastest in the archibrain files (median outer loops)",
            LITERATURE["HER"],
            never_text(glas["median_loops"]),
            glas["median_loops"] is not None and glas["median_loops"] < LITERATURE["HER"],
            "agrees when GLAS needs fewer; HER's median was recomputed from 100 runs (95 "
            "converged), ours over the seeds that met it; DNC's median is "
            f"{LITERATURE['DNC']}, AuGMEnT's (from reward only, as GLAS) {AUGMENT}",
            reference_source="literature",
        ),
        Check(
            "our supervised LSTM against the archibrain LSTM (median outer loops)",
            LITERATURE["LSTM"],
            f"{never_text(lstm['median_loops'])} ({lstm['reached']} of {lstm['runs']} met it)",
            lstm["median_loops"] is not None
            and LITERATURE["LSTM"] / LSTM_FACTOR
            <= lstm["median_loops"]
            <= LITERATURE["LSTM"] * LSTM_FACTOR,
            f"agrees within a factor of {LSTM_FACTOR}; both are supervised on the correct "
            "action with the memory reset at each digit, ours with one Adam step per outer loop",
            reference_source="literature",
        ),
    ]
    return Outcome(_summary(summary, len(seeds), context.quick), {"summary": summary}, [], checks)


def _contend(item: tuple[str, int, int]) -> Any:
    """One learner's run to the strong criterion (picklable, for the context's processes)."""
    from triune.baselines import run_glas, run_lstm

    name, budget, seed = item
    return (run_glas if name == "GLAS" else run_lstm)(seed, budget, "strong")


def never_text(value: float | None) -> str:
    """A median as the report writes it: ``never`` when there is none."""
    return "never" if value is None else f"{value:g}"


def _summary(summary: dict[str, dict[str, Any]], seeds: int, quick: bool) -> str:
    glas, lstm = summary["GLAS"], summary["LSTM"]
    late = [loop for loop in glas["last_error_by_loop"] if loop is not None]
    lines = [
        f"GLAS and our supervised LSTM learned the standard 1-2-AX task from {seeds} seeds each, "
        "each run stopping at 1,000 consecutive correct greedy answers (judged as each stimulus "
        "is presented) or at its budget of outer loops.",
        "",
        "| learner | met it | median outer loops | fewest | most | median seconds |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, s in (("GLAS", glas), ("LSTM (supervised)", lstm)):
        lines.append(
            f"| {name} | {s['reached']} of {s['runs']} | {never_text(s['median_loops'])} | "
            f"{never_text(s['min_loops'])} | {never_text(s['max_loops'])} | "
            f"{s['median_seconds']:.1f} |"
        )
    lines += [
        "",
        f"In the archibrain convergence files (100 runs each) the medians are HER "
        f"{LITERATURE['HER']}, DNC {LITERATURE['DNC']} and the LSTM {LITERATURE['LSTM']:,}; "
        f"AuGMEnT, which learns from reward only, as GLAS does, needs {AUGMENT}.",
    ]
    if late:
        lines += [
            "",
            f"GLAS' last error came in the epoch ending at outer loop "
            f"{statistics.median(late):g} (median over seeds); the streak of 1,000 correct "
            "answers took the outer loops after it.",
        ]
    if quick:
        lines += ["", "This is the quick configuration: 1 seed and smaller budgets."]
    return "\n".join(lines)
