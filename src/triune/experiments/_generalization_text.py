"""The assistive-generalization experiment's goals as checks, and its summary."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from triune.assistive.users import ORDERS
from triune.experiments._assistive_bounds import bounds_checks
from triune.experiments._registry import Check

NGRAM_SLACK = 0.02
"""Learning may be this far below ngram."""
CEILING_GAP = 0.05
"""Learning should be this close to bayes."""
MARKOV_LEAD = 0.05
"""Learning should be this far above markov1 on orders 2 and 3."""
ORDER_GAP = 0.1
"""On orders 2 and 3, bayes should be this far above markov1: the users are of their order."""
NETWORK_SLACK = 0.02
"""The triune agent through its network may be this far from GLAS' prediction shown as is."""
QUICK_REASON = "a quick run has too few users and days to judge a goal of hundredths"


def _rate(table: dict[str, dict[str, Any]], order: int, agent: str) -> float:
    return float(table[str(order)][agent]["accept_rate_last_7_days"])


def _goal(
    quantity: str,
    reference: str,
    pairs: Sequence[tuple[int, float, float]],
    holds: Any,
    judged: bool,
    note: str,
) -> Check:
    """A goal over orders: ``pairs`` (order, ours, theirs), ``holds(ours, theirs)`` each."""
    ours = "; ".join(f"order {o}: {a:.3f} against {b:.3f}" for o, a, b in pairs)
    return Check(
        quantity,
        reference,
        ours,
        all(holds(a, b) for _, a, b in pairs) if judged else None,
        note,
        reference_source="ours",
        not_comparable=None if judged else QUICK_REASON,
    )


def checks(
    table: dict[str, dict[str, Any]], judged: bool, users: int, seeds: int, days: int
) -> list[Check]:
    """The sanity checks, then our goals (without a verdict on a quick run)."""
    over = f"last 7 of {days} days, {users} users of each order, {seeds} seeds"
    oracle = [_rate(table, o, "oracle") for o in ORDERS]
    none = [_rate(table, o, "none") for o in ORDERS]
    higher = (2, 3)
    return [
        *bounds_checks(oracle, none, "order"),
        _goal(
            "the generated users are of their order: bayes less markov1",
            f"at least {ORDER_GAP:g} on orders 2 and 3",
            [(o, _rate(table, o, "bayes"), _rate(table, o, "markov1")) for o in higher],
            lambda a, b: a - b >= ORDER_GAP,
            judged,
            over,
        ),
        _goal(
            "learning against ngram, accept rate, every order",
            f"at least ngram less {NGRAM_SLACK:g}",
            [(o, _rate(table, o, "learning"), _rate(table, o, "ngram")) for o in ORDERS],
            lambda a, b: a >= b - NGRAM_SLACK,
            judged,
            over,
        ),
        _goal(
            "learning against the ceiling (bayes), accept rate, every order",
            f"within {CEILING_GAP:g} of bayes",
            [(o, _rate(table, o, "learning"), _rate(table, o, "bayes")) for o in ORDERS],
            lambda a, b: b - a <= CEILING_GAP,
            judged,
            over,
        ),
        _goal(
            "learning against markov1, accept rate, orders 2 and 3",
            f"at least markov1 plus {MARKOV_LEAD:g}",
            [(o, _rate(table, o, "learning"), _rate(table, o, "markov1")) for o in higher],
            lambda a, b: a >= b + MARKOV_LEAD,
            judged,
            over,
        ),
        _goal(
            "the triune agent through its network against GLAS' prediction shown as is",
            f"within {NETWORK_SLACK:g}, every order",
            [(o, _rate(table, o, "learning-network"), _rate(table, o, "learning")) for o in ORDERS],
            lambda a, b: abs(a - b) <= NETWORK_SLACK,
            judged,
            over,
        ),
    ]


def summary_text(
    table: dict[str, dict[str, Any]],
    curve: dict[str, list[dict[str, float]]],
    agents: Sequence[str],
    users: int,
    seeds: int,
    days: int,
) -> str:
    """The table by order and agent, and what it says beside the ceiling."""
    rows = []
    for o in ORDERS:
        for a in agents:
            r = table[str(o)][a]
            rows.append(
                f"| {o} | {a} | {r['accept_rate_last_7_days']:.3f} | "
                f"{r['accept_rate_last_7_days'] - _rate(table, o, 'bayes'):+.3f} | "
                f"{r['wrong_per_day']:.2f} | {r['interactions_per_want']:.2f} | "
                f"{r['own_choices_share']:.3f} |"
            )
    said = []
    for o in ORDERS:
        said.append(
            f"On order {o}, learning accepts {_rate(table, o, 'learning'):.3f} of the wants in "
            f"the last week, ngram {_rate(table, o, 'ngram'):.3f}, markov1 "
            f"{_rate(table, o, 'markov1'):.3f} and the ceiling {_rate(table, o, 'bayes'):.3f}."
        )
    pomdp = "" if "pomdp" in agents else " (pomdp left out: the extra pomdp is not installed)"
    return (
        f"{users} generated users of each order lived {days} days, {seeds} seeds each, every "
        f"agent on the same wants and interface errors{pomdp}. The predicting agents' "
        "suggestions are their predictions themselves (the direct path), so that the table "
        "compares predictions; learning-network is the triune agent as it reaches a user, "
        "GLAS' prediction advising the thesis' network, which deliberates along the path to "
        "the predicted want. Rates are over the last 7 days; the gap is to bayes, the "
        "ceiling.\n\n"
        "| order | agent | accept rate | gap to bayes | wrong shown a day | interactions a "
        "want | reached by own choice |\n"
        "|---:|---|---:|---:|---:|---:|---:|\n"
        + "\n".join(rows)
        + "\n\n"
        + " ".join(said)
        + "\n\n"
        + _curve_text(curve)
    )


def _curve_text(curve: dict[str, list[dict[str, float]]]) -> str:
    if "learning" not in curve:
        return ""
    points = curve["learning"]
    low, high = points[0], points[-1]
    return (
        "Holding back suggestions below a confidence threshold (--min-confidence) trades "
        "interactions saved for wrong suggestions shown; over every day of every user, for "
        "learning, from "
        f"{low['saved_per_want']:.2f} interactions saved a want and {low['wrong_per_day']:.2f} "
        f"wrong suggestions a day at {low['min_confidence']:g} to "
        f"{high['saved_per_want']:.2f} and {high['wrong_per_day']:.2f} at "
        f"{high['min_confidence']:g}."
    )
