"""The cognitive cycle of chapter 3: the demo mind's spotlight and behavior over many seeds.

Chapter 3 of the thesis describes the architecture (Figures 3.4 and 3.5) and
the cognitive cycle of section 3.3.1 but reports no numbers. This experiment
runs the demo mind of :mod:`triune.demo` and checks the properties the
architecture prescribes: the global workspace gives the spotlight to the most
activated coalition, and the behavior acts only on what is broadcast.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.demo import BEHAVIOR_URGE, COMFORT, Demo
from triune.experiments._registry import Check, Context, Figure, Outcome, register
from triune.trace import CycleRecord

PERCEPTION_COALITION = ("sensor", "perception")


def run_seed(seed: int, cycles: int) -> dict[str, Any]:
    """Run the demo mind for ``cycles`` cycles; return its per-cycle series and counts."""
    demo = Demo(seed)
    temperature, heater, percept_in_spotlight, salience = [], [], [], []
    consistent = 0
    records: list[CycleRecord] = []
    for record in demo.trace(cycles):
        records.append(record)
        spotlight = record.spotlights[0]
        won = spotlight.coalition == PERCEPTION_COALITION
        activation = demo.mind.codelet("perception").activation
        expected = activation > BEHAVIOR_URGE
        consistent += int(won == expected or activation == BEHAVIOR_URGE)
        percept_in_spotlight.append(won)
        salience.append(activation)
        temperature.append(demo.room.temperature)
        heater.append(demo.room.heater)
    half = cycles // 2
    error = np.abs(np.asarray(temperature[half:]) - COMFORT)
    return {
        "seed": seed,
        "cycles": cycles,
        "spotlight_share_perception": float(np.mean(percept_in_spotlight)),
        "spotlight_consistent_cycles": consistent,
        "heating_share": float(np.mean([h == "heat" for h in heater])),
        "mean_abs_error_second_half": float(error.mean()),
        "proc_calls": int(sum(c.proc_count for c in demo.mind.codelets)),
        "failures": demo.mind.failure_count,
        "temperature": [round(t, 4) for t in temperature],
        "heater": heater,
        "percept_in_spotlight": percept_in_spotlight,
        "salience": [round(s, 4) for s in salience],
    }


@register(
    "cognitive-cycle",
    title="The cognitive cycle: spotlight and broadcast in a reactive mind",
    reproduces="Chapter 3, section 3.3.1, Figures 3.4-3.5 (qualitative: no numbers in the thesis)",
)
def run(context: Context) -> Outcome:
    """Run the demo mind over several seeds and summarize its spotlight and behavior."""
    seeds = [context.seed + i for i in range(3 if context.quick else 10)]
    cycles = 100 if context.quick else 500
    per_seed = []
    with context.progress.task(f"demo mind, {len(seeds)} seeds", total=len(seeds)) as task:
        for seed in seeds:
            per_seed.append(run_seed(seed, cycles))
            task.advance()
    total_cycles = cycles * len(seeds)
    consistent = sum(r["spotlight_consistent_cycles"] for r in per_seed)
    share = [r["spotlight_share_perception"] for r in per_seed]
    error = [r["mean_abs_error_second_half"] for r in per_seed]
    failures = sum(r["failures"] for r in per_seed)
    numbers = {
        "seeds": seeds,
        "cycles_per_seed": cycles,
        "behavior_urge": BEHAVIOR_URGE,
        "comfort": COMFORT,
        "spotlight_consistent_share": consistent / total_cycles,
        "spotlight_share_perception_mean": float(np.mean(share)),
        "spotlight_share_perception_std": float(np.std(share)),
        "mean_abs_error_mean": float(np.mean(error)),
        "mean_abs_error_std": float(np.std(error)),
        "failures": failures,
        "per_seed": [
            {
                k: v
                for k, v in r.items()
                if k not in ("temperature", "heater", "percept_in_spotlight", "salience")
            }
            for r in per_seed
        ],
    }
    checks = [
        Check(
            "cycles in which the spotlight went to the most activated coalition",
            "every cycle",
            f"{consistent} of {total_cycles}",
            consistent == total_cycles,
            "our global workspace's rule (the thesis names the spotlight, section 3.3.1, but "
            "gives no rule); ties at exactly the urge are broken at random and count as "
            "consistent",
            reference_source="ours",
        ),
        Check(
            "codelet failures",
            0,
            failures,
            failures == 0,
            "the demo mind must run without failures",
            reference_source="ours",
        ),
    ]
    figures = _plot(context, per_seed[0], f"{consistent} of {total_cycles}")
    summary = (
        f"The demo mind (`triune demo`) ran {cycles} cycles for each of {len(seeds)} seeds. "
        f"The percept held the spotlight in {np.mean(share):.1%} of the cycles "
        f"(std {np.std(share):.1%} across seeds), "
        + (
            "exactly when its salience exceeded "
            if consistent == total_cycles
            else f"and in {total_cycles - consistent} cycles it did not go where its salience "
            "said it should, against "
        )
        + f"the behavior codelet's urge of {BEHAVIOR_URGE:g}; the behavior, which acts only on "
        f"what is broadcast, kept the room within {np.mean(error):.2f} °C of {COMFORT:g} °C on "
        "average over the second half of each run."
    )
    return Outcome(summary=summary, numbers=numbers, figures=figures, checks=checks)


def _plot(context: Context, series: dict[str, Any], consistent: str) -> list[Figure]:
    plt = context.pyplot()
    if plt is None:
        return []
    path, relative = context.figure_path("cognitive-cycle")
    cycles = np.arange(1, series["cycles"] + 1)
    shown = slice(0, min(120, series["cycles"]))
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(8, 5), sharex=True, gridspec_kw={"height_ratios": [3, 1]}
    )
    top.plot(cycles[shown], series["temperature"][shown], color="tab:red", label="room temperature")
    top.axhline(
        COMFORT, color="grey", linestyle="--", linewidth=1, label=f"comfort ({COMFORT:g} °C)"
    )
    spot = np.asarray(series["percept_in_spotlight"][shown])
    top.fill_between(
        cycles[shown],
        0,
        1,
        where=spot,
        transform=top.get_xaxis_transform(),
        step="mid",
        color="tab:blue",
        alpha=0.15,
        label="percept in the spotlight",
    )
    top.set_ylabel("°C")
    top.legend(loc="lower right", fontsize=8)
    bottom.step(
        cycles[shown],
        series["salience"][shown],
        where="mid",
        color="tab:blue",
        label="perception activation",
    )
    bottom.axhline(BEHAVIOR_URGE, color="tab:green", linewidth=1, label="behavior activation")
    bottom.set_ylabel("activation")
    bottom.set_xlabel("cognitive cycle")
    bottom.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"Demo mind, seed {series['seed']}: spotlight and behavior")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [
        Figure(
            relative,
            "Room temperature and the perception coalition's activation; shaded: cycles in which "
            "the percept was broadcast.",
            "the cognitive cycle of section 3.3.1",
            "Qualitative: the thesis shows no such plot. The spotlight went to the more activated "
            f"coalition in {consistent} cycles over all seeds.",
        )
    ]
