"""Simulated users: profiles, the longest-history rule, BCI errors and their costs, the agents."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from triune.assistive.screen import MenuScreen
from triune.assistive.users import (
    BciUser,
    Markov1Agent,
    NoAgent,
    OracleAgent,
    ThesisAgent,
    load_profile,
    parse_profile,
    simulate_days,
    summary,
)
from triune.assistive.world import load_building
from triune.errors import FileFormatError

BUILDING = load_building()
ANA = {
    "version": 1,
    "name": "ana",
    "start": "ROOM3",
    "bci_accuracy": 0.9,
    "wants_per_day": 8,
    "transitions": {
        "START": {"COFFEE": 0.7, "WATER": 0.3},
        "COFFEE": {"WATER": 0.6, "RADIO": 0.4},
        "WATER": {"COFFEE": 1.0},
        "RADIO": {"COFFEE": 1.0},
        "WATER>COFFEE": {"RADIO": 0.9, "OJ": 0.1},
        "OJ": {"WATER": 1.0},
    },
}


def profile(**changes: Any) -> dict[str, Any]:
    return {**ANA, **changes}


def test_the_longest_history_that_matches_gives_the_next_want() -> None:
    ana = parse_profile(ANA, BUILDING)
    assert ana.odds([], 1) == {"COFFEE": 0.7, "WATER": 0.3}  # START
    assert ana.odds(["COFFEE"], 1) == {"WATER": 0.6, "RADIO": 0.4}
    assert ana.odds(["WATER", "COFFEE"], 1) == {"RADIO": 0.9, "OJ": 0.1}  # two wants beat one
    assert ana.odds(["RADIO", "WATER", "COFFEE"], 1) == {"RADIO": 0.9, "OJ": 0.1}
    assert ana.odds(["RADIO", "COFFEE"], 1) == {"WATER": 0.6, "RADIO": 0.4}
    rng = np.random.default_rng(0)
    day = ana.day(1, rng)
    assert len(day) == 8 and day[0] in ("COFFEE", "WATER")
    assert ana.day(1, np.random.default_rng(0)) == day  # the same seed, the same day


def test_phases_change_the_routine_on_their_days() -> None:
    phases = [
        {"from_day": 1, "transitions": {"START": {"WATER": 1.0}, "WATER": {"WATER": 1.0}}},
        {"from_day": 16, "transitions": {"START": {"RADIO": 1.0}, "RADIO": {"RADIO": 1.0}}},
    ]
    data = {k: v for k, v in ANA.items() if k != "transitions"} | {"phases": phases}
    bob = parse_profile(data, BUILDING)
    rng = np.random.default_rng(0)
    assert bob.day(15, rng) == ["WATER"] * 8 and bob.day(16, rng) == ["RADIO"] * 8


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (profile(start="KITCHEN"), "field 'start': must be a room of the building"),
        (profile(bci_accuracy=0), "field 'bci_accuracy': must be a probability in (0, 1]"),
        (profile(wants_per_day=0), "field 'wants_per_day': must be a whole number from 1"),
        (profile(version=2), "profile version 2 is newer than this triune reads (1)"),
        (profile(colour="red"), "unknown key 'colour'"),
        (
            profile(transitions={"START": {"COFFEE": 0.5, "WATER": 0.4}, "COFFEE": {"COFFEE": 1}}),
            "row 'START': the probabilities sum to 0.9, not 1",
        ),
        (
            profile(transitions={"START": {"SING": 1.0}}),
            "row 'START': 'SING' is not a point of interest of the building",
        ),
        (
            profile(transitions={"START": {"COFFEE": 1.0}}),
            "COFFEE can occur but has no row of its own",
        ),
        (profile(transitions={"COFFEE": {"COFFEE": 1.0}}), "has no row START"),
        (
            profile(transitions={"START": {"TV": 1.0}, "TV": {"TV": 1.0}, "TV>SING": {"TV": 1}}),
            "row 'TV>SING': 'SING' in the key is not a point of interest",
        ),
        ({**ANA, "phases": []}, "needs exactly one of 'transitions' and 'phases'"),
        (profile(agenda="no\u0000where.ics"), "field 'agenda': no file"),
        (profile(agenda="missing.ics"), "field 'agenda': no file"),
    ],
)
def test_a_bad_profile_is_refused_by_file_and_field(
    tmp_path: Path, data: dict[str, Any], message: str
) -> None:
    path = tmp_path / "user.json"
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError) as caught:
        load_profile(path, BUILDING)
    assert str(caught.value).startswith(f"{path}: ") and message in str(caught.value)


class Script:
    """A scripted source of the BCI's draws: the uniform numbers and the indexes, in order."""

    def __init__(self, uniforms: list[float], indexes: list[int]) -> None:
        self.uniforms, self.indexes = uniforms, indexes

    def random(self) -> float:
        return self.uniforms.pop(0)

    def integers(self, high: int) -> int:
        index = self.indexes.pop(0)
        assert 0 <= index < high
        return index


class Hall:
    def actions_here(self) -> list[str]:
        return ["WATER", "COFFEE", "OJ"]

    def destinations(self) -> list[str]:
        return ["COR1"]

    def suggestion(self) -> str | None:
        return None


def test_a_wrong_selection_costs_its_interaction_a_cancel_and_the_way_back() -> None:
    screen = MenuScreen(Hall())
    # the first select of DO is misread as CALL_FOR_HELP (others[0]); the cancel goes right
    user = BciUser(0.9, Script([0.95, 0.1, 0.1, 0.1], [0]))  # type: ignore[arg-type]
    chosen = user.choose(screen, ["DO", "WATER"])
    assert chosen is not None and (chosen.kind, chosen.value) == ("do", "WATER")
    # 4 moves + the wrong select + the cancel, then 4 moves again (the screen went home),
    # the select of DO and the select of WATER (the first option)
    assert screen.interactions == 4 + 1 + 1 + 4 + 1 + 1 and user.errors == 1


def test_a_cancel_that_goes_wrong_needs_one_more() -> None:
    screen = MenuScreen(Hall())
    # DO misread as GO_TO (others[3]), the cancel misread as LOCK_SCREEN (index 0 of the
    # one-room Go to menu: COR1, a trip that changes nothing), then two right cancels
    user = BciUser(0.9, Script([0.95, 0.95, 0.1, 0.1, 0.1, 0.1], [3, 0]))  # type: ignore[arg-type]
    user.choose(screen, ["DO", "WATER"])
    assert user.errors == 2
    assert screen.interactions == 4 + 1 + 1 + 1 + 1 + 4 + 1 + 1


SURE = {
    "name": "sure",
    "start": "HALL1",
    "bci_accuracy": 1.0,
    "wants_per_day": 4,
    "transitions": {"START": {"COFFEE": 1.0}, "COFFEE": {"WATER": 1.0}, "WATER": {"COFFEE": 1.0}},
}


def test_the_agents_on_a_routine_with_outcomes_by_hand() -> None:
    sure = parse_profile(SURE, BUILDING)
    # without a suggestion: Do is the fifth option (4 moves, 1 select); in HALL1's Do menu
    # COFFEE is second (1 move, 1 select: 7 in all), WATER first (6): 7 + 6 + 7 + 6 a day
    none = simulate_days(sure, BUILDING, NoAgent(), 7)
    assert [(d.accepted, d.interactions, d.errors) for d in none] == [(0, 26, 0)] * 7
    # accepting is the sixth option: 5 moves and 1 select, every want
    oracle = simulate_days(sure, BUILDING, OracleAgent(), 7)
    assert [(d.accepted, d.interactions) for d in oracle] == [(4, 24)] * 7
    # markov1 knows nothing on day 1 until WATER has followed COFFEE once: it suggests the
    # 4th want, WATER (accepting costs 6, as WATER through the menus does: 7 + 6 + 7 + 6);
    # from day 2 on it knows the whole routine
    markov = simulate_days(sure, BUILDING, Markov1Agent(), 7)
    assert [(d.accepted, d.interactions) for d in markov] == [(1, 26)] + [(4, 24)] * 6
    assert summary("markov1", markov) == {
        "agent": "markov1",
        "days": 7,
        "accept_rate": 25 / 28,
        "interactions_per_want": (26 + 6 * 24) / 28,
        "accept_rate_last_7_days": 25 / 28,
    }


def test_the_thesis_agent_suggests_what_the_room_offers() -> None:
    ana = parse_profile(ANA, BUILDING)
    agent = ThesisAgent(BUILDING)
    days = simulate_days(ana, BUILDING, agent, 2)
    assert agent.agent.suggestions  # it deliberated and suggested
    made = {s["suggestion"].removeprefix("SU_") for s in agent.agent.suggestions}
    assert made <= set(BUILDING.actions())
    assert all(d.accepted <= d.wants for d in days)


def test_errors_make_every_agent_pay_on_the_same_wants() -> None:
    ana = parse_profile(ANA, BUILDING)
    clumsy = parse_profile(profile(bci_accuracy=0.6), BUILDING)
    for agent in (NoAgent, OracleAgent):
        sure_days = simulate_days(ana, BUILDING, agent(), 10, seed=3)
        clumsy_days = simulate_days(clumsy, BUILDING, agent(), 10, seed=3)
        assert [d.wants for d in sure_days] == [d.wants for d in clumsy_days]
        assert sum(d.errors for d in clumsy_days) > sum(d.errors for d in sure_days)
        assert sum(d.interactions for d in clumsy_days) > sum(d.interactions for d in sure_days)


def test_the_command_prints_a_line_a_day_and_a_summary(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from triune.cli import main

    path = tmp_path / "sure.json"
    path.write_text(json.dumps(SURE))
    assert main(["assistive", "simulate", "--user", str(path), "--agent", "markov1",
                 "--days", "7", "--json"]) == 0  # fmt: skip
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    # day 1: nothing counted before the fourth want (COFFEE then WATER again): one suggestion
    first = {"day": 1, "wants": 4, "accepted": 1, "interactions": 26, "errors": 0, "suggested": 1}
    assert lines[0] == first
    assert lines[-1]["summary"]["accept_rate"] == 25 / 28 and len(lines) == 8
    assert main(["assistive", "simulate", "--user", str(path), "--agent", "none",
                 "--days", "6"]) == 2  # fmt: skip
    assert "--days must be at least 7, got 6" in capsys.readouterr().err
    path.write_text(json.dumps({**SURE, "bci_accuracy": 2}))
    assert main(["assistive", "simulate", "--user", str(path), "--agent", "none",
                 "--days", "7"]) == 2  # fmt: skip
    assert f"{path}: field 'bci_accuracy'" in capsys.readouterr().err


def test_in_sweep_mode_the_box_moves_by_itself_and_lock_screen_stops_it() -> None:
    screen = MenuScreen(Hall(), sweep=True)
    for _ in range(8):
        screen.sweep_tick()
    assert screen.marked is not None and screen.marked.key == "LOCK_SCREEN"
    assert (screen.interactions, screen.periods) == (0, 8)  # waiting is time, not commands
    assert screen.select() is None and screen.view()["sweep"] == "locked"
    screen.sweep_tick()
    assert screen.box == 8 and screen.periods == 8  # locked: the box stays
    assert screen.select() is None and screen.view()["sweep"] == "on"
    assert screen.interactions == 2
    plain = MenuScreen(Hall())
    for _ in range(8):
        plain.move()
    chosen = plain.select()  # without the sweep, Lock Screen is a request as before
    assert chosen is not None and (chosen.kind, chosen.value) == ("request", "LOCK_SCREEN")


def test_with_the_sweep_the_user_only_selects_and_waits() -> None:
    sure = parse_profile(SURE, BUILDING)
    # accepting: wait 5 periods for Accept Suggestion, select it: 1 interaction, 5 periods
    oracle = simulate_days(sure, BUILDING, OracleAgent(), 7, sweep=True)
    assert [(d.interactions, d.periods) for d in oracle] == [(4, 20)] * 7
    # the Do menu: 4 periods to Do, a select, then 1 to COFFEE or 0 to WATER, a select
    none = simulate_days(sure, BUILDING, NoAgent(), 7, sweep=True)
    assert [(d.interactions, d.periods) for d in none] == [(8, 4 + 1 + 4 + 0 + 4 + 1 + 4 + 0)] * 7
    assert none[0].to_json()["periods"] == 18


def test_wolpaws_bits_per_selection() -> None:
    from triune.assistive.users import wolpaw_bits

    # log2 9 + 0.9 log2 0.9 + 0.1 log2(0.1 / 8) = 3.169925 − 0.136803 − 0.632193
    assert wolpaw_bits(0.9) == pytest.approx(2.400929, abs=1e-6)
    assert wolpaw_bits(1.0) == pytest.approx(3.16993, abs=1e-5)  # log2 9: all of it
    assert wolpaw_bits(1 / 9) == 0.0 and wolpaw_bits(0.05) == 0.0  # chance carries nothing
    assert wolpaw_bits(0.75, options=2) == pytest.approx(1 + 0.75 * -0.415037 - 0.5, abs=1e-6)


def test_a_profile_s_agenda_reaches_the_thesis_agent(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from triune.cli import main

    root = Path(__file__).resolve().parents[2]
    (tmp_path / "days.ics").write_bytes((root / "examples/assistive/agenda.ics").read_bytes())
    path = tmp_path / "timed.json"
    path.write_text(json.dumps({**SURE, "agenda": "days.ics"}))  # relative to the profile
    assert load_profile(path, BUILDING).agenda == tmp_path / "days.ics"
    assert main(["assistive", "simulate", "--user", str(path), "--agent", "thesis",
                 "--days", "7", "--json"]) == 0  # fmt: skip
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert lines[-1]["summary"]["agent"] == "thesis" and len(lines) == 8
