"""Simulated users helped by five agents: does learning the routine pay, and when?

The three shipped profiles (a first-order routine, one whose wants depend on the two wants
before, one whose routine changes on day 16), each for 30 days and 20 seeds, with every agent
on the same wants and interface errors: ``none``, ``thesis``, ``markov1``, ``learning`` (GLAS
and the thesis' network together) and ``oracle``. Runs are spread over the context's processes
(``triune reproduce --jobs N``); each is seeded on its own, so the result does not depend on
how they are spread.

It runs only when named (``triune reproduce assistive-learning``): its 300 simulated months
take about as long as the thesis' results together, and it reproduces none of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from triune.assistive.users import (
    MAIN_MENU_OPTIONS,
    SHIPPED_PROFILES,
    SIMULATED_AGENTS,
    shipped_profile,
    simulate_days,
    wolpaw_bits,
)
from triune.assistive.world import load_building
from triune.experiments._assistive_bounds import bounds_checks
from triune.experiments._assistive_learning_figures import curves_figure
from triune.experiments._registry import Check, Context, Outcome, register

AGENTS = ("none", "thesis", "markov1", "learning", "oracle")
DAYS = 30
SEEDS = 20
QUICK_DAYS = 14
QUICK_SEEDS = 2
LAST = 7
"""The days the final accept rates are over."""
CHANGE_DAY = 16
"""The day the routine-change profile's second routine begins."""
RECOVERED = 0.9
"""An agent has adapted when its accept rate over three days is back at this share of its
rate over the seven days before the change."""


def run_one(task: tuple[str, str, int, int]) -> list[tuple[int, int]]:
    """One agent, one profile, one seed: each day's (accepted, interactions)."""
    profile_name, agent_name, seed, days = task
    building = load_building()
    profile = shipped_profile(profile_name, building)
    agent = SIMULATED_AGENTS[agent_name].for_user(building, None, profile)
    return [
        (d.accepted, d.interactions) for d in simulate_days(profile, building, agent, days, seed)
    ]


def run_all(
    context: Context, profiles: Sequence[str], seeds: Sequence[int], days: int, advance: Any
) -> dict[str, dict[str, np.ndarray]]:
    """Every run: per profile and agent, an array seeds × days × (accepted, interactions)."""
    tasks = [(p, a, s, days) for p in profiles for a in AGENTS for s in seeds]
    results = context.map(run_one, tasks, advance)
    out: dict[str, dict[str, np.ndarray]] = {}
    for (p, a, _, _), days_run in zip(tasks, results, strict=True):
        out.setdefault(p, {}).setdefault(a, np.zeros((0, days, 2)))
        out[p][a] = np.concatenate([out[p][a], np.asarray([days_run], dtype=np.float64)])
    return out


@register(
    "assistive-learning",
    title="The triune agent: GLAS learns the user's routine, the behavior network deliberates",
    reproduces="an extension: the thesis' conclusion asks for GLAS in the behavior network "
    "and an assistant that learns the user's preferences",
    named_only=True,
)
def run(context: Context) -> Outcome:
    """Five agents, three profiles, on the same wants and errors."""
    days = QUICK_DAYS if context.quick else DAYS
    seeds = [context.seed + i for i in range(QUICK_SEEDS if context.quick else SEEDS)]
    total = len(SHIPPED_PROFILES) * len(AGENTS) * len(seeds)
    with context.progress.task(
        f"{len(SHIPPED_PROFILES)} users × {len(AGENTS)} agents × {len(seeds)} seeds, {days} days",
        total=total,
    ) as task:
        runs = run_all(context, SHIPPED_PROFILES, seeds, days, task)
    first = shipped_profile(SHIPPED_PROFILES[0], load_building())  # the users share both
    wants = first.wants_per_day
    table = _table(runs, wants)
    adapted = _adaptation(runs, wants, days)
    bits = wolpaw_bits(first.bci_accuracy)
    checks = _checks(table, len(seeds), days)
    figures = []
    plt = context.pyplot()
    if plt is not None:
        figures.append(curves_figure(plt, context, runs, wants, CHANGE_DAY))
    level = _seeds_not_ahead(runs)
    interface = {
        "bci_accuracy": first.bci_accuracy,
        "menu_options": MAIN_MENU_OPTIONS,
        "bits_per_selection": bits,
        "bits_when_sure": wolpaw_bits(1.0),
        "wants_per_day": wants,
    }
    gaps = _gaps(table)
    text = _text(table, adapted, interface, gaps, len(seeds), days, level)
    numbers = {
        "days": days,
        "seeds": seeds,
        "wants_per_day": wants,
        "bits_per_selection": bits,
        "interface": interface,
        "gaps_last_7_days": gaps,
        "change_day": CHANGE_DAY,
        "recovered_share": RECOVERED,
        "table": table,
        "adaptation_days": adapted,
        "seeds_learning_not_ahead_of_markov1": level,
        "per_day": {
            p: {
                a: {
                    "accept_rate": (runs[p][a][:, :, 0].mean(axis=0) / wants).tolist(),
                    "interactions_per_want": (runs[p][a][:, :, 1].mean(axis=0) / wants).tolist(),
                }
                for a in AGENTS
            }
            for p in SHIPPED_PROFILES
        },
    }
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=checks)


def _table(runs: dict[str, dict[str, np.ndarray]], wants: int) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for p, by_agent in runs.items():
        out[p] = {}
        for a, array in by_agent.items():
            last = array[:, -LAST:, :]
            out[p][a] = {
                "accept_rate": float(
                    array[:, :, 0].sum() / (array.shape[0] * array.shape[1] * wants)
                ),
                "accept_rate_last_7_days": float(last[:, :, 0].mean() / wants),
                "interactions_per_want": float(array[:, :, 1].mean() / wants),
                "interactions_per_want_last_7_days": float(last[:, :, 1].mean() / wants),
            }
    return out


def _seeds_not_ahead(runs: dict[str, dict[str, np.ndarray]]) -> dict[str, int]:
    """Per profile, the seeds on which learning accepted no more than markov1 in the last days."""
    return {
        p: int(
            (
                by["learning"][:, -LAST:, 0].sum(axis=1) <= by["markov1"][:, -LAST:, 0].sum(axis=1)
            ).sum()
        )
        for p, by in runs.items()
    }


def _adaptation(
    runs: dict[str, dict[str, np.ndarray]], wants: int, days: int
) -> dict[str, int | None]:
    """Days after the change until the three-day accept rate is back (``None``: never)."""
    if days < CHANGE_DAY + 2 or "routine-change" not in runs:
        return {}
    out: dict[str, int | None] = {}
    for agent in ("markov1", "learning"):
        rate = runs["routine-change"][agent][:, :, 0].mean(axis=0) / wants
        before = rate[CHANGE_DAY - 1 - LAST : CHANGE_DAY - 1].mean()
        out[agent] = None
        for day in range(CHANGE_DAY + 2, days + 1):
            if rate[day - 3 : day].mean() >= RECOVERED * before:
                out[agent] = day - CHANGE_DAY + 1
                break
    return out


def _change_check(table: dict[str, dict[str, Any]], seeds: int, days: int) -> Check:
    learning = float(table["routine-change"]["learning"]["accept_rate_last_7_days"])
    markov = float(table["routine-change"]["markov1"]["accept_rate_last_7_days"])
    after = days >= CHANGE_DAY + LAST - 1
    return Check(
        "routine change: learning against markov1, accept rate of the last 7 days",
        "higher: the learner keeps the last 14 days, markov1 counts every day",
        f"{learning:.3f} against {markov:.3f}",
        learning > markov if after else None,
        f"mean over {seeds} seeds" if after else "",
        reference_source="ours",
        not_comparable=None
        if after
        else f"the run ends on day {days}, before a week of the routine that starts on day "
        f"{CHANGE_DAY}",
    )


def _checks(table: dict[str, dict[str, Any]], seeds: int, days: int) -> list[Check]:
    def last(profile: str, agent: str) -> float:
        return float(table[profile][agent]["accept_rate_last_7_days"])

    oracle = [table[p]["oracle"]["accept_rate"] for p in SHIPPED_PROFILES]
    none = [table[p]["none"]["accept_rate"] for p in SHIPPED_PROFILES]
    return [
        *bounds_checks(oracle, none, "profile"),
        Check(
            "two-want history: learning against markov1, accept rate of the last 7 days",
            "higher: GLAS's tree can tell WATER>COFFEE from RADIO>COFFEE",
            f"{last('two-history', 'learning'):.3f} against {last('two-history', 'markov1'):.3f}",
            last("two-history", "learning") > last("two-history", "markov1"),
            f"mean over {seeds} seeds",
            reference_source="ours",
        ),
        _change_check(table, seeds, days),
        Check(
            "learning against the thesis' agent, accept rate of the last 7 days, every profile",
            "higher on every profile",
            ", ".join(
                f"{last(p, 'learning'):.3f} against {last(p, 'thesis'):.3f}"
                for p in SHIPPED_PROFILES
            ),
            all(last(p, "learning") > last(p, "thesis") for p in SHIPPED_PROFILES),
            reference_source="ours",
        ),
    ]


def _gaps(table: dict[str, dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Per user, learning's accept rate in the last 7 days less markov1's and the thesis'."""

    def last(profile: str, agent: str) -> float:
        return float(table[profile][agent]["accept_rate_last_7_days"])

    return {
        p: {
            "learning_less_markov1": last(p, "learning") - last(p, "markov1"),
            "learning_less_thesis": last(p, "learning") - last(p, "thesis"),
        }
        for p in SHIPPED_PROFILES
    }


def _text(
    table: dict[str, dict[str, Any]],
    adapted: dict[str, int | None],
    interface: dict[str, Any],
    gaps: dict[str, dict[str, float]],
    seeds: int,
    days: int,
    level: dict[str, int],
) -> str:
    i = interface
    rows = []
    for p in SHIPPED_PROFILES:
        for a in AGENTS:
            r = table[p][a]
            rows.append(
                f"| {p} | {a} | {r['accept_rate']:.3f} | {r['accept_rate_last_7_days']:.3f} | "
                f"{r['interactions_per_want']:.2f} | {r['interactions_per_want_last_7_days']:.2f} |"
            )
    return (
        f"Each shipped user lived {days} days of {i['wants_per_day']} wants, {seeds} seeds each, "
        f"at {i['bci_accuracy']:.0%} interface accuracy, helped by each agent in turn on the "
        "same wants and the same "
        "errors. The learning agent is GLAS learning the routine from the last 14 days and the "
        "day so far, its prediction entering the thesis' network as goal energy for the predicted "
        "want's DO behaviors; the network deliberates along the path to it. No profile has "
        f"an agenda. At {i['bci_accuracy']:.0%} accuracy each selection on a "
        f"{i['menu_options']}-option menu carries {i['bits_per_selection']:.2f} bits (Wolpaw's "
        f"formula), against log2 {i['menu_options']} = {i['bits_when_sure']:.2f} for a sure "
        "one.\n\n"
        "| user | agent | accept rate | last 7 days | interactions a want | last 7 days |\n"
        "|---|---|---:|---:|---:|---:|\n"
        + "\n".join(rows)
        + "\n\n"
        + _findings(gaps, adapted, level, seeds)
    )


def _findings(
    gaps: dict[str, dict[str, float]],
    adapted: dict[str, int | None],
    level: dict[str, int],
    seeds: int,
) -> str:
    parts = []
    for p in SHIPPED_PROFILES:
        gap = gaps[p]["learning_less_markov1"]
        versus = (
            f"learning is ahead of markov1 by {gap:.3f}"
            if gap > 0
            else f"markov1 is ahead of learning by {-gap:.3f}"
            if gap < 0
            else "learning and markov1 are level"
        )
        parts.append(
            f"On **{p}**, in the last 7 days, {versus} (learning is not ahead on {level[p]} of "
            f"{seeds} seeds), and learning is "
            f"{gaps[p]['learning_less_thesis']:+.3f} against the thesis' agent."
        )
    if adapted:

        def said(agent: str) -> str:
            days = adapted.get(agent)
            return "not within the days run" if days is None else f"in {days} days"

        parts.append(
            f"After the routine changes on day {CHANGE_DAY}, learning is back at "
            f"{RECOVERED:.0%} of its accept rate of the week before {said('learning')}, "
            f"markov1 {said('markov1')}."
        )
    parts.append(
        "The thesis' agent suggests only what the user's room offers, and with no agenda it "
        "has nothing to tell one want from another."
    )
    if level.get("two-history"):
        parts.append(
            "Where the want depends on the two before, GLAS's local search does not always "
            "find the tree that tells the two histories apart; on the seeds where it keeps a "
            "first-order tree it does no better than markov1."
        )
    return " ".join(parts)
