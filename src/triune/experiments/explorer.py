"""The explorer (thesis Tables 4.1 and 4.2, section 4.3): Maes' network against the spBN.

Both networks drive the same seeded :class:`~triune.envs.ExplorerWorld`: each
tick the world's propositions become the network's state, the network steps,
and the selected behavior (if any) acts. The world draws its chance every tick,
so both agents meet the same luck at the same tick.

θ = 0.3 here: the world's hunger grows to ``hungry`` in ten ticks, and with the
default θ = 1 a network deliberates about as long before each selection, so
that neither agent acts often enough to meet food before it is hungry (the
sweep over θ in the report shows it).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.bn import BehaviorNetwork, Parameters
from triune.bn.explorer import table_4_1, table_4_2
from triune.envs import ExplorerWorld
from triune.experiments._registry import Check, Context, Figure, Outcome, register

_DEFAULT = ExplorerWorld()
WORLD = {
    "hunger_rate": _DEFAULT.hunger_rate,
    "hungry_at": _DEFAULT.hungry_at,
    "find_exploring": _DEFAULT.find_exploring,
    "find_foraging": _DEFAULT.find_foraging,
}
"""The explorer world's constants, as the report states them."""

THETA = 0.3
AGENTS = {"maes": ("Maes (Table 4.1)", table_4_1), "spbn": ("spBN (Table 4.2)", table_4_2)}


def run_agent(agent: str, seed: int, ticks: int, theta: float = THETA) -> dict[str, Any]:
    """Run one agent in the world of ``seed`` for ``ticks`` ticks; return its series and counts."""
    network: BehaviorNetwork = AGENTS[agent][1](Parameters(theta=theta))
    world = ExplorerWorld(seed=seed)
    hunger, food, actions, hungry = [], [], [], 0
    for _ in range(ticks):
        network.set_state(world.propositions())
        result = network.step()
        hunger.append(world.hunger)
        food.append(world.food)
        hungry += int(world.hungry)
        actions.append(result.selected)
        world.act(result.selected)
    early = [m.tick for m in world.meals if not m.hungry]
    return {
        "agent": agent,
        "seed": seed,
        "ticks": ticks,
        "meals": len(world.meals),
        "meals_before_hungry": len(early),
        "share_hungry": hungry / ticks,
        "selections": sum(a is not None for a in actions),
        "hunger": hunger,
        "food": food,
        "actions": actions,
        "meal_ticks": [m.tick for m in world.meals],
        "early_meal_ticks": early,
    }


def _run_item(item: tuple[str, int, int, float]) -> dict[str, Any]:
    """:func:`run_agent` on one (agent, seed, ticks, θ) (picklable, for the processes)."""
    return run_agent(*item)


def _summary(runs: list[dict[str, Any]]) -> dict[str, Any]:
    keys = ("meals", "meals_before_hungry", "share_hungry", "selections")
    return {
        f"{k}_{stat}": float(fn([r[k] for r in runs]))
        for k in keys
        for stat, fn in (("mean", np.mean), ("std", np.std), ("min", np.min))
    }


@register(
    "explorer",
    title="The explorer: Maes' network against the soft-preconditions network",
    reproduces="Tables 4.1 and 4.2, section 4.3 (no numbers in the thesis)",
)
def run(context: Context) -> Outcome:
    """Run both agents over several seeds, and sweep θ."""
    seeds = [context.seed + i for i in range(3 if context.quick else 10)]
    ticks = 200 if context.quick else 500
    thetas = [0.1, 0.3, 1.0] if context.quick else [0.1, 0.2, 0.3, 0.5, 1.0]
    runs: dict[str, list[dict[str, Any]]] = {agent: [] for agent in AGENTS}
    sweep: list[dict[str, Any]] = []
    with context.progress.task(
        f"two explorers, {len(seeds)} seeds, {len(thetas)} values of θ",
        total=len(seeds) * len(AGENTS) * (1 + len(thetas)),
    ) as task:
        items = [(agent, seed, ticks, THETA) for agent in AGENTS for seed in seeds]
        items += [(a, s, ticks, t) for t in thetas for a in AGENTS for s in seeds]
        results = iter(context.map(_run_item, items, task))
        for agent in AGENTS:
            runs[agent] = [next(results) for _ in seeds]
        for theta in thetas:
            for agent in AGENTS:
                batch = [next(results) for _ in seeds]
                sweep.append({"theta": theta, "agent": agent, **_summary(batch)})

    per_seed = {
        agent: [{k: v for k, v in r.items() if not isinstance(v, list)} for r in agent_runs]
        for agent, agent_runs in runs.items()
    }
    summary = {agent: _summary(agent_runs) for agent, agent_runs in runs.items()}
    numbers = {
        "theta": THETA,
        "seeds": seeds,
        "ticks": ticks,
        "world": WORLD,
        "pi": Parameters().pi,
        "summary": summary,
        "per_seed": per_seed,
        "theta_sweep": sweep,
    }
    checks = _checks(summary, runs, sweep, thetas)
    figures = _plot(
        context, runs, sweep, seeds, described=bool(checks[0].agrees and checks[1].agrees)
    )
    text = _text(summary, runs, sweep, ticks)
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=checks)


def _checks(
    summary: dict[str, Any],
    runs: dict[str, list[dict[str, Any]]],
    sweep: list[dict[str, Any]],
    thetas: list[float],
) -> list[Check]:
    """Section 4.2 and 4.3's claims about the two explorers, against the runs."""
    seeds = [r["seed"] for r in runs["maes"]]
    maes_early = [r["meals_before_hungry"] for r in runs["maes"]]
    spbn_early = [r["meals_before_hungry"] for r in runs["spbn"]]
    s, m = summary["spbn"], summary["maes"]
    eats_early = _thetas_eating_early(sweep)
    return [
        Check(
            "meals the Maes agent eats before it is hungry",
            "none: hungry is a precondition of EAT (section 4.2)",
            f"{sum(maes_early)} over {len(seeds)} seeds",
            sum(maes_early) == 0,
        ),
        Check(
            "seeds in which the spBN agent eats food it finds before it is hungry",
            "it can (section 4.3)",
            f"{sum(e > 0 for e in spbn_early)} of {len(seeds)}",
            all(e > 0 for e in spbn_early),
            f"agrees when it does in every seed, at θ = {THETA:g}; "
            f"{s['meals_before_hungry_mean']:.1f} such meals per run on average",
        ),
        Check(
            "share of time hungry, spBN against Maes",
            "less: eating early 'avoids the need to go hungry' (section 4.2)",
            f"{s['share_hungry_mean']:.1%} against {m['share_hungry_mean']:.1%}",
            s["share_hungry_mean"] < m["share_hungry_mean"],
            f"at θ = {THETA:g}",
        ),
        Check(
            "values of θ at which the spBN agent eats before it is hungry in every seed",
            "no θ given (section 4.3)",
            ", ".join(f"{t:g}" for t in eats_early) or "none",
            None,
            f"swept: {', '.join(f'{t:g}' for t in thetas)}",
            not_comparable="the thesis gives no θ; this says where the claim above holds",
        ),
    ]


def _text(
    summary: dict[str, Any],
    runs: dict[str, list[dict[str, Any]]],
    sweep: list[dict[str, Any]],
    ticks: int,
) -> str:
    """The explorers' runs in words and a table, from their numbers."""
    seeds = [r["seed"] for r in runs["maes"]]
    maes_early = [r["meals_before_hungry"] for r in runs["maes"]]
    s, m = summary["spbn"], summary["maes"]
    eats_early = _thetas_eating_early(sweep)
    maes_early_text = (
        "none before it was hungry"
        if sum(maes_early) == 0
        else f"{m['meals_before_hungry_mean']:.1f} of them before it was hungry"
    )
    return (
        f"Both explorers ran {ticks} ticks in the same seeded worlds ({len(seeds)} seeds, "
        f"θ = {THETA:g}, the thesis' φ, γ, δ, π = {Parameters().pi:g}). Hunger grows by "
        f"{WORLD['hunger_rate']:g} a tick (hungry from {WORLD['hungry_at']:g}); exploring finds "
        f"food with probability {WORLD['find_exploring']:g}, foraging with "
        f"{WORLD['find_foraging']:g}. "
        f"The Maes agent ate {m['meals_mean']:.1f} meals a run, {maes_early_text}, and "
        f"was hungry {m['share_hungry_mean']:.1%} of the time; the spBN agent ate "
        f"{s['meals_mean']:.1f}, {s['meals_before_hungry_mean']:.1f} of them before it was "
        f"hungry, and was hungry {s['share_hungry_mean']:.1%} of the time.\n\n"
        "| θ | agent | meals | meals before hungry | time hungry | selections |\n"
        "|---:|---|---:|---:|---:|---:|\n"
        + "\n".join(
            f"| {row['theta']:g} | {AGENTS[row['agent']][0]} | {row['meals_mean']:.1f} | "
            f"{row['meals_before_hungry_mean']:.1f} | {row['share_hungry_mean']:.1%} | "
            f"{row['selections_mean']:.0f} |"
            for row in sweep
        )
        + "\n\n"
        + _theta_note(sweep, eats_early)
    )


def _thetas_eating_early(sweep: list[dict[str, Any]]) -> list[float]:
    """The θ at which the spBN agent ate before it was hungry in every seed."""
    return [
        row["theta"]
        for row in sweep
        if row["agent"] == "spbn" and row["meals_before_hungry_min"] > 0
    ]


def _theta_note(sweep: list[dict[str, Any]], eats_early: list[float]) -> str:
    top = max(row["theta"] for row in sweep)
    maes, spbn = ({row["agent"]: row for row in sweep if row["theta"] == top}[a] for a in AGENTS)
    holds = (
        f"The spBN agent eats before it is hungry in every seed at θ = "
        f"{', '.join(f'{t:g}' for t in eats_early)}"
        if eats_early
        else "At no θ of the sweep does the spBN agent eat before it is hungry in every seed"
    )
    default = Parameters().theta
    at_default = (
        f", not at the default θ = {default:g}"
        if default not in eats_early and any(row["theta"] == default for row in sweep)
        else ""
    )
    return (
        f"{holds}{at_default}. At θ = {top:g} the agents made {maes['selections_mean']:.0f} and "
        f"{spbn['selections_mean']:.0f} selections a run and the spBN agent ate "
        f"{spbn['meals_before_hungry_mean']:.1f} meals before it was hungry: a network "
        "deliberates before each selection until θ_now has decayed to its strongest executable "
        "behavior, and with a high θ that takes about as long as hunger takes to grow."
    )


def _plot(
    context: Context,
    runs: dict[str, list[dict[str, Any]]],
    sweep: list[dict[str, Any]],
    seeds: list[int],
    *,
    described: bool,
) -> list[Figure]:
    plt = context.pyplot()
    if plt is None:
        return []
    path, relative = context.figure_path("explorer")
    fig = plt.figure(figsize=(10, 7.5))
    grid = fig.add_gridspec(2, 3, width_ratios=[3, 3, 2])
    for panel, agent in enumerate(AGENTS):
        _draw_run(fig.add_subplot(grid[panel, :2]), runs[agent][0], agent, legend=panel == 1)
    at_theta = _draw_means(fig.add_subplot(grid[:, 2]), sweep, seeds)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    maes, spbn = at_theta["maes"], at_theta["spbn"]
    return [
        Figure(
            relative,
            "Hunger and actions of both explorers in the same world, and their means over seeds.",
            "Tables 4.1 and 4.2 (the behavior the thesis describes in section 4.3)",
            (
                "Qualitative, as the thesis describes"
                if described
                else "Qualitative, and not as the thesis describes"
            )
            + f": the spBN agent ate {spbn['meals_before_hungry_mean']:.1f} meals per run before "
            f"it was hungry, the Maes agent {maes['meals_before_hungry_mean']:.1f} "
            f"(θ = {THETA:g}).",
        )
    ]


def _draw_run(ax: Any, series: dict[str, Any], agent: str, *, legend: bool) -> None:
    """One run's hunger, food, actions and early meals, over its first 150 ticks."""
    shown = 150
    marks = {
        "EXPLORE": ("tab:blue", 1.08),
        "FORAGE": ("tab:orange", 1.14),
        "EAT": ("tab:green", 1.2),
    }
    ticks = np.arange(min(shown, series["ticks"]))
    ax.plot(ticks, series["hunger"][: ticks.size], color="black", linewidth=1.2, label="hunger")
    ax.axhline(0.5, color="grey", linestyle="--", linewidth=0.8, label="hungry from here")
    food = np.asarray(series["food"][: ticks.size], dtype=bool)
    ax.fill_between(
        ticks,
        0,
        1,
        where=food,
        step="mid",
        transform=ax.get_xaxis_transform(),
        color="tab:green",
        alpha=0.12,
        label="food in hand",
    )
    for action, (color, height) in marks.items():
        at = [t for t in ticks if series["actions"][t] == action]
        ax.scatter(at, [height] * len(at), color=color, marker="|", s=60, label=action)
    early = [t for t in series["early_meal_ticks"] if t < shown]
    ax.scatter(
        early,
        [1.28] * len(early),
        color="tab:green",
        marker="*",
        s=80,
        label="ate before hungry",
    )
    ax.set_ylim(-0.02, 1.35)
    ax.set_title(f"{AGENTS[agent][0]}, seed {series['seed']}", fontsize=10)
    ax.set_ylabel("hunger")
    if legend:
        ax.set_xlabel("tick")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=4)


def _draw_means(bars: Any, sweep: list[dict[str, Any]], seeds: list[int]) -> dict[str, Any]:
    """Both agents' means over the seeds at the thesis' θ, as bars; those means, by agent."""
    at_theta = {row["agent"]: row for row in sweep if row["theta"] == THETA}
    labels = ["meals before\nhungry", "meals", "% time\nhungry"]
    x = np.arange(len(labels))
    for offset, agent in ((-0.2, "maes"), (0.2, "spbn")):
        means = at_theta[agent]
        values = [
            means["meals_before_hungry_mean"],
            means["meals_mean"],
            100 * means["share_hungry_mean"],
        ]
        errors = [
            means["meals_before_hungry_std"],
            means["meals_std"],
            100 * means["share_hungry_std"],
        ]
        bars.bar(x + offset, values, width=0.4, yerr=errors, capsize=3, label=AGENTS[agent][0])
    bars.set_xticks(x, labels, fontsize=8)
    bars.set_title(f"mean over {len(seeds)} seeds (θ = {THETA:g})", fontsize=10)
    bars.legend(fontsize=8)
    return at_theta
