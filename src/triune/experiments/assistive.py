"""The assistive suggestion agent (thesis chapter 4).

The cost study of Figure 4.7 and the activation dynamics of Figures 4.8–4.10, on the default
building (Figure 4.4, reconstructed).
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Any

import numpy as np

from triune.assistive import (
    COST_MODELS,
    SCENARIOS,
    Cost,
    Trip,
    costs,
    load_building,
    reach,
    study,
)
from triune.bn import Recorder
from triune.experiments._assistive_figures import drawings, plots
from triune.experiments._assistive_scenarios import (
    BOXES,
    COFFEE_LEADS,
    ELV2_STILL,
    FEWER,
    FEWER_36,
    FIGURE_4_8_FIRST,
    FIRST_AFTER,
    RADIO_ABOVE,
    THESIS_P,
    WATER_LEADS,
    do_columns,
    elv2_run,
    hall1_run,
    room3_run,
)
from triune.experiments._registry import Check, Context, Outcome, register


@register(
    "assistive",
    title="The assistive suggestion agent: fewer interactions, and its deliberation",
    reproduces="Figures 4.7, 4.8, 4.9 and 4.10, section 4.6",
    extras=("agenda",),
)
def run(context: Context) -> Outcome:
    """The cost study (100 runs per scenario) and the three dynamics scenarios."""
    building = load_building()
    runs = 30 if context.quick else 100
    with context.progress.task(
        f"cost study ({runs} runs × {len(SCENARIOS)} scenarios) and three dynamics runs", total=4
    ) as task:
        trips = study(building, runs, context.seed)
        task.advance()
        hall1, hall1_made = hall1_run()
        task.advance()
        room3, room3_made = room3_run()
        task.advance()
        elv2, elv2_made = elv2_run()
        task.advance()

    names = [s.name for s in SCENARIOS]
    models = {model: costs(building, trips, model) for model in COST_MODELS}
    totals = {
        model: {name: [c.total for c in by[name]] for name in names} for model, by in models.items()
    }
    summary = {model: _cost_summary(trips, by, names) for model, by in models.items()}
    anova = {model: _anova([totals[model][n] for n in names[:3]]) for model in COST_MODELS}
    cost_checks, cost_text = _cost_checks(summary, anova, names)

    first = _first_suggestion(hall1, hall1_made)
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
    go = [elv2.names.index(n) for n in elv2.names if n.startswith("GO_")]
    go_max = float(elv2.activations()[:, go].max()) if go else 0.0
    go_executable = any(bool(r.terms.executable[go].any()) for r in elv2.results) if go else False
    numbers = {
        "cost_study": {
            "runs": runs,
            "models": COST_MODELS,
            "thesis_menu": {
                "main": reach(9),
                "do_9": reach(9),
                "do_36": reach(36),
                "rooms": reach(len(building.rooms)),
            },
            "summary": summary,
            "anova_three_scenarios": anova,
            "totals": totals,
        },
        "figure_4_8": {
            "suggestions": hall1_made,
            "after_coffee": dict(counts_after),
            "first": first,
        },
        "figure_4_9": {"suggestions": room3_made, "highest_do_first_20_steps": early_best},
        "figure_4_10": {"DO_RADIO_AT_ROOM1": float(radio), "DO_WATER_AT_ROOM2": float(water2)},
        "elv2": {
            "max_do_activation": float(elv2_do.max()),
            "max_go_activation": go_max,
            "go_ever_executable": go_executable,
            "suggestions": elv2_made,
        },
    }
    checks = [
        *cost_checks,
        Check(
            "HALL1: suggestions are HALL1's points of interest only",
            "water, coffee, orange juice",
            ", ".join(sorted({s for _, s in hall1_made})),
            {s for _, s in hall1_made} <= {"SU_WATER", "SU_COFFEE", "SU_OJ"},
        ),
        Check(
            FIRST_AFTER,
            "after some deliberation (at 10 s in Figure 4.8)",
            "none" if first is None else f"step {first['step']}",
            first is not None and first["step"] > 0,
            "agrees when it is not made at the first step; the thesis' time axis is in "
            "seconds of threaded codelets, ours counts steps",
        ),
        Check(
            "HALL1: what the first suggestion is",
            f"{FIGURE_4_8_FIRST} (orange juice)",
            "none" if first is None else first["suggestion"],
            first is not None and first["suggestion"] == FIGURE_4_8_FIRST,
            "" if first is None else first["why"],
        ),
        Check(
            COFFEE_LEADS,
            "coffee",
            counts_after.most_common(1)[0][0] if counts_after else "none",
            bool(counts_after) and counts_after.most_common(1)[0][0] == "SU_COFFEE",
            ", ".join(f"{k} {v}" for k, v in counts_after.most_common()),
        ),
        Check(
            WATER_LEADS,
            "DO_WATER at HALL1",
            Counter(early_best).most_common(1)[0][0],
            Counter(early_best).most_common(1)[0][0] == "DO_WATER_AT_HALL1",
        ),
        Check(
            RADIO_ABOVE,
            "higher",
            f"{radio:.4f} against {water2:.4f}",
            bool(radio > water2),
            "Figure 4.10",
        ),
        Check(
            ELV2_STILL,
            "all zero, none (section 4.6.2)",
            f"max {elv2_do.max():g}, {len(elv2_made)} suggestions",
            float(elv2_do.max()) == 0.0 and not elv2_made,
        ),
    ]
    verdicts = {c.quantity: c.agrees for c in checks}
    figures = drawings(context, building) + plots(
        context, totals, hall1, room3, elv2, names, verdicts
    )
    leads_room3 = Counter(early_best).most_common(1)[0][0]
    text = (
        cost_text
        + "\n\n**Dynamics (Figures 4.8–4.10).** At HALL1 with nothing to do, "
        + (
            "nothing is suggested"
            if first is None
            else f"the first suggestion, {first['suggestion']}, comes at step {first['step']} "
            f"(the thesis: orange juice at 10 s; {first['why']})"
        )
        + f"; once the agenda's COFFEE event begins (step 60), "
        f"{counts_after.get('SU_COFFEE', 0)} of {len(after)} suggestions are coffee. At ROOM3 "
        f"with the objectives water and radio and the path COR1 → HALL1, "
        + (
            "nothing is suggested (ROOM3 has no point of interest)"
            if not room3_made
            else f"{len(room3_made)} suggestions are made"
        )
        + f"; {leads_room3} leads the DO behaviors in the first 20 steps, and at steady state "
        f"DO_RADIO at ROOM1 is {'above' if radio > water2 else 'not above'} DO_WATER at ROOM2 "
        f"({radio:.4f} against {water2:.4f}). At ELV2 with nothing, the highest DO activation "
        f"is {elv2_do.max():g} and {len(elv2_made)} suggestions are made (GO behaviors reach "
        f"{go_max:.4g} through their soft preconditions AT_<room>, and are "
        + ("sometimes executable" if go_executable else "never executable")
        + ": PERFORM_GOTO_SUGGESTION is off, as in the thesis)."
    )
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=checks)


def _first_suggestion(recorder: Recorder, made: list[tuple[int, str]]) -> dict[str, Any] | None:
    """The first suggestion at HALL1, and why it is that one rather than another."""
    if not made:
        return None
    step, suggestion = made[0]
    result = recorder.results[step]
    executable = [
        (name, float(result.terms.scaled[i]))
        for i, name in enumerate(result.names)
        if result.terms.executable[i] and result.terms.scaled[i] >= result.theta_before
    ]
    top = max(value for _, value in executable)
    tied = [name for name, value in executable if value == top]
    if len(tied) > 1:
        why = (
            f"{', '.join(tied)} had the same activation ({top:.6g}), and a tie goes to the "
            f"first declared, {tied[0]}; the thesis' behaviors ran as independent threads "
            "(section 4.5), and it does not say how equals were decided"
        )
    else:
        why = f"{tied[0]} had the highest activation ({top:.6g}) among the executable behaviors"
    return {"step": step, "suggestion": suggestion, "tied": tied, "activation": top, "why": why}


def _cost_summary(
    trips: dict[str, list[Trip]], by: dict[str, list[Cost]], names: list[str]
) -> dict[str, dict[str, Any]]:
    out = {}
    for name in names:
        totals = [c.total for c in by[name]]
        out[name] = {
            "mean": float(np.mean(totals)),
            "std": float(np.std(totals)),
            "median": float(np.median(totals)),
            "quartiles": [float(q) for q in np.percentile(totals, [25, 75])],
            "mean_actions": float(np.mean([c.actions for c in by[name]])),
            "mean_navigation": float(np.mean([c.navigation for c in by[name]])),
            "mean_accepted": float(np.mean([t.accepted for t in trips[name]])),
            "suggestions_offered": sum(t.offered for t in trips[name]),
            "suggestions_accepted": sum(t.accepted for t in trips[name]),
        }
    return out


def _cost_checks(
    summary: dict[str, dict[str, dict[str, Any]]],
    anova: dict[str, dict[str, Any]],
    names: list[str],
) -> tuple[list[Check], str]:
    """The checks of the cost study, and its text."""
    checks = []
    lines = []
    for model in COST_MODELS:
        no, yes, yes36, no36 = (summary[model][n]["mean"] for n in names)
        where = "" if model == "screen" else ", by the thesis' rule"
        checks += [
            Check(
                FEWER + where,
                "lower",
                f"{yes:.1f} against {no:.1f} ({yes / no - 1:+.0%})",
                yes < no,
            ),
            Check(
                FEWER_36 + where,
                "a larger reduction",
                f"{yes36:.1f} against {no36:.1f} ({yes36 / no36 - 1:+.0%})",
                yes36 / no36 < yes / no,
            ),
        ]
    screen = summary["screen"]
    spread = {n: screen[n]["quartiles"][1] - screen[n]["quartiles"][0] for n in names[:3]}
    checks.append(
        Check(
            BOXES,
            "a box for each scenario",
            ", ".join(f"{v:g}" for v in spread.values()),
            all(v > 0 for v in spread.values()),
            "agrees when every one of the three is wider than zero",
        )
    )
    p = anova["screen"]["p"]
    if p is None:
        reason = "SciPy is not installed (pip install 'triune[stats]'), so there is no p"
        checks += [
            Check(
                "one-way ANOVA over the three scenarios: the means differ (p < 0.05)",
                f"yes, p = {THESIS_P:.3g}",
                f"F = {anova['screen']['F']:.1f}",
                None,
                not_comparable=reason,
            ),
            Check(
                "one-way ANOVA over the three scenarios: p",
                f"{THESIS_P:.3g}",
                f"F = {anova['screen']['F']:.1f}",
                None,
                not_comparable=reason,
            ),
        ]
    else:
        orders = abs(math.log10(max(p, 1e-300)) - math.log10(THESIS_P))
        checks += [
            Check(
                "one-way ANOVA over the three scenarios: the means differ (p < 0.05)",
                f"yes, p = {THESIS_P:.3g}",
                f"{'yes' if p < 0.05 else 'no'}, p = {p:.3g} (F = {anova['screen']['F']:.1f})",
                p < 0.05,
                "significance at the 5% level",
            ),
            Check(
                "one-way ANOVA over the three scenarios: p",
                f"{THESIS_P:.3g}",
                f"{p:.3g}",
                orders <= 1,
                "agrees within one order of magnitude"
                + (
                    f"; ours is {orders:.0f} orders of magnitude away. p measures how far "
                    "apart the means are against the spread within each scenario, and both "
                    "depend on what the thesis leaves open: the menus' layout, how the bot "
                    "chooses, how the 36-option menus are filled"
                    if orders > 1
                    else ""
                ),
            ),
        ]
    for model, label in COST_MODELS.items():
        data = summary[model]
        navigation = {round(data[n]["mean_navigation"], 9) for n in names}
        nav_text = (
            f"Navigation costs {data[names[0]]['mean_navigation']:.1f} interactions per run on "
            "average in every scenario"
            if len(navigation) == 1
            else "Navigation costs "
            + ", ".join(f"{data[n]['mean_navigation']:.1f} ({n})" for n in names)
        )
        lines += [
            f"*Costed by {label}.* {nav_text} (it is included in the totals).",
            "",
            "| scenario | mean ± sd | median (quartiles) | actions | navigation | suggestions "
            "taken |",
            "|---|---:|---:|---:|---:|---:|",
        ]
        lines += [
            f"| {n} | {s['mean']:.1f} ± {s['std']:.1f} | {s['median']:g} ({s['quartiles'][0]:g}–"
            f"{s['quartiles'][1]:g}) | {s['mean_actions']:.1f} | {s['mean_navigation']:.1f} | "
            f"{s['mean_accepted']:.2f} |"
            for n, s in data.items()
        ]
        a = anova[model]
        lines += [
            "",
            f"One-way ANOVA over the first three scenarios: F = {a['F']:.1f}"
            + ("" if a["p"] is None else f", p = {a['p']:.3g}")
            + f" (the thesis: p = {THESIS_P:.3g}).",
            "",
        ]
    offered = screen[names[1]]["suggestions_offered"]
    taken = screen[names[1]]["suggestions_accepted"]
    runs_text = (
        "**Cost study (Figure 4.7).** The bot's runs (three random distinct objectives and a "
        "random start room, the same draws in every scenario) are costed twice: by the menu "
        "screen, where the selection box moves one option at a time from the top left (Accept "
        "Suggestion: 6 interactions; Do: 5 plus the action's place in the Do menu; Go to: 4 plus "
        "the destination's place among the other rooms; in the 36-option scenarios each room's "
        "actions sit at random places of a 36-option Do menu), and by the thesis' "
        f"simplification, where every option costs the middle of its menu ({reach(9)} for 9 "
        f"options, {reach(36)} for 36).\n\n"
        + "\n".join(lines)
        + f"\nWith the suggestion agent the bot looked at {offered} suggestions and took "
        f"{taken} ({taken / max(offered, 1):.0%}): the agent knows the objectives (once-only goals "
        "DO_<action>), so it suggests what the bot came for."
    )
    return checks, runs_text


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
