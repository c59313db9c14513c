"""The controller and the agent's dynamics (thesis section 4.6.2), with hand-computed numbers.

Parameters are the defaults: φ = 0.1, γ = 0.01, δ = 0.02, π = 0.5, θ = 1.0.
"""

from __future__ import annotations

import datetime as dt
import io
import json
from collections import Counter

import pytest

from triune.assistive.agent import (
    EngineSuggestionAgent,
    MindSuggestionAgent,
    Suggester,
    SuggestionAgent,
    suggestion_agent,
)
from triune.assistive.world import Controller, load_building, parse_agenda
from triune.errors import ValidationError
from triune.experiments._assistive_scenarios import COFFEE_AGENDA, elv2_run, hall1_run, room3_run


def test_the_controller_keeps_the_world_state() -> None:
    agenda = parse_agenda(COFFEE_AGENDA)
    c = Controller(load_building(), agenda=agenda)
    assert c.state() == set()
    c.at("ROOM3")
    assert c.plan_to("HALL1") == ["COR1", "HALL1"]
    c.set_time(dt.datetime(2026, 3, 2, 10, 15))
    assert c.state() == {"AT_ROOM3", "PATH_COR1", "PATH_HALL1", "TIME_COFFEE"}
    c.at("COR1")  # the path behind is left behind
    c.set_time(None)
    assert c.state() == {"AT_COR1", "PATH_HALL1"}
    c.add_objectives(["WATER", "RADIO", "WATER"])
    assert c.goals().once_only == {"DO_WATER", "DO_RADIO"} and c.objectives == ["WATER", "RADIO"]
    c.mark_done("WATER")
    assert "DO_WATER" in c.state() and "PERFORM_GOTO_SUGGESTION" not in c.state()
    assert "PERFORM_GOTO_SUGGESTION" in Controller(load_building(), perform_goto=True).state()


def test_the_controller_rejects_what_the_building_does_not_have() -> None:
    c = Controller(load_building())
    with pytest.raises(ValidationError, match="say where the user is"):
        c.plan_to("HALL1")
    with pytest.raises(ValidationError, match="no room offers 'SWIM'; actions: WATER, COFFEE"):
        c.add_objectives(["SWIM"])
    with pytest.raises(ValidationError, match="there is no room 'ROOM99'"):
        c.set_path(["COR1", "ROOM99"])


def test_at_hall1_the_first_suggestion_is_water_at_step_21() -> None:
    # AT_HALL1 is a (soft) precondition of 6 behaviors: the 3 DO behaviors at HALL1 and
    # GO_COR1, GO_ROOM2, GO_ELV2.  Each DO behavior has 3 (soft) preconditions, so it gains
    # φ / 6 / 3 = 1/180 a step and nothing else (no goals, no delete lists, nothing it adds
    # is anyone's precondition).  θ decays as 0.9^t, so the first step with
    # (t + 1) / 180 >= 0.9^t is t = 21 (22/180 = 0.1222 >= 0.1094; at 20: 0.1167 < 0.1216);
    # the three are tied and WATER is declared first.
    agent = EngineSuggestionAgent(load_building())
    agent.controller.at("HALL1")
    made = []
    for t in range(22):
        suggestion = agent.step()
        result = agent.last_result
        assert result is not None
        if t == 0:
            assert result.activation_of("DO_WATER_AT_HALL1") == pytest.approx(1 / 180)
            assert result.activation_of("GO_COR1") == pytest.approx(0.1 / 6 / 5)
            assert result.activation_of("DO_TV_AT_ROOM2") == 0.0
        if suggestion:
            made.append((t, suggestion))
    assert made == [(21, "SU_WATER")]


def test_at_hall1_only_its_pois_are_suggested_and_coffee_most_once_it_is_time() -> None:
    _, made = hall1_run(steps=120, coffee_at=60)
    assert {s for _, s in made} <= {"SU_WATER", "SU_COFFEE", "SU_OJ"}
    after = Counter(s for t, s in made if t >= 60)
    assert after.most_common(1)[0][0] == "SU_COFFEE"
    before = Counter(s for t, s in made if t < 60)
    assert before["SU_COFFEE"] <= before["SU_WATER"]  # no favourite before the agenda says so


def test_at_room3_with_two_objectives_water_at_hall1_leads_from_the_first_step() -> None:
    # step 0: DO_WATER_AT_HALL1 gets φ/3/3 from PATH_HALL1 (3 DO behaviors at HALL1) and
    # γ/2 from the goal DO_WATER (2 behaviors add it): 1/90 + 0.005.
    # DO_RADIO_AT_ROOM1 gets γ/1 = 0.01; DO_WATER_AT_ROOM2 γ/2 = 0.005; DO_COFFEE_AT_HALL1 1/90.
    recorder, made = room3_run(steps=60)
    first = recorder.results[0].activations()
    assert first["DO_WATER_AT_HALL1"] == pytest.approx(1 / 90 + 0.005)
    assert first["DO_RADIO_AT_ROOM1"] == pytest.approx(0.01)
    assert first["DO_WATER_AT_ROOM2"] == pytest.approx(0.005)
    assert first["DO_COFFEE_AT_HALL1"] == pytest.approx(1 / 90)
    for result in list(recorder.results)[:20]:
        do = {k: v for k, v in result.activations().items() if k.startswith("DO_")}
        assert max(do, key=do.__getitem__) == "DO_WATER_AT_HALL1"
    assert made == []  # nothing to do at ROOM3


def test_at_room3_steady_state_radio_at_room1_stays_above_water_at_room2() -> None:
    recorder, _ = room3_run(steps=300)
    last = recorder.results[-1].activations()
    assert last["DO_RADIO_AT_ROOM1"] > last["DO_WATER_AT_ROOM2"] > 0


def test_at_elv2_with_nothing_no_do_behavior_moves_and_nothing_is_suggested() -> None:
    recorder, made = elv2_run(steps=100)
    assert made == []
    for result in recorder.results:
        assert all(v == 0.0 for k, v in result.activations().items() if k.startswith("DO_"))
        assert result.selected is None
    # GO_HALL1 and GO_HALL2 receive energy from AT_ELV2, but are never executable
    assert recorder.results[0].activation_of("GO_HALL1") == pytest.approx(0.1 / 2 / 4)


def test_the_agent_as_a_mind_is_the_engine_step_by_step() -> None:
    stream, engine_stream = io.StringIO(), io.StringIO()
    mind_agent = MindSuggestionAgent(stream=stream)
    engine = EngineSuggestionAgent(stream=engine_stream)
    for a in (mind_agent.controller, engine.controller):
        a.at("ROOM3")
        a.plan_to("ROOM2")
        a.add_objectives(["WATER", "TV"])
    made = []
    for t in range(120):
        if t == 30:  # the user moves on; the objectives and the path follow
            for a in (mind_agent.controller, engine.controller):
                a.at("HALL1")
        if t == 80:
            for a in (mind_agent.controller, engine.controller):
                a.at("ROOM2")
                a.mark_done("WATER")
        suggestion = engine.step()
        assert mind_agent.step() == suggestion
        result = engine.last_result
        assert result is not None
        assert mind_agent.trace[-1] == engine.trace[-1] == result.to_json() | {"step": t}
        if suggestion:
            made.append({"step": t, "suggestion": suggestion, "behavior": result.selected})
    assert made and mind_agent.suggestions == made == engine.suggestions
    assert [json.loads(line) for line in stream.getvalue().splitlines()] == made
    assert engine_stream.getvalue() == stream.getvalue()
    mind = mind_agent.mind
    assert not hasattr(engine, "mind")  # the engine's agent has no mind, not a mind of None
    assert mind.memory("suggestion").info == made[-1]["suggestion"]
    groups = {c.name: c.group for c in mind.codelets}
    assert groups["controller"] == "body_interface" == groups["suggestions"]
    assert groups["bn:DO_WATER_AT_HALL1"] == "central_executive"


def test_an_unknown_backend_is_named() -> None:
    with pytest.raises(ValidationError, match="backend must be one of engine, mind, got 'gpu'"):
        suggestion_agent(backend="gpu")
    assert isinstance(suggestion_agent(backend="engine"), EngineSuggestionAgent)
    assert isinstance(suggestion_agent(), MindSuggestionAgent)
    with pytest.warns(DeprecationWarning, match="make a MindSuggestionAgent or an Engine"):
        old = SuggestionAgent(backend="engine")  # type: ignore[abstract, call-arg]
    assert isinstance(old, EngineSuggestionAgent)


def test_the_moved_names_still_work_for_a_release_with_a_warning() -> None:
    with pytest.warns(DeprecationWarning, match="SuggestionAgent\\(building, backend='engine'\\)"):
        old = Suggester(load_building())
    new = EngineSuggestionAgent()
    for agent in (old.controller, new.controller):
        agent.at("HALL1")
    for _ in range(25):
        result, suggestion = old.step()
        assert suggestion == new.step() and result.to_json() == new.trace[-1]
