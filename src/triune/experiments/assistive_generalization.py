"""Users no one here wrote: the triune agent beside the baselines a practitioner would try.

Sixty generated users (twenty of each order: their next want depends on the last one, two or
three wants), 30 days each and 5 seeds, every agent on the same wants and interface errors:
``none``, ``thesis``, ``markov1``, ``ngram``, ``pomdp`` (when the extra ``pomdp`` is
installed), ``learning`` (GLAS' prediction), ``bayes`` (the user's true profile: the ceiling)
and ``oracle``; the predicting agents' suggestions are their predictions themselves, and
``learning-network``, the triune agent as it reaches a user (GLAS' prediction advising the
thesis' network), stands beside them. It measures the accept rate of the last 7 days, the
wrong suggestions shown a day, the interactions a want and the share of wants the user
reached by their own choices, and what a ``--min-confidence`` threshold trades.

It runs only when named (``triune reproduce assistive-generalization``); ``--quick`` runs one
user of each order, one seed and eight days, too few to judge a goal, so its goals are then
left without a verdict.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.assistive.users import ORDERS, generate_profiles
from triune.assistive.world import load_building
from triune.experiments._generalization_figures import (
    by_day_figure,
    confidence_figure,
    gap_figure,
)
from triune.experiments._generalization_runs import (
    FIELDS,
    THRESHOLDS,
    available_agents,
    run_one,
)
from triune.experiments._generalization_text import checks, summary_text
from triune.experiments._registry import Context, Outcome, register

USERS = 20
"""Generated users of each order."""
SEEDS = 5
DAYS = 30
QUICK_USERS = 1
QUICK_SEEDS = 1
QUICK_DAYS = 8
LAST = 7
"""The days the accept rates are over: the last week."""


def _metrics(runs: np.ndarray) -> dict[str, float]:
    """The figures of merit of runs (users × seeds × days × :data:`FIELDS`), last week's."""
    last = runs[:, :, -LAST:, :]
    accepted, interactions, suggested, wants = (last[..., k].sum() for k in range(4))
    days = last.shape[0] * last.shape[1] * last.shape[2]
    return {
        "accept_rate_last_7_days": float(accepted / wants),
        "wrong_per_day": float((suggested - accepted) / days),
        "interactions_per_want": float(interactions / wants),
        "own_choices_share": float(1.0 - accepted / wants),
    }


def _per_user(runs: np.ndarray) -> list[float]:
    """Each user's accept rate of the last week, over its seeds."""
    last = runs[:, :, -LAST:, :]
    rates: list[float] = (last[..., 0].sum(axis=(1, 2)) / last[..., 3].sum(axis=(1, 2))).tolist()
    return rates


def _curve(curves: np.ndarray, none: np.ndarray) -> list[dict[str, float]]:
    """Per threshold: interactions saved a want against ``none``, and wrong shown a day."""
    out = []
    wants = none[..., 3].sum()
    days = none.shape[0] * none.shape[1] * none.shape[2]
    for k, threshold in enumerate(THRESHOLDS):
        runs = curves[:, :, k]
        wrong = (runs[..., 2] - runs[..., 0]).sum()
        out.append(
            {
                "min_confidence": threshold,
                "saved_per_want": float((none[..., 1].sum() - runs[..., 1].sum()) / wants),
                "wrong_per_day": float(wrong / days),
                "accept_rate": float(runs[..., 0].sum() / wants),
            }
        )
    return out


def _gathered(
    tasks: list[tuple[int, Any, str, int]],
    results: list[dict[str, Any]],
    users: int,
    seeds: int,
    days: int,
) -> tuple[dict[int, dict[str, np.ndarray]], dict[int, dict[str, np.ndarray]]]:
    """Per order and agent, the runs and the threshold curves, from the tasks' results.

    Runs are users × seeds × days × fields, curves users × seeds × thresholds × days × fields.
    """
    runs: dict[int, dict[str, list[np.ndarray]]] = {o: {} for o in ORDERS}
    curves: dict[int, dict[str, list[np.ndarray]]] = {o: {} for o in ORDERS}
    for (o, _, a, _), result in zip(tasks, results, strict=True):
        runs[o].setdefault(a, []).append(result["days"])
        if "curve" in result:
            curves[o].setdefault(a, []).append(result["curve"])
    fields = len(FIELDS)
    return (
        {
            o: {a: np.asarray(v).reshape(users, seeds, days, fields) for a, v in by.items()}
            for o, by in runs.items()
        },
        {
            o: {
                a: np.asarray(v).reshape(users, seeds, len(THRESHOLDS), days, fields)
                for a, v in by.items()
            }
            for o, by in curves.items()
        },
    )


@register(
    "assistive-generalization",
    title="Generated users of orders 1 to 3: the triune agent, the baselines and the ceiling",
    reproduces="an extension: the thesis' future work asks for users whose routines it did "
    "not write and names POMDPs for assistive agents",
    named_only=True,
)
def run(context: Context) -> Outcome:
    """Every agent on every generated user, the same wants and errors for each."""
    users = QUICK_USERS if context.quick else USERS
    days = QUICK_DAYS if context.quick else DAYS
    seeds = [context.seed + i for i in range(QUICK_SEEDS if context.quick else SEEDS)]
    agents = available_agents()
    building = load_building()
    profiles = {o: generate_profiles(o, users, context.seed, building) for o in ORDERS}
    tasks = [(o, p, a, s) for o in ORDERS for p in profiles[o] for a in agents for s in seeds]
    with context.progress.task(
        f"{len(ORDERS) * users} users × {len(agents)} agents × {len(seeds)} seeds, {days} days",
        total=len(tasks),
    ) as task:
        results = context.map(run_one, [(p, a, s, days) for _, p, a, s in tasks], task)
    arrays, curves = _gathered(tasks, results, users, len(seeds), days)
    table = {str(o): {a: _metrics(arrays[o][a]) for a in agents} for o in ORDERS}
    per_user = {str(o): {a: _per_user(arrays[o][a]) for a in agents} for o in ORDERS}
    pooled_none = np.concatenate([arrays[o]["none"] for o in ORDERS])
    curve = {
        a: _curve(np.concatenate([curves[o][a] for o in ORDERS]), pooled_none)
        for a in curves[ORDERS[0]]
    }
    by_day = {
        str(o): {
            a: (
                arrays[o][a][..., 0].sum(axis=(0, 1)) / arrays[o][a][..., 3].sum(axis=(0, 1))
            ).tolist()
            for a in agents
        }
        for o in ORDERS
    }
    judged = not context.quick
    found = checks(table, judged, users, len(seeds), days)
    figures = []
    plt = context.pyplot()
    if plt is not None:
        figures += [
            by_day_figure(plt, context, by_day),
            gap_figure(plt, context, per_user),
            confidence_figure(plt, context, curve),
        ]
    numbers = {
        "users_per_order": users,
        "seeds": seeds,
        "days": days,
        "agents": list(agents),
        "table": table,
        "per_user_accept_rate_last_7_days": per_user,
        "accept_rate_by_day": by_day,
        "min_confidence_curve": curve,
        "thresholds": list(THRESHOLDS),
    }
    text = summary_text(table, curve, agents, users, len(seeds), days)
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=found)
