"""The continuous explorer: the extended network against the spBN and Maes' in a world of degrees.

Hunger and energy are truth values in [0, 1] (:class:`~triune.envs.ForagerWorld`). The
extended network reads them as they are; the spBN and Maes' network see a proposition true
when its value is at least 0.5. All three run in the same seeded worlds, over a sweep of the
goals' energy γ and the threshold θ (the other parameters are the thesis').
"""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.bn import Parameters
from triune.bn.forager import FORAGER_KINDS, forager_network
from triune.envs import ForagerWorld
from triune.envs.forager import FORAGING_EFFORT, HUNGRY_AT
from triune.experiments._registry import Check, Context, Outcome, register

_DEFAULT = ForagerWorld()
WORLD = {
    "hunger_rate": _DEFAULT.hunger_rate,
    "find_exploring": _DEFAULT.find_exploring,
    "find_foraging": _DEFAULT.find_foraging,
    "effort_exploring": _DEFAULT.effort,
    "effort_foraging": _DEFAULT.effort * FORAGING_EFFORT,
    "rest": _DEFAULT.rest,
    "true_from": HUNGRY_AT,
}
"""The forager world's constants, as the report states them."""

NAMES = {"maes": "Maes", "spbn": "spBN", "extended": "extended"}
GAMMAS = (0.01, 0.05, 0.2)
"""The goals' energy: the thesis' γ = 0.01 first."""
THETAS = (0.1, 0.3)
BEST = (0.2, 0.1)
"""(γ, θ) of the comparison the checks make."""


def run_forager(kind: str, seed: int, ticks: int, gamma: float, theta: float) -> dict[str, Any]:
    """Run one network in the world of ``seed``; return its meals and shares of time."""
    network = forager_network(kind, Parameters(gamma=gamma, theta=theta))
    world = ForagerWorld(seed=seed)
    graded = network.mode.syntax.truth_values  # the mode reads degrees as they are
    for _ in range(ticks):
        network.set_state(world.truth() if graded else world.propositions())
        world.act(network.step().ran)
    return {
        "meals": len(world.meals),
        "meals_before_hungry": sum(hunger < HUNGRY_AT for _, hunger in world.meals),
        "share_hungry": world.hungry_ticks / ticks,
        "share_idle": world.idle_ticks / ticks,
    }


def _run_item(item: tuple[str, int, int, float, float]) -> dict[str, Any]:
    """:func:`run_forager` on one item (picklable, for the context's processes)."""
    return run_forager(*item)


def _mean(runs: list[dict[str, Any]]) -> dict[str, float]:
    return {key: float(np.mean([r[key] for r in runs])) for key in runs[0]}


@register(
    "continuous-explorer",
    title="The continuous explorer: the extended network against the spBN and Maes'",
    reproduces="an extension: Dorer's extended networks, which the thesis names as future work",
)
def run(context: Context) -> Outcome:
    """Run the three networks over seeds and a sweep of γ and θ."""
    seeds = [context.seed + i for i in range(3 if context.quick else 10)]
    ticks = 200 if context.quick else 500
    settings = [(g, t, kind) for g in GAMMAS for t in THETAS for kind in FORAGER_KINDS]
    items = [(kind, s, ticks, g, t) for g, t, kind in settings for s in seeds]
    with context.progress.task(
        f"three foragers, {len(seeds)} seeds, {len(GAMMAS) * len(THETAS)} settings",
        total=len(items),
    ) as task:
        runs = context.map(_run_item, items, task)
    rows: list[dict[str, Any]] = []
    for k, (gamma, theta, kind) in enumerate(settings):
        mean = _mean(runs[k * len(seeds) : (k + 1) * len(seeds)])
        rows.append({"gamma": gamma, "theta": theta, "kind": kind, **mean})

    def at(gamma: float, theta: float, kind: str) -> dict[str, Any]:
        return next(r for r in rows if (r["gamma"], r["theta"], r["kind"]) == (gamma, theta, kind))

    best_ext, best_spbn = at(*BEST, "extended"), at(*BEST, "spbn")
    thesis_ext, thesis_spbn = at(GAMMAS[0], BEST[1], "extended"), at(GAMMAS[0], BEST[1], "spbn")
    setting = f"γ = {BEST[0]:g}, θ = {BEST[1]:g}"
    checks = [
        Check(
            f"time hungry, extended against spBN, at {setting}",
            "less: read as a degree, hunger moves EAT and FORAGE before it reaches 0.5",
            f"{best_ext['share_hungry']:.1%} against {best_spbn['share_hungry']:.1%}",
            best_ext["share_hungry"] < best_spbn["share_hungry"],
            reference_source="ours",
        ),
        Check(
            f"time idle, extended against spBN, at {setting}",
            "more: with preconditions partly true, α·e falls short of θ_now more often",
            f"{best_ext['share_idle']:.1%} against {best_spbn['share_idle']:.1%}",
            best_ext["share_idle"] > best_spbn["share_idle"],
            reference_source="ours",
        ),
        Check(
            f"time hungry at the thesis' γ = {GAMMAS[0]:g} (θ = {BEST[1]:g}), extended against "
            "spBN",
            "more: goal energy weighed by how untrue each goal is needs a larger γ",
            f"{thesis_ext['share_hungry']:.1%} against {thesis_spbn['share_hungry']:.1%}",
            thesis_ext["share_hungry"] > thesis_spbn["share_hungry"],
            reference_source="ours",
        ),
        Check(
            "meals the Maes network eats before it is hungry, every setting",
            "none: hungry is a precondition of its EAT",
            f"{sum(r['meals_before_hungry'] for r in rows if r['kind'] == 'maes'):g}",
            all(r["meals_before_hungry"] == 0 for r in rows if r["kind"] == "maes"),
            reference_source="ours",
        ),
    ]
    text = _text(len(seeds), ticks, rows) + _finding(
        rows, best_ext, best_spbn, thesis_ext, thesis_spbn
    )
    parameters = {"phi": Parameters().phi, "delta": Parameters().delta, "pi": Parameters().pi}
    numbers = {
        "seeds": seeds,
        "ticks": ticks,
        "world": WORLD,
        "parameters": parameters,
        "rows": rows,
    }
    return Outcome(summary=text, numbers=numbers, checks=checks)


def _text(seeds: int, ticks: int, rows: list[dict[str, Any]]) -> str:
    """The set-up and the table, from the world's constants and the rows."""
    w, p = WORLD, Parameters()
    return (
        f"Three networks drove the same seeded worlds ({seeds} seeds, {ticks} ticks): "
        f"hunger grows by {w['hunger_rate']:g} a tick; exploring finds food with probability "
        f"{w['find_exploring']:g} and spends {w['effort_exploring']:g} energy, foraging finds it "
        f"with {w['find_foraging']:g} and spends {w['effort_foraging']:g}, resting restores "
        f"{w['rest']:g}. The extended network reads hunger and energy as truth values; the spBN "
        f"and Maes' see a proposition true from {w['true_from']:g}. φ = {p.phi:g}, "
        f"δ = {p.delta:g}, π = {p.pi:g} (the thesis'); γ and θ swept. "
        "Shares are of the ticks; a tick is idle when no behavior ran.\n\n"
        "| γ | θ | network | meals | before hungry | time hungry | time idle |\n"
        "|---:|---:|---|---:|---:|---:|---:|\n"
        + "\n".join(
            f"| {r['gamma']:g} | {r['theta']:g} | {NAMES[r['kind']]} | {r['meals']:.1f} | "
            f"{r['meals_before_hungry']:.1f} | {r['share_hungry']:.1%} | {r['share_idle']:.1%} |"
            for r in rows
        )
        + "\n\n"
    )


def _finding(
    rows: list[dict[str, Any]],
    best_ext: dict[str, Any],
    best_spbn: dict[str, Any],
    thesis_ext: dict[str, Any],
    thesis_spbn: dict[str, Any],
) -> str:
    fewer = [
        f"γ = {r['gamma']:g}, θ = {r['theta']:g}"
        for r in rows
        if r["kind"] == "extended"
        and r["share_hungry"]
        < next(
            s["share_hungry"]
            for s in rows
            if s["kind"] == "spbn" and (s["gamma"], s["theta"]) == (r["gamma"], r["theta"])
        )
    ]
    where = "; ".join(fewer) if fewer else "no setting of the sweep"
    maes = next(r for r in rows if r["kind"] == "maes" and (r["gamma"], r["theta"]) == BEST)
    return (
        f"The extended network is hungry less of the time than the spBN at {where}. At "
        f"γ = {BEST[0]:g}, θ = {BEST[1]:g} it is hungry {best_ext['share_hungry']:.1%} of the "
        f"time against {best_spbn['share_hungry']:.1%} and idle {best_ext['share_idle']:.1%} "
        f"against {best_spbn['share_idle']:.1%}; Maes' network there is hungry "
        f"{maes['share_hungry']:.1%} of the time. "
        f"At the thesis' γ = {GAMMAS[0]:g} it is hungry "
        f"{thesis_ext['share_hungry']:.1%} of the time against {thesis_spbn['share_hungry']:.1%}: "
        "its goals give energy in proportion to how untrue they are and to their relevance, "
        "which at that γ is too little against the energy the state spreads."
    )
