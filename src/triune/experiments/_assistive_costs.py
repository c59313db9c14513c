"""The assistive agent's cost study (Figure 4.7): its numbers, checks and words."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from triune.assistive.users import COST_MODELS, Cost, Trip, reach
from triune.experiments._assistive_scenarios import BOXES, FEWER, FEWER_36, THESIS_P
from triune.experiments._registry import Check


def cost_summary(
    trips: dict[str, list[Trip]], by: dict[str, list[Cost]], names: list[str]
) -> dict[str, dict[str, Any]]:
    """Each scenario's totals: mean, spread, quartiles, and the suggestions offered and taken."""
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


def cost_checks(
    summary: dict[str, dict[str, dict[str, Any]]],
    anova: dict[str, dict[str, Any]],
    names: list[str],
) -> list[Check]:
    """The cost study's checks: fewer interactions with the agent, the boxes, the ANOVA."""
    checks = []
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
    return [*checks, *_anova_checks(anova["screen"])]


def _anova_checks(screen: dict[str, Any]) -> list[Check]:
    """The one-way ANOVA's checks: the means differ, and p against the thesis' p."""
    p = screen["p"]
    if p is None:
        reason = "SciPy is not installed (pip install 'triune[stats]'), so there is no p"
        return [
            Check(
                "one-way ANOVA over the three scenarios: the means differ (p < 0.05)",
                f"yes, p = {THESIS_P:.3g}",
                f"F = {screen['F']:.1f}",
                None,
                not_comparable=reason,
            ),
            Check(
                "one-way ANOVA over the three scenarios: p",
                f"{THESIS_P:.3g}",
                f"F = {screen['F']:.1f}",
                None,
                not_comparable=reason,
            ),
        ]
    orders = abs(math.log10(max(p, 1e-300)) - math.log10(THESIS_P))
    return [
        Check(
            "one-way ANOVA over the three scenarios: the means differ (p < 0.05)",
            f"yes, p = {THESIS_P:.3g}",
            f"{'yes' if p < 0.05 else 'no'}, p = {p:.3g} (F = {screen['F']:.1f})",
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


def cost_text(
    summary: dict[str, dict[str, dict[str, Any]]],
    anova: dict[str, dict[str, Any]],
    names: list[str],
) -> str:
    """The cost study in words and tables, from its numbers."""
    lines = []
    screen = summary["screen"]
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
    return (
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


def anova(groups: list[list[int]]) -> dict[str, Any]:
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
