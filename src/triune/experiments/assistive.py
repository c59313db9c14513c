"""The assistive suggestion agent (thesis chapter 4): the cost study of Figure 4.7 and the
activation dynamics of Figures 4.8–4.10, on the default building (Figure 4.4, reconstructed)."""

from __future__ import annotations

import datetime as dt
import statistics
from collections import Counter
from collections.abc import Callable
from typing import Any

import numpy as np

from triune._graphviz import render
from triune.assistive import Building, Suggester, assemble, load_building, parse_agenda
from triune.assistive._render import building_dot, network_dot
from triune.assistive._study import SCENARIOS, reach, study
from triune.bn import Recorder
from triune.experiments._registry import Check, Context, Figure, Outcome, register

COFFEE_AGENDA = """BEGIN:VCALENDAR
VERSION:2.0
PRODID:-//triune//assistive//EN
BEGIN:VEVENT
UID:coffee@triune
SUMMARY:COFFEE
DTSTART:20260302T100000
DTEND:20260302T110000
END:VEVENT
END:VCALENDAR
"""
BEFORE_COFFEE = dt.datetime(2026, 3, 2, 9, 0)
DURING_COFFEE = dt.datetime(2026, 3, 2, 10, 30)


def record(
    agent: Suggester, steps: int, before_step: Callable[[int], None] | None = None
) -> tuple[Recorder, list[tuple[int, str]]]:
    """Run ``agent`` for ``steps``; return every step and the suggestions made (step, SU_...)."""
    recorder = Recorder(agent.network)
    made = []
    for t in range(steps):
        if before_step is not None:
            before_step(t)
        result, suggestion = agent.step()
        recorder.append(result)
        if suggestion:
            made.append((t, suggestion))
    return recorder, made


def hall1_run(steps: int = 120, coffee_at: int = 60) -> tuple[Recorder, list[tuple[int, str]]]:
    """Figure 4.8: at HALL1, no objectives; the agenda's COFFEE event begins at ``coffee_at``."""
    agent = Suggester(load_building(), agenda=parse_agenda(COFFEE_AGENDA))
    agent.controller.at("HALL1")
    agent.controller.set_time(BEFORE_COFFEE)

    def coffee_time(t: int) -> None:
        if t == coffee_at:
            agent.controller.set_time(DURING_COFFEE)

    return record(agent, steps, coffee_time)


def room3_run(steps: int = 300) -> tuple[Recorder, list[tuple[int, str]]]:
    """Figures 4.9 and 4.10: at ROOM3, objectives DO_WATER and DO_RADIO, path COR1 → HALL1."""
    agent = Suggester(load_building())
    agent.controller.at("ROOM3")
    agent.controller.plan_to("HALL1")
    agent.controller.add_objectives(["WATER", "RADIO"])
    return record(agent, steps)


def elv2_run(steps: int = 100) -> tuple[Recorder, list[tuple[int, str]]]:
    """Section 4.6.2: at ELV2 with no objective, path or event."""
    agent = Suggester(load_building())
    agent.controller.at("ELV2")
    return record(agent, steps)


def do_columns(recorder: Recorder) -> list[str]:
    """The DO behaviors."""
    return [n for n in recorder.names if n.startswith("DO_")]


@register(
    "assistive",
    title="The assistive suggestion agent: fewer interactions, and its deliberation",
    reproduces="Figures 4.7, 4.8, 4.9 and 4.10, section 4.6",
)
def run(context: Context) -> Outcome:
    """The cost study (100 runs per scenario) and the three dynamics scenarios."""
    building = load_building()
    runs = 30 if context.quick else 100
    with context.progress.task("assistive", total=4) as task:
        trips = study(building, runs, context.seed)
        task.advance()
        hall1, hall1_made = hall1_run()
        task.advance()
        room3, room3_made = room3_run()
        task.advance()
        elv2, elv2_made = elv2_run()
        task.advance()

    names = [s.name for s in SCENARIOS]
    totals = {name: [t.total for t in trips[name]] for name in names}
    summary: dict[str, dict[str, Any]] = {
        name: {
            "mean": float(np.mean(v)),
            "std": float(np.std(v)),
            "median": float(np.median(v)),
            "quartiles": [float(q) for q in np.percentile(v, [25, 75])],
            "mean_actions": float(np.mean([t.actions for t in trips[name]])),
            "mean_navigation": float(np.mean([t.navigation for t in trips[name]])),
            "mean_accepted": float(np.mean([t.accepted for t in trips[name]])),
            "suggestions_offered": sum(t.offered for t in trips[name]),
            "suggestions_accepted": sum(t.accepted for t in trips[name]),
        }
        for name, v in totals.items()
    }
    anova = _anova([totals[n] for n in names[:3]])
    no, yes, yes36, no36 = (summary[n]["mean"] for n in names)

    after = [s for t, s in hall1_made if t >= 60]
    counts_after = Counter(after)
    do3 = do_columns(room3)
    early = room3.activations()[:20]
    early_best = [
        do3[int(np.argmax([early[t, room3.names.index(n)] for n in do3]))] for t in range(20)
    ]
    steady = room3.activations()[-1]
    radio = steady[room3.names.index("DO_RADIO_AT_ROOM1")]
    water2 = steady[room3.names.index("DO_WATER_AT_ROOM2")]
    elv2_do = elv2.activations()[:, [elv2.names.index(n) for n in do_columns(elv2)]]
    numbers = {
        "cost_study": {
            "runs": runs,
            "menu": {
                "main": reach(9),
                "do_9": reach(9),
                "do_36": reach(36),
                "rooms": reach(len(building.rooms)),
            },
            "summary": summary,
            "anova_three_scenarios": anova,
            "totals": totals,
        },
        "figure_4_8": {"suggestions": hall1_made, "after_coffee": dict(counts_after)},
        "figure_4_9": {"suggestions": room3_made, "highest_do_first_20_steps": early_best},
        "figure_4_10": {"DO_RADIO_AT_ROOM1": float(radio), "DO_WATER_AT_ROOM2": float(water2)},
        "elv2": {"max_do_activation": float(elv2_do.max()), "suggestions": elv2_made},
    }
    checks = [
        Check(
            "mean interactions with the suggestion agent, against without",
            "lower",
            f"{yes:.1f} against {no:.1f} ({yes / no - 1:+.0%})",
            yes < no,
        ),
        Check(
            "with 36 options, against its own no-suggestion cost",
            "a larger reduction",
            f"{yes36:.1f} against {no36:.1f} ({yes36 / no36 - 1:+.0%})",
            yes36 / no36 < yes / no,
        ),
        Check(
            "one-way ANOVA over the three scenarios, p",
            "4.52e-74",
            "—" if anova["p"] is None else f"{anova['p']:.3g} (F = {anova['F']:.1f})",
            None if anova["p"] is None else anova["p"] < 1e-10,
            "the thesis' p; ours from the same design (100 runs per scenario)",
        ),
        Check(
            "HALL1: suggestions are HALL1's points of interest only",
            "water, coffee, orange juice",
            ", ".join(sorted({s for _, s in hall1_made})),
            {s for _, s in hall1_made} <= {"SU_WATER", "SU_COFFEE", "SU_OJ"},
        ),
        Check(
            "HALL1: the first suggestion",
            "after some deliberation (10 s in Figure 4.8)",
            f"step {hall1_made[0][0]}" if hall1_made else "none",
            bool(hall1_made) and hall1_made[0][0] > 0,
        ),
        Check(
            "HALL1 after TIME_COFFEE: the most frequent suggestion",
            "coffee",
            counts_after.most_common(1)[0][0] if counts_after else "none",
            bool(counts_after) and counts_after.most_common(1)[0][0] == "SU_COFFEE",
            ", ".join(f"{k} {v}" for k, v in counts_after.most_common()),
        ),
        Check(
            "ROOM3: the most activated DO behavior in the first 20 steps",
            "DO_WATER at HALL1",
            Counter(early_best).most_common(1)[0][0],
            Counter(early_best).most_common(1)[0][0] == "DO_WATER_AT_HALL1",
        ),
        Check(
            "ROOM3 at steady state: DO_RADIO at ROOM1 against DO_WATER at ROOM2",
            "higher",
            f"{radio:.4f} against {water2:.4f}",
            bool(radio > water2),
            "Figure 4.10",
        ),
        Check(
            "ELV2 with nothing: DO activations and suggestions",
            "all zero, none",
            f"max {elv2_do.max():g}, {len(elv2_made)} suggestions",
            float(elv2_do.max()) == 0.0 and not elv2_made,
        ),
    ]
    figures = _drawings(context, building) + _plots(context, totals, hall1, room3, elv2, names)
    nav = summary[names[0]]["mean_navigation"]
    offered = summary[names[1]]["suggestions_offered"]
    taken = summary[names[1]]["suggestions_accepted"]
    text = (
        f"**Cost study (Figure 4.7).** {runs} bot runs per scenario, each with three random "
        "distinct objectives and a random start room, the same draws in every scenario. Menus: "
        f"reaching an option costs the middle of its menu (main menu and 9-option DO menu: "
        f"{reach(9)}; 36 options: {reach(36)}; rooms: {reach(len(building.rooms))}). Navigation "
        f"costs {nav:.1f} interactions per run on average in every scenario (it is included in the "
        "totals).\n\n"
        "| scenario | mean ± sd | median (quartiles) | actions | navigation | suggestions taken |\n"
        "|---|---:|---:|---:|---:|---:|\n"
        + "\n".join(
            f"| {n} | {s['mean']:.1f} ± {s['std']:.1f} | {s['median']:g} ({s['quartiles'][0]:g}–"
            f"{s['quartiles'][1]:g}) | {s['mean_actions']:.1f} | {s['mean_navigation']:.1f} | "
            f"{s['mean_accepted']:.2f} |"
            for n, s in summary.items()
        )
        + f"\n\nWith the suggestion agent the bot looked at {offered} suggestions and took "
        f"{taken} ({taken / max(offered, 1):.0%}): the agent knows the objectives (once-only goals "
        "DO_<action>), so it mostly suggests what the bot came for. With 36 options per DO menu "
        "each accepted suggestion saves more.\n\n"
        f"**Dynamics (Figures 4.8–4.10).** At HALL1 with nothing to do, the first suggestion "
        f"comes at step {hall1_made[0][0] if hall1_made else '—'}; once the agenda's COFFEE event "
        f"begins (step 60), {counts_after.get('SU_COFFEE', 0)} of {len(after)} suggestions are "
        "coffee. At ROOM3 with the objectives water and radio and the path COR1 → HALL1, nothing "
        "can be suggested (ROOM3 has no point of interest), but DO_WATER at HALL1 leads the DO "
        "behaviors, and at steady state DO_RADIO at ROOM1 stays above DO_WATER at ROOM2. At ELV2 "
        "with nothing, no DO behavior moves and nothing is suggested (GO behaviors gain energy "
        "from AT_ELV2 through their soft preconditions, but are never executable)."
    )
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=checks)


def _anova(groups: list[list[int]]) -> dict[str, Any]:
    """One-way ANOVA: F by hand, p from scipy when it is installed."""
    values = [np.asarray(g, dtype=float) for g in groups]
    grand = np.concatenate(values).mean()
    between = sum(len(v) * (v.mean() - grand) ** 2 for v in values)
    within = sum(((v - v.mean()) ** 2).sum() for v in values)
    df_b, df_w = len(values) - 1, sum(len(v) for v in values) - len(values)
    f = float((between / df_b) / (within / df_w)) if within > 0 else float("inf")
    try:
        from scipy import stats
    except ImportError:
        return {"F": f, "p": None, "df": [df_b, df_w]}
    return {"F": f, "p": float(stats.f.sf(f, df_b, df_w)), "df": [df_b, df_w]}


def _drawings(context: Context, building: Building) -> list[Figure]:
    """The building and the assembled network, when Graphviz is installed."""
    out = []
    for stem, dot, caption, reproduces, note in (
        ("assistive-figure-4.4", building_dot(building), "The default building, by floor.",
         "Figure 4.4", "Our reconstruction: the thesis' figure is not in its text."),
        ("assistive-figure-4.6", network_dot(building), "The assembled behavior network.",
         "Figure 4.6", f"{len(assemble(building).behaviors)} behaviors: DO in the solid frame, GO "
         "in the dashed one; conflicter links red with arrows, successor links without."),
    ):  # fmt: skip
        path, relative = context.figure_path(stem, ".svg")
        if render(dot, path).drawn:
            out.append(Figure(relative, caption, reproduces, note))
    return out


def _plots(
    context: Context,
    totals: dict[str, list[int]],
    hall1: Recorder,
    room3: Recorder,
    elv2: Recorder,
    names: list[str],
) -> list[Figure]:
    plt = context.pyplot()
    if plt is None:
        return []
    out = []
    path, relative = context.figure_path("assistive-figure-4.7")
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.boxplot([totals[n] for n in names], patch_artist=True, boxprops={"facecolor": "#c6d9f0"})
    ax.set_xticks(range(1, len(names) + 1), [n.replace(", ", ",\n") for n in names], fontsize=8)
    ax.set_ylabel("interactions per run")
    ax.set_title(
        "Interactions to do three objectives (Figure 4.7; the fourth box is our reference)"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    means = [statistics.mean(totals[n]) for n in names]
    out.append(
        Figure(
            relative,
            "Interactions per run in each scenario.",
            "Figure 4.7",
            "Same ordering as the thesis' first three boxes: "
            + ", ".join(f"{n} {m:.1f}" for n, m in zip(names, means, strict=True))
            + ".",
        )
    )
    for stem, recorder, title, reproduces, note, window in (
        (
            "assistive-figure-4.8",
            hall1,
            "At HALL1, no objectives; TIME_COFFEE from step 60",
            "Figure 4.8",
            "The first suggestion follows deliberation; coffee leads after TIME_COFFEE.",
            None,
        ),
        (
            "assistive-figure-4.9",
            room3,
            "At ROOM3, objectives water and radio, path COR1 → HALL1",
            "Figure 4.9",
            "DO_WATER at HALL1 leads the DO behaviors from the first step.",
            (0, 60),
        ),
        (
            "assistive-figure-4.10",
            room3,
            "The same, at steady state",
            "Figure 4.10",
            "DO_RADIO at ROOM1 above DO_WATER at ROOM2, as in the thesis.",
            (200, 300),
        ),
        (
            "assistive-elv2",
            elv2,
            "At ELV2 with nothing (DO behaviors only)",
            "section 4.6.2",
            "Every DO behavior stays at zero; nothing is suggested.",
            None,
        ),
    ):
        path, relative = context.figure_path(stem)
        fig, ax = plt.subplots(figsize=(9, 4.5))
        part = (
            recorder
            if window is None
            else Recorder(
                recorder.network, [r for r in recorder.results if window[0] <= r.step < window[1]]
            )
        )
        part.plot(ax=ax, behaviors=do_columns(part), title=title, theta=window is None)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        out.append(Figure(relative, title + ".", reproduces, note))
    return out
