"""The POMDP agent: its belief, what each suggestion saves, and the plan pomdp-py makes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.assistive.test_baselines import DAYS, lived, moment
from triune.assistive.users import PomdpAgent, shipped_profile, simulate_days
from triune.assistive.users._pomdp_agent import NOTHING, plan
from triune.assistive.world import load_building
from triune.cli import main

BUILDING = load_building()


def test_the_plan_maximizes_the_interactions_saved_less_the_wrong_ones() -> None:
    belief = {"COFFEE": 0.6, "TV": 0.3, "WATER": 0.1}
    saved = {"COFFEE": 5, "TV": 9, "WATER": 5}
    # COFFEE 0.6·5 − 0.4·0.5 = 2.8; TV 0.3·9 − 0.7·0.5 = 2.35; WATER 0.05; nothing 0
    assert plan(belief, saved, 0.9, 0.5) == "COFFEE"
    # a wrong suggestion that costs 2: COFFEE 3 − 0.8 = 2.2, TV 2.7 − 1.4 = 1.3
    assert plan(belief, saved, 0.9, 2.0) == "COFFEE"
    even = {w: 0.125 for w in BUILDING.actions()}
    # each 0.125·3 − 0.875·0.5 = −0.0625 < 0: nothing; DINNER's 0.125·4 − 0.4375 > 0
    assert plan(even, dict.fromkeys(even, 3), 0.9, 0.5) == NOTHING
    assert plan(even, dict.fromkeys(even, 3) | {"DINNER": 4}, 0.9, 0.5) == "DINNER"


def test_a_suggestion_saves_the_menus_it_spares() -> None:
    agent = PomdpAgent(BUILDING)
    # in HALL1 (Do menu: WATER, COFFEE, OJ) Do costs 5 + the place, Accept 6: 0, 1, 2 saved
    assert [agent.saved("HALL1", w) for w in ("WATER", "COFFEE", "OJ")] == [0, 1, 2]
    assert agent.saved("ROOM3", "WATER") > agent.saved("HALL1", "WATER")  # a Go to spared too


def test_the_belief_is_the_back_off_counts_each_seen_want_raised_by_a_half() -> None:
    agent = PomdpAgent(BUILDING)
    assert agent.suggest(moment(1, [])) is None  # nothing seen: nothing to believe
    lived(agent, DAYS)
    # start > COFFEE > WATER: TV twice, RADIO once (seen 3 ≥ 2 times); COFFEE, OJ, WATER
    # seen in the window too: counts + 0.5 over 5 wants: TV 2.5, RADIO 1.5, others 0.5 (5.5)
    belief = agent.belief(moment(5, ["COFFEE", "WATER"]))
    assert belief == pytest.approx(
        {
            "TV": 2.5 / 5.5,
            "RADIO": 1.5 / 5.5,
            "COFFEE": 0.5 / 5.5,
            "OJ": 0.5 / 5.5,
            "WATER": 0.5 / 5.5,
        }
    )
    assert agent.suggest(moment(5, ["COFFEE", "WATER"])) == "TV"


def test_it_takes_the_users_accuracy_and_runs_in_the_simulation_and_the_command(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    user = shipped_profile("first-order", BUILDING)
    agent = PomdpAgent.for_user(BUILDING, None, user)
    assert agent.accuracy == user.bci_accuracy
    days = simulate_days(user, BUILDING, agent, 8, seed=0)
    assert sum(d.accepted for d in days) > 0
    assert main(["assistive", "simulate", "--user", "first-order", "--agent", "pomdp",
                 "--days", "7", "--wrong-cost", "3", "--json"]) == 0  # fmt: skip
    summary = json.loads(capsys.readouterr().out.splitlines()[-1])["summary"]
    assert summary["agent"] == "pomdp"
    assert main(["assistive", "simulate", "--user", "first-order", "--agent", "pomdp",
                 "--days", "7", "--wrong-cost", "-1"]) == 2  # fmt: skip
