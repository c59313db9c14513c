"""The assistive suggestion agent (thesis chapter 4).

The cost study of Figure 4.7 and the activation dynamics of Figures 4.8–4.10, on the default
building (Figure 4.4, reconstructed).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np

from triune.assistive.users import COST_MODELS, SCENARIOS, costs, reach, study
from triune.assistive.world import load_building
from triune.bn import Recorder
from triune.experiments._assistive_costs import anova as anova_of
from triune.experiments._assistive_costs import cost_checks, cost_summary, cost_text
from triune.experiments._assistive_figures import drawings, plots
from triune.experiments._assistive_scenarios import (
    COFFEE_LEADS,
    ELV2_STILL,
    FIGURE_4_8_FIRST,
    FIRST_AFTER,
    RADIO_ABOVE,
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
    summary = {model: cost_summary(trips, by, names) for model, by in models.items()}
    anova = {model: anova_of([totals[model][n] for n in names[:3]]) for model in COST_MODELS}

    d = dynamics(hall1, hall1_made, room3, room3_made, elv2, elv2_made)
    numbers = {
        "cost_study": {
            "runs": runs,
            "models": COST_MODELS,
            "thesis_menu": {
                "options": [9, 36],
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
            "suggestions": d.hall1_made,
            "after_coffee": dict(d.counts_after),
            "first": d.first,
        },
        "figure_4_9": {"suggestions": d.room3_made, "highest_do_first_20_steps": d.early_best},
        "figure_4_10": {"DO_RADIO_AT_ROOM1": d.radio, "DO_WATER_AT_ROOM2": d.water2},
        "elv2": {
            "max_do_activation": d.elv2_do_max,
            "max_go_activation": d.go_max,
            "go_ever_executable": d.go_executable,
            "suggestions": d.elv2_made,
        },
    }
    checks = [*cost_checks(summary, anova, names), *dynamics_checks(d)]
    verdicts = {c.quantity: c.agrees for c in checks}
    figures = drawings(context, building) + plots(
        context, totals, hall1, room3, elv2, names, verdicts
    )
    text = cost_text(summary, anova, names) + "\n\n" + dynamics_text(d)
    return Outcome(summary=text, numbers=numbers, figures=figures, checks=checks)


@dataclass(frozen=True)
class Dynamics:
    """What the three dynamics runs (Figures 4.8–4.10) show, as numbers.

    Attributes:
        hall1_made: The suggestions made at HALL1, with their steps (also room3, elv2).
        first: The first suggestion at HALL1 and why it is that one (``None``: none made).
        after: The suggestions at HALL1 once the agenda's COFFEE event began (step 60).
        counts_after: How often each of those was made.
        early_best: At ROOM3, the most activated DO behavior at each of the first 20 steps.
        radio: DO_RADIO at ROOM1's activation at steady state.
        water2: DO_WATER at ROOM2's activation at steady state.
        elv2_do_max: The highest activation of a DO behavior at ELV2.
        go_max: The highest activation of a GO behavior at ELV2.
        go_executable: Whether a GO behavior was ever executable at ELV2.
    """

    hall1_made: list[tuple[int, str]]
    room3_made: list[tuple[int, str]]
    elv2_made: list[tuple[int, str]]
    first: dict[str, Any] | None
    after: list[str]
    counts_after: Counter[str]
    early_best: list[str]
    radio: float
    water2: float
    elv2_do_max: float
    go_max: float
    go_executable: bool

    @property
    def leads_room3(self) -> str:
        """The DO behavior that leads most often in ROOM3's first 20 steps."""
        return Counter(self.early_best).most_common(1)[0][0]


def dynamics(
    hall1: Recorder,
    hall1_made: list[tuple[int, str]],
    room3: Recorder,
    room3_made: list[tuple[int, str]],
    elv2: Recorder,
    elv2_made: list[tuple[int, str]],
) -> Dynamics:
    """The numbers of the three dynamics runs."""
    first = _first_suggestion(hall1, hall1_made)
    after = [s for t, s in hall1_made if t >= 60]
    counts_after = Counter(after)
    do3 = do_columns(room3)
    early = room3.activations()[:20]
    early_best = [
        do3[int(np.argmax([early[t, room3.names.index(n)] for n in do3]))] for t in range(20)
    ]
    steady = room3.activations()[-1]
    radio = float(steady[room3.names.index("DO_RADIO_AT_ROOM1")])
    water2 = float(steady[room3.names.index("DO_WATER_AT_ROOM2")])
    elv2_do = elv2.activations()[:, [elv2.names.index(n) for n in do_columns(elv2)]]
    go = [elv2.names.index(n) for n in elv2.names if n.startswith("GO_")]
    go_max = float(elv2.activations()[:, go].max()) if go else 0.0
    go_executable = any(bool(r.terms.executable[go].any()) for r in elv2.results) if go else False
    return Dynamics(
        hall1_made,
        room3_made,
        elv2_made,
        first,
        after,
        counts_after,
        early_best,
        radio,
        water2,
        float(elv2_do.max()),
        go_max,
        go_executable,
    )


def dynamics_checks(d: Dynamics) -> list[Check]:
    """The dynamics runs against section 4.6 and Figures 4.8–4.10."""
    return [
        Check(
            "HALL1: suggestions are HALL1's points of interest only",
            "water, coffee, orange juice",
            ", ".join(sorted({s for _, s in d.hall1_made})),
            {s for _, s in d.hall1_made} <= {"SU_WATER", "SU_COFFEE", "SU_OJ"},
        ),
        Check(
            FIRST_AFTER,
            "after some deliberation (at 10 s in Figure 4.8)",
            "none" if d.first is None else f"step {d.first['step']}",
            d.first is not None and d.first["step"] > 0,
            "agrees when it is not made at the first step; the thesis' time axis is in "
            "seconds of threaded codelets, ours counts steps",
        ),
        Check(
            "HALL1: what the first suggestion is",
            f"{FIGURE_4_8_FIRST} (orange juice)",
            "none" if d.first is None else d.first["suggestion"],
            d.first is not None and d.first["suggestion"] == FIGURE_4_8_FIRST,
            "" if d.first is None else d.first["why"],
        ),
        Check(
            COFFEE_LEADS,
            "coffee",
            d.counts_after.most_common(1)[0][0] if d.counts_after else "none",
            bool(d.counts_after) and d.counts_after.most_common(1)[0][0] == "SU_COFFEE",
            ", ".join(f"{k} {v}" for k, v in d.counts_after.most_common()),
        ),
        Check(
            WATER_LEADS,
            "DO_WATER at HALL1",
            d.leads_room3,
            d.leads_room3 == "DO_WATER_AT_HALL1",
        ),
        Check(
            RADIO_ABOVE,
            "higher",
            f"{d.radio:.4f} against {d.water2:.4f}",
            bool(d.radio > d.water2),
            "Figure 4.10",
        ),
        Check(
            ELV2_STILL,
            "all zero, none (section 4.6.2)",
            f"max {d.elv2_do_max:g}, {len(d.elv2_made)} suggestions",
            float(d.elv2_do_max) == 0.0 and not d.elv2_made,
        ),
    ]


def dynamics_text(d: Dynamics) -> str:
    """The dynamics runs in words, from their numbers."""
    return (
        "**Dynamics (Figures 4.8–4.10).** At HALL1 with nothing to do, "
        + (
            "nothing is suggested"
            if d.first is None
            else f"the first suggestion, {d.first['suggestion']}, comes at step {d.first['step']} "
            f"(the thesis: orange juice at 10 s; {d.first['why']})"
        )
        + f"; once the agenda's COFFEE event begins (step 60), "
        f"{d.counts_after.get('SU_COFFEE', 0)} of {len(d.after)} suggestions are coffee. At ROOM3 "
        f"with the objectives water and radio and the path COR1 → HALL1, "
        + (
            "nothing is suggested (ROOM3 has no point of interest)"
            if not d.room3_made
            else f"{len(d.room3_made)} suggestions are made"
        )
        + f"; {d.leads_room3} leads the DO behaviors in the first 20 steps, and at steady state "
        f"DO_RADIO at ROOM1 is {'above' if d.radio > d.water2 else 'not above'} DO_WATER at ROOM2 "
        f"({d.radio:.4f} against {d.water2:.4f}). At ELV2 with nothing, the highest DO activation "
        f"is {d.elv2_do_max:g} and {len(d.elv2_made)} suggestions are made (GO behaviors reach "
        f"{d.go_max:.4g} through their soft preconditions AT_<room>, and are "
        + ("sometimes executable" if d.go_executable else "never executable")
        + ": PERFORM_GOTO_SUGGESTION is off, as in the thesis)."
    )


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
