"""On-line GLAS and the LSTM on the standard 1-2-AX task under the strong criterion.

The later literature stops a learner on the standard task (with C and Z) only after 1,000
consecutive correct greedy answers, each judged as its stimulus is presented. The medians
below were recomputed from the archibrain project's convergence files (100 runs each):
HER 598 outer loops (mean 709; 95 of 100 converge), DNC 722, the LSTM 1,517, and the
reward-only hybrid AuGMEnT about 26,000 to 28,000. GLAS (default settings) and our
supervised LSTM run in the same harness as the two-epoch criterion, on the same seeds, and
so does GLAS with the resetting walk (an intermediate node seeing a stimulus none of its
children holds moves on as an end node does), which needs no error to forget a context it has
not learned.

It runs only when named (``triune reproduce glas-strong``): its sixty runs to a streak of
1,000 take longer than the thesis' results together, and it reproduces none of them.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from functools import partial
from typing import Any

from triune.experiments._registry import Check, Context, Outcome, register

GOAL = 250
"""Our goal: GLAS' median outer loops to the strong criterion."""
LITERATURE = {"HER": 598, "DNC": 722, "LSTM": 1517}
"""Median outer loops to the strong criterion in the archibrain convergence files."""
AUGMENT = "about 26,000–28,000"
PUBLISHED = "GLAS, published walk"
"""The report's name for on-line GLAS with its defaults (results under ``GLAS``)."""
RESETTING = "GLAS, resetting walk"
"""The name of on-line GLAS learning and acting with the resetting walk."""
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
    named_only=True,
)
def run(context: Context) -> Outcome:
    """GLAS and the LSTM to 1,000 consecutive correct greedy answers, over seeds."""
    from triune.baselines import LOOPS_PER_EPOCH

    seeds = [context.seed + i for i in range(1 if context.quick else 20)]
    glas_budget = 800 if context.quick else 3000
    lstm_budget = 2000 if context.quick else 6000
    budgets = {"GLAS": glas_budget, RESETTING: glas_budget, "LSTM": lstm_budget}
    # The LSTM's runs are the longer: they go first, so no process waits on one at the end.
    pairs = [(name, seed) for name in ("LSTM", "GLAS", RESETTING) for seed in seeds]
    with context.progress.task(
        f"strong criterion, 3 learners × {len(seeds)} seeds", total=len(pairs)
    ) as task:
        results = context.map(_contend, [(n, budgets[n], s) for n, s in pairs], task)
    by_name: dict[str, list[Any]] = {"GLAS": [], RESETTING: [], "LSTM": []}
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
    lstm = summary["LSTM"]
    checks = [
        *_glas_checks(PUBLISHED, summary["GLAS"]),
        *_glas_checks(RESETTING, summary[RESETTING]),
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


def _glas_checks(name: str, glas: dict[str, Any]) -> list[Check]:
    """Our goals for one GLAS learner, and its comparison with HER."""
    return [
        Check(
            f"{name}: seeds meeting the strong criterion within the budget",
            f"every one of {glas['runs']}",
            f"{glas['reached']} of {glas['runs']} (budget {glas['budget_outer_loops']:,})",
            glas["reached"] == glas["runs"],
            "1,000 consecutive correct greedy answers, each judged as it is presented",
            reference_source="ours",
        ),
        Check(
            f"{name}: median outer loops to the strong criterion",
            f"at most {GOAL}",
            never_text(glas["median_loops"]),
            glas["median_loops"] is not None and glas["median_loops"] <= GOAL,
            "over the seeds that met it",
            reference_source="ours",
        ),
        Check(
            f"{name} against HER, the fastest in the archibrain files (median outer loops)",
            LITERATURE["HER"],
            never_text(glas["median_loops"]),
            glas["median_loops"] is not None and glas["median_loops"] < LITERATURE["HER"],
            "agrees when GLAS needs fewer; HER's median was recomputed from 100 runs (95 "
            "converged), ours over the seeds that met it; DNC's median is "
            f"{LITERATURE['DNC']}, AuGMEnT's (from reward only, as GLAS) {AUGMENT}",
            reference_source="literature",
        ),
    ]


def contenders() -> dict[str, Callable[..., Any]]:
    """The learners run to a criterion, by name; each takes (seed, budget, criterion, env)."""
    from triune import glas
    from triune.baselines import run_glas, run_lstm

    return {
        "GLAS": partial(run_glas, profile=glas.PUBLISHED),
        RESETTING: partial(run_glas, profile=glas.RESETTING),
        "LSTM": run_lstm,
    }


def _contend(item: tuple[str, int, int]) -> Any:
    """One learner's run to the strong criterion (picklable, for the context's processes)."""
    name, budget, seed = item
    return contenders()[name](seed, budget, "strong")


def never_text(value: float | None) -> str:
    """A median as the report writes it: ``never`` when there is none."""
    return "never" if value is None else f"{value:g}"


def _summary(summary: dict[str, dict[str, Any]], seeds: int, quick: bool) -> str:
    glas, resetting, lstm = summary["GLAS"], summary[RESETTING], summary["LSTM"]
    lines = [
        "GLAS with the published walk (the thesis' implementation, the default), GLAS with "
        "the resetting walk and our supervised LSTM learned the standard 1-2-AX task from "
        f"{seeds} seeds each, each run stopping at 1,000 consecutive correct greedy answers "
        "(judged as each stimulus is presented) or at its budget of outer loops.",
        "",
        "| learner | met it | median outer loops | fewest | most | median seconds |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    rows = ((PUBLISHED, glas), (RESETTING, resetting), ("LSTM (supervised)", lstm))
    for name, s in rows:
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
    for name, s in rows[:2]:
        late = [loop for loop in s["last_error_by_loop"] if loop is not None]
        if late:
            lines += [
                "",
                f"{name}: the last error came in the epoch ending at outer loop "
                f"{statistics.median(late):g} (median over seeds); the streak of 1,000 correct "
                "answers took the outer loops after it.",
            ]
    lines += [
        "",
        "Under the published walk an intermediate node that sees a stimulus none of its "
        "children holds keeps its place, so a tree that has not yet learned a context (1 A Z "
        "B X: after A Z, B and X still find the walk at A) answers it as the context it "
        "knows, and only the error it makes there pays for the node that fixes it. Under the "
        "resetting walk such a node moves on as an end node does, so unlearned contexts fall "
        "back on the context digit.",
    ]
    if quick:
        lines += ["", "This is the quick configuration: 1 seed and smaller budgets."]
    return "\n".join(lines)
