"""A user at the screen with the suggestion agent behind it, on the default building."""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from triune.assistive.agent import EngineSuggestionAgent, MindSuggestionAgent
from triune.assistive.screen import ScreenSession
from triune.errors import StaleViewError, ValidationError

ACCEPT = ["move"] * 5 + ["select"]
GO_TO = ["move"] * 3 + ["select"]


def session_at(room: str, *goals: str, travel_steps: int = 30) -> ScreenSession:
    agent = MindSuggestionAgent()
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
    agent = MindSuggestionAgent()
    agent.controller.at("HALL1")
    log = io.StringIO()
    session = ScreenSession(agent, log=log)
    session.command("select")  # Call for help
    assert [json.loads(line) for line in log.getvalue().splitlines()] == [
        {"step": 0, "event": "request", "option": "CALL_FOR_HELP"}
    ]


def test_a_session_needs_a_room_and_a_positive_travel_time() -> None:
    with pytest.raises(ValidationError, match=r"say where the user is \(controller.at\) first"):
        ScreenSession(MindSuggestionAgent())
    agent = MindSuggestionAgent()
    agent.controller.at("HALL1")
    with pytest.raises(ValidationError, match="travel_steps must be >= 1, got 0"):
        ScreenSession(agent, travel_steps=0)


def test_the_reason_of_a_suggestion_is_one_short_line() -> None:
    import datetime as dt

    from triune.assistive.screen import suggestion_reason
    from triune.assistive.world import Agenda, Controller, load_agenda, load_building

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
    from triune.assistive.agent import RoutineLearner

    learner = RoutineLearner(MindSuggestionAgent().building.actions())
    for _ in range(3):
        learner.record_day(["COFFEE", "WATER"])
    agent = MindSuggestionAgent()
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


class Clock:
    """A clock the test moves by hand."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def coffee_session(clock: Clock, **options: Any) -> ScreenSession:
    # At HALL1 with the objective COFFEE the agent suggests, at its steps 14, 29, 44, 54 and
    # 65 (from 0): COFFEE, COFFEE, WATER, COFFEE, OJ -- the session has each a tick later.
    agent = MindSuggestionAgent()
    agent.controller.at("HALL1")
    agent.controller.add_objectives(["COFFEE"])
    return ScreenSession(agent, clock=clock, **options)


def test_a_shown_suggestion_holds_while_the_user_moves_to_it() -> None:
    clock = Clock()
    session = coffee_session(clock)
    session.run(15)
    assert session.suggestion() == "COFFEE"
    session.command("move")  # the user starts towards Accept Suggestion
    session.run(30)  # the agent chose WATER at step 45: it waits
    assert session.suggestion() == "COFFEE" and session.waiting() == "WATER"
    assert session.view()["suggestion"] == "COFFEE"
    for channel in ["move"] * 4 + ["select"]:
        session.command(channel)
    assert session.events[-1] == {"step": 45, "event": "do", "action": "COFFEE", "suggested": True}


def test_a_newer_suggestion_waits_for_the_main_menu_the_home_box_and_the_hold() -> None:
    clock = Clock()
    session = coffee_session(clock, hold=3.0)
    session.run(15)
    for _ in range(9):  # once round the menu: the box is home again
        session.command("move")
    session.run(30)  # WATER chosen at step 45, the last input at 0 s
    assert session.screen.box == 0 and session.waiting() == "WATER"
    clock.now = 2.9
    session.tick()
    assert session.suggestion() == "COFFEE"  # too soon after the last input
    clock.now = 3.0
    session.tick()
    assert session.suggestion() == "WATER" and session.waiting() is None
    assert session.events[-1] == {
        "step": 47,
        "event": "suggestion",
        "action": "WATER",
        "behavior": "DO_WATER_AT_HALL1",
    }


def test_a_newer_choice_equal_to_the_shown_one_is_not_waiting() -> None:
    clock = Clock()
    session = coffee_session(clock)
    session.run(15)
    session.command("move")
    session.run(30)
    assert session.waiting() == "WATER"
    session.run(10)  # COFFEE again at step 55: nothing waits any more
    assert session.suggestion() == "COFFEE" and session.waiting() is None


def test_in_a_submenu_the_shown_suggestion_holds() -> None:
    clock = Clock()
    session = coffee_session(clock, hold=0.0)
    session.run(15)
    for channel in ["move"] * 4 + ["select"]:  # the Do menu, whatever the hold
        session.command(channel)
    assert session.screen.menu.name == "do"
    session.run(30)
    assert session.suggestion() == "COFFEE" and session.waiting() == "WATER"


def test_while_sweeping_the_swap_waits_for_the_box_at_home() -> None:
    clock = Clock()
    session = coffee_session(clock, sweep=True)
    session.run(15)
    for _ in range(3):
        session.sweep_tick()  # the moving box is not input
    clock.now = 100.0
    session.run(30)
    assert session.screen.box == 3 and session.suggestion() == "COFFEE"
    assert session.waiting() == "WATER"
    for _ in range(6):  # round to the top left
        session.sweep_tick()
    session.tick()
    assert session.screen.box == 0 and session.suggestion() == "WATER"


def test_leaving_the_room_ends_the_suggestion() -> None:
    clock = Clock()
    session = coffee_session(clock, travel_steps=3)
    session.run(15)
    session.controller.plan_to("COR1")
    session.run(3)
    assert session.room == "COR1" and session.suggestion() is None
    assert session.waiting() is None


def test_the_version_grows_with_what_the_user_sees_and_a_stale_command_does_nothing() -> None:
    session = session_at("HALL1")
    session.run(21)
    assert session.version == 0  # steps alone show nothing new
    session.tick()
    assert session.version == 1 and session.view()["version"] == 1  # the first suggestion
    session.command("move", version=1)
    assert session.version == 2
    with pytest.raises(StaleViewError, match="meant for version 1 of the screen"):
        session.command("select", version=1)
    assert session.screen.interactions == 1 and session.version == 2


def test_a_hold_out_of_range_is_refused() -> None:
    agent = MindSuggestionAgent()
    agent.controller.at("HALL1")
    for hold in (-1, 3601, float("nan"), "3"):
        with pytest.raises(ValidationError, match="hold must be from 0 to 3600 seconds"):
            ScreenSession(agent, hold=hold)  # type: ignore[arg-type]


# -- a scripted user of a brain-computer interface -----------------------------------------

TICK = 0.1  # the agent steps ten times a second
SWEEP_TICKS = 15  # the box moves every 1.5 s when it sweeps
ACCEPT_BOX = 5


class World:
    """The session with its time: agent steps at 10 a second, the sweep every 1.5 s."""

    def __init__(self, session: ScreenSession, clock: Clock) -> None:
        self.session, self.clock, self.ticks = session, clock, 0

    def wait(self, seconds: float) -> None:
        for _ in range(round(seconds / TICK)):
            self.clock.now += TICK
            self.ticks += 1
            self.session.tick()
            if self.ticks % SWEEP_TICKS == 0:
                self.session.sweep_tick()


class ScriptedUser:
    """Reads the suggestion, moves to Accept Suggestion, selects; re-reads when refused.

    Every command carries the version of the view the user read before deciding on it, and
    each costs the user a random time to decide (a BCI selection takes seconds).
    """

    def __init__(self, world: World, rng: np.random.Generator) -> None:
        self.world, self.rng = world, rng
        self.accepted: list[tuple[str, str]] = []  # (what the user read, what was done)
        self.refused = 0

    def think(self, high: float) -> None:
        self.world.wait(float(self.rng.uniform(0.0, high)))

    def send(self, channel: str, view: dict[str, Any]) -> bool:
        try:
            self.world.session.command(channel, version=view["version"])
        except StaleViewError:
            self.refused += 1
            return False
        return True

    def accept_once(self) -> None:
        session = self.world.session
        start = self.world.ticks
        while session.suggestion() is None:
            assert self.world.ticks - start < 1200, "no suggestion in 120 s"
            self.world.wait(TICK)
        while True:
            assert self.world.ticks - start < 1200, "no accept in 120 s"
            view = session.view()
            if view["menu"] != "main" or view["suggestion"] is None:
                if view["menu"] != "main":
                    self.send("cancel", view)
                self.world.wait(TICK)
                continue
            read = view["suggestion"]
            if session.screen.sweep:
                if view["box"] != ACCEPT_BOX:
                    self.world.wait(TICK)
                    continue
                self.think(2.0)  # reaction time: the box may move on meanwhile
            else:
                self.think(2.0)
                if view["box"] != ACCEPT_BOX:
                    if self.send("move", view):
                        continue
                    continue
            done = len(session.events)
            if self.send("select", view):
                dos = [e for e in list(session.events)[done:] if e["event"] == "do"]
                assert len(dos) == 1 and dos[0]["suggested"], dos
                self.accepted.append((read, dos[0]["action"]))
                return


@pytest.mark.parametrize("sweep", [False, True], ids=["three channels", "sweep"])
def test_a_scripted_user_always_gets_the_suggestion_it_read(sweep: bool) -> None:
    accepted = refused = 0
    for seed in range(50):
        rng = np.random.default_rng(seed)
        clock = Clock()
        agent = EngineSuggestionAgent()  # the same network as the mind's, faster
        building = agent.controller.building
        wants = [str(w) for w in rng.choice(["COFFEE", "WATER", "OJ", "TV", "LUNCH"], 2, False)]
        agent.controller.at(str(rng.choice(building.rooms_offering(wants[0]))))
        agent.controller.add_objectives(wants)
        session = ScreenSession(
            agent,
            clock=clock,
            sweep=sweep,
            hold=float(rng.choice([0.0, 1.0, 3.0])),
            travel_steps=int(rng.integers(3, 15)),
        )
        world = World(session, clock)
        user = ScriptedUser(world, rng)
        user.accept_once()
        # the user sets off for the second objective: arrivals come while the user works
        session.controller.plan_to(str(rng.choice(building.rooms_offering(wants[1]))))
        user.accept_once()
        assert all(read == done for read, done in user.accepted), (seed, user.accepted)
        accepted += len(user.accepted)
        refused += user.refused
    assert accepted == 100
    assert refused > 0  # the screen did change under some commands, and refused them
