"""The kitchen: concurrent behaviors on separate resources against one behavior a step.

Boiling needs the stove, chopping the hands, serving the hands and both done
(:class:`~triune.envs.KitchenWorld`). The same extended network runs with the resources
``stove`` and ``hands`` (BOIL and CHOP can run in one step) and with one ``body`` that every
behavior uses; both in the same seeded kitchens, over a sweep of θ.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.bn import Parameters
from triune.bn.kitchen import kitchen_network
from triune.envs import KitchenWorld
from triune.experiments._registry import Check, Context, Outcome, register

_DEFAULT = KitchenWorld()
TURNS = {
    "boil": round(1 / _DEFAULT.boil_step),
    "chop": round(1 / _DEFAULT.chop_step),
    "success": _DEFAULT.success,
}
"""Successful turns to boil and to chop, and each turn's chance, as the report states them."""

GAMMA = 0.2
THETAS = (0.05, 0.1, 0.3)
COMPARED = 0.1
"""The θ of the check."""
LIMIT = 1_000
"""Steps after which a kitchen counts as not served."""


def run_kitchen(concurrent: bool, seed: int, theta: float) -> dict[str, Any]:
    """Steps until the meal is served (``None``: not within :data:`LIMIT`), and the turns."""
    network = kitchen_network(concurrent, Parameters(gamma=GAMMA, theta=theta))
    world = KitchenWorld(seed=seed)
    together = 0
    for step in range(LIMIT):
        network.set_state(world.truth())
        ran = network.step().ran
        together += len(ran) > 1
        world.act(ran)
        if world.done:
            return {"steps": step + 1, "together": together, **world.turns}
    return {"steps": None, "together": together, **world.turns}


@register(
    "kitchen",
    title="The kitchen: concurrent behaviors on separate resources against one a step",
    reproduces="an extension: Dorer's resources and concurrent behaviors (thesis: future work)",
)
def run(context: Context) -> Outcome:
    """Serve a meal in each seeded kitchen, concurrently and one behavior a step."""
    seeds = [context.seed + i for i in range(5 if context.quick else 20)]
    rows: list[dict[str, Any]] = []
    with context.progress.task(
        f"two kitchens, {len(seeds)} seeds, {len(THETAS)} values of θ", total=2 * len(THETAS)
    ) as task:
        for theta in THETAS:
            for concurrent in (True, False):
                runs = [run_kitchen(concurrent, s, theta) for s in seeds]
                served = [r["steps"] for r in runs if r["steps"] is not None]
                rows.append(
                    {
                        "theta": theta,
                        "concurrent": concurrent,
                        "served": len(served),
                        "steps_mean": float(np.mean(served)) if served else None,
                        "together_mean": float(np.mean([r["together"] for r in runs])),
                    }
                )
                task.advance()

    def at(theta: float, concurrent: bool) -> dict[str, Any]:
        return next(r for r in rows if (r["theta"], r["concurrent"]) == (theta, concurrent))

    both, one = at(COMPARED, True), at(COMPARED, False)
    all_served = all(r["served"] == len(seeds) for r in rows)
    checks = [
        Check(
            "kitchens served within the step limit, every setting",
            f"all {len(seeds)}",
            ", ".join(f"{r['served']}" for r in rows),
            all_served,
            f"limit {LIMIT} steps",
            reference_source="ours",
        ),
        Check(
            f"steps to serve at θ = {COMPARED:g}, stove and hands against one body",
            "fewer: boiling and chopping can go on at once",
            _steps(both) + " against " + _steps(one),
            all_served and both["steps_mean"] < one["steps_mean"],
            reference_source="ours",
        ),
    ]
    text = (
        f"The same network (γ = {GAMMA:g}, the thesis' φ, δ and π = {Parameters().pi:g}) served "
        f"a meal in {len(seeds)} seeded kitchens: boiling takes {TURNS['boil']:g} successful "
        f"turns at the stove, chopping {TURNS['chop']:g} of the hands, each turn succeeding with "
        f"probability {TURNS['success']:g}; serving needs "
        "the hands and both done. With a stove and hands, behaviors on different resources may "
        "run in the same step; with one body, one behavior runs a step.\n\n"
        "| θ | resources | served | steps to serve | steps with two behaviors |\n"
        "|---:|---|---:|---:|---:|\n"
        + "\n".join(
            f"| {r['theta']:g} | {'stove, hands' if r['concurrent'] else 'one body'} | "
            f"{r['served']} of {len(seeds)} | {_steps(r)} | {r['together_mean']:.1f} |"
            for r in rows
        )
        + "\n\n"
        + _finding(rows)
    )
    numbers = {
        "seeds": seeds,
        "gamma": GAMMA,
        "pi": Parameters().pi,
        "world": TURNS,
        "limit": LIMIT,
        "rows": rows,
        "saved": _saved(rows),
    }
    return Outcome(summary=text, numbers=numbers, checks=checks)


def _saved(rows: list[dict[str, Any]]) -> dict[str, float | None]:
    """At each θ, the share of the steps that concurrency saves (``None``: not comparable)."""
    out: dict[str, float | None] = {}
    for theta in THETAS:
        both, one = (
            next(r for r in rows if (r["theta"], r["concurrent"]) == (theta, c))
            for c in (True, False)
        )
        known = both["steps_mean"] is not None and one["steps_mean"] is not None
        out[f"{theta:g}"] = 1 - both["steps_mean"] / one["steps_mean"] if known else None
    return out


def _steps(row: dict[str, Any]) -> str:
    return "-" if row["steps_mean"] is None else f"{row['steps_mean']:.1f}"


def _finding(rows: list[dict[str, Any]]) -> str:
    parts = []
    for theta in THETAS:
        both, one = (
            next(r for r in rows if (r["theta"], r["concurrent"]) == (theta, c))
            for c in (True, False)
        )
        if both["steps_mean"] is None or one["steps_mean"] is None:
            parts.append(f"at θ = {theta:g} not every kitchen was served")
        elif both["steps_mean"] < one["steps_mean"]:
            saved = 1 - both["steps_mean"] / one["steps_mean"]
            parts.append(f"at θ = {theta:g} concurrency saves {saved:.0%} of the steps")
        else:
            parts.append(
                f"at θ = {theta:g} it saves nothing: two behaviors ran together in "
                f"{both['together_mean']:.1f} steps a kitchen"
            )
    joined = "; ".join(parts)
    return (
        joined[:1].upper()
        + joined[1:]
        + ". Behaviors run together only when both are at or above θ_now in the same step; "
        "after each selection θ_now is back at θ and the activations that ran are reset, so "
        "the higher θ, the more often one behavior crosses it before the other and they take "
        "turns anyway."
    )
