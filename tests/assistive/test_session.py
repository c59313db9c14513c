"""A user at the screen with the suggestion agent behind it, on the default building."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from triune.assistive import ScreenSession, SuggestionAgent
from triune.errors import ValidationError

ACCEPT = ["move"] * 5 + ["select"]
GO_TO = ["move"] * 3 + ["select"]


def session_at(room: str, *goals: str, travel_steps: int = 30) -> ScreenSession:
    agent = SuggestionAgent()
    agent.controller.at(room)
    agent.controller.add_objectives(goals)
    return ScreenSession(agent, travel_steps=travel_steps)


def test_the_first_suggestion_reaches_the_screen_when_the_agent_makes_it() -> None:
    # At HALL1 with nothing to do, the agent first suggests SU_WATER at its step 21 (counting
    # from 0; test_dynamics derives it by hand): the screen has it after 22 ticks.
    session = session_at("HALL1")
    session.run(21)
    assert session.suggestion() is None
    session.tick()
    assert session.suggestion() == "WATER"
    assert list(session.events) == [
        {"step": 22, "event": "suggestion", "action": "WATER", "behavior": "DO_WATER_AT_HALL1"}
    ]
    assert session.view()["suggestion"] == "WATER"


def test_accepting_the_suggestion_does_it_and_clears_it() -> None:
    session = session_at("HALL1", "WATER")
    session.run(22)
    for channel in ACCEPT:
        session.command(channel)
    assert session.controller.done == {"WATER"} and session.suggestion() is None
    assert session.events[-1] == {"step": 22, "event": "do", "action": "WATER", "suggested": True}
    assert session.view()["objectives"] == [] and session.screen.interactions == 6


def test_go_to_plans_the_trip_and_the_wheelchair_follows_it() -> None:
    session = session_at("ROOM3", travel_steps=5)
    for channel in [*GO_TO, "select"]:  # HALL1 is the first of the other rooms
        session.command(channel)
    assert session.events[-1] == {
        "step": 0,
        "event": "go_to",
        "room": "HALL1",
        "path": ["COR1", "HALL1"],
    }
    session.run(5)
    assert session.room == "COR1" and session.view()["path"] == ["HALL1"]
    session.run(5)
    assert session.room == "HALL1" and session.view()["path"] == []
    arrivals = [e for e in session.events if e["event"] == "arrived"]
    assert arrivals == [
        {"step": 5, "event": "arrived", "room": "COR1"},
        {"step": 10, "event": "arrived", "room": "HALL1"},
    ]


def test_arriving_closes_a_do_menu_of_the_room_left_behind() -> None:
    session = session_at("COR1", travel_steps=3)
    session.controller.plan_to("HALL1")
    for channel in ["move"] * 4 + ["select"]:
        session.command(channel)
    assert session.screen.menu.name == "do"
    session.run(3)
    assert session.screen.menu.name == "main" and session.screen.message == "Arrived in HALL1"


def test_requests_are_events_and_the_log_gets_json_lines() -> None:
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    log = io.StringIO()
    session = ScreenSession(agent, log=log)
    session.command("select")  # Call for help
    assert [json.loads(line) for line in log.getvalue().splitlines()] == [
        {"step": 0, "event": "request", "option": "CALL_FOR_HELP"}
    ]


def test_a_session_needs_a_room_and_a_positive_travel_time() -> None:
    with pytest.raises(ValidationError, match=r"say where the user is \(controller.at\) first"):
        ScreenSession(SuggestionAgent())
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    with pytest.raises(ValidationError, match="travel_steps must be >= 1, got 0"):
        ScreenSession(agent, travel_steps=0)


def test_the_reason_of_a_suggestion_is_one_short_line() -> None:
    import datetime as dt

    from triune.assistive import Agenda, Controller, load_agenda, load_building
    from triune.assistive._session import suggestion_reason

    controller = Controller(load_building())
    controller.at("HALL1")
    assert suggestion_reason(controller, "WATER") == "Water can be had here, in HALL1"
    controller.add_objectives(["COFFEE"])
    assert suggestion_reason(controller, "COFFEE") == "You asked for Coffee"
    controller.mark_done("COFFEE")
    assert suggestion_reason(controller, "COFFEE") == "Coffee can be had here, in HALL1"
    example = Path(__file__).resolve().parents[2] / "examples" / "assistive" / "agenda.ics"
    agenda: Agenda = load_agenda(example)  # coffee every day from 10:00 to 10:30
    timed = Controller(load_building(), agenda=agenda)
    timed.at("HALL1")
    timed.set_time(dt.datetime(2026, 12, 16, 10, 15))
    assert suggestion_reason(timed, "COFFEE") == "Your agenda says it is time for Coffee"


def test_a_learner_steers_the_suggestion_and_gives_its_reason() -> None:
    from triune.assistive import RoutineLearner

    learner = RoutineLearner(SuggestionAgent().building.actions())
    for _ in range(3):
        learner.record_day(["COFFEE", "WATER"])
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    session = ScreenSession(agent, learner=learner)
    # alone, the agent suggests WATER first at HALL1 (the first test); the learner's
    # advice, COFFEE at the day's start, wins
    for _ in range(60):
        session.tick()
        if session.suggestion() is not None:
            break
    assert session.suggestion() == "COFFEE"
    assert session.view()["reason"] == "After the day's start you wanted COFFEE 3 of 3 times"
    for channel in ACCEPT:
        session.command(channel)
    assert session.today == ["COFFEE"]
    assert session.prediction is not None and session.prediction.want == "WATER"
    assert agent.binding is not None and agent.binding.advice.info == {
        "DO_WATER": pytest.approx(10.0)  # a sure prediction: 1 · φ / γ = 0.1 / 0.01
    }
    session.new_day()
    assert learner.days[-1] == ("COFFEE",) and session.today == []
