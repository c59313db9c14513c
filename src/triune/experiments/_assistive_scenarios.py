"""The assistive experiment's dynamics scenarios (Figures 4.8–4.10) and the quantities it checks."""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable

from triune.assistive.agent import EngineSuggestionAgent, SuggestionAgent
from triune.assistive.world import load_building, parse_agenda
from triune.bn import Recorder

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
    agent: SuggestionAgent, steps: int, before_step: Callable[[int], None] | None = None
) -> tuple[Recorder, list[tuple[int, str]]]:
    """Run ``agent`` for ``steps``; return every step and the suggestions made (step, SU_...)."""
    recorder = Recorder(agent.network, follow=True)
    made = []
    for t in range(steps):
        if before_step is not None:
            before_step(t)
        suggestion = agent.step()
        if suggestion:
            made.append((t, suggestion))
    recorder.close()
    return recorder, made


def hall1_run(steps: int = 120, coffee_at: int = 60) -> tuple[Recorder, list[tuple[int, str]]]:
    """Figure 4.8: at HALL1, no objectives; the agenda's COFFEE event begins at ``coffee_at``."""
    agent = EngineSuggestionAgent(load_building(), agenda=parse_agenda(COFFEE_AGENDA))
    agent.controller.at("HALL1")
    agent.controller.set_time(BEFORE_COFFEE)

    def coffee_time(t: int) -> None:
        if t == coffee_at:
            agent.controller.set_time(DURING_COFFEE)

    return record(agent, steps, coffee_time)


def room3_run(steps: int = 300) -> tuple[Recorder, list[tuple[int, str]]]:
    """Figures 4.9 and 4.10: at ROOM3, objectives DO_WATER and DO_RADIO, path COR1 → HALL1."""
    agent = EngineSuggestionAgent(load_building())
    agent.controller.at("ROOM3")
    agent.controller.plan_to("HALL1")
    agent.controller.add_objectives(["WATER", "RADIO"])
    return record(agent, steps)


def elv2_run(steps: int = 100) -> tuple[Recorder, list[tuple[int, str]]]:
    """Section 4.6.2: at ELV2 with no objective, path or event."""
    agent = EngineSuggestionAgent(load_building())
    agent.controller.at("ELV2")
    return record(agent, steps)


def do_columns(recorder: Recorder) -> list[str]:
    """The DO behaviors."""
    return [n for n in recorder.names if n.startswith("DO_")]


FIGURE_4_8_FIRST = "SU_OJ"
"""Figure 4.8: "the behavior network [suggests] an 'Orange Juice' action" at the 10 s mark."""


THESIS_P = 4.52e-74
"""Section 4.6.1: the one-way ANOVA's p over the three scenarios."""
# Checks the figures' notes follow, by quantity:
FEWER = "mean interactions with the suggestion agent, against without"
FEWER_36 = "with 36 options, against its own no-suggestion cost"
BOXES = "interquartile range of each scenario's interactions (the boxes of Figure 4.7)"
FIRST_AFTER = "HALL1: the first suggestion follows deliberation"
COFFEE_LEADS = "HALL1 after TIME_COFFEE: the most frequent suggestion"
WATER_LEADS = "ROOM3: the most activated DO behavior in the first 20 steps"
RADIO_ABOVE = "ROOM3 at steady state: DO_RADIO at ROOM1 against DO_WATER at ROOM2"
ELV2_STILL = "ELV2 with nothing: DO activations and suggestions"
