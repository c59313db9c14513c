"""What the user keeps in control: suggestions shown only when the agent is sure enough."""

from __future__ import annotations

import json

import pytest

from tests.assistive.test_baselines import DAYS, PROFILE, lived, moment
from triune.assistive.users import (
    BayesAgent,
    ConfidenceGate,
    Markov1Agent,
    NgramAgent,
    NoAgent,
    parse_profile,
    shipped_profile,
    simulate_days,
)
from triune.assistive.world import load_building
from triune.cli import main
from triune.errors import ValidationError

BUILDING = load_building()


def test_each_predicting_agent_says_how_sure_it_is() -> None:
    markov, ngram = Markov1Agent(), NgramAgent()
    lived(markov, DAYS)
    lived(ngram, DAYS)
    assert markov.suggest(moment(5, [])) == "COFFEE" and markov.confidence == 0.75  # 3 of 4
    assert markov.suggest(moment(5, ["WATER"])) == "RADIO" and markov.confidence == 0.5
    assert ngram.suggest(moment(5, ["COFFEE", "WATER"])) == "TV"
    assert ngram.confidence == pytest.approx(2 / 3)  # start > COFFEE > WATER: TV 2 of 3
    bayes = BayesAgent(parse_profile(PROFILE, BUILDING))
    assert bayes.suggest(moment(1, [])) == "COFFEE" and bayes.confidence == 0.7


def test_the_gate_shows_only_what_is_sure_enough() -> None:
    markov = Markov1Agent()
    lived(markov, DAYS)
    sure = ConfidenceGate(markov, 0.7)
    assert sure.suggest(moment(5, [])) == "COFFEE"  # 0.75 ≥ 0.7
    assert sure.suggest(moment(5, ["WATER"])) is None and sure.withheld == 1  # 0.5 < 0.7
    with pytest.raises(ValidationError, match="the agent none makes no prediction"):
        ConfidenceGate(NoAgent(), 0.5)
    with pytest.raises(ValidationError, match="--min-confidence must be"):
        ConfidenceGate(markov, 1.5)


def test_a_higher_threshold_shows_fewer_suggestions_and_fewer_wrong_ones() -> None:
    user = shipped_profile("first-order", BUILDING)
    shown = []
    for threshold in (0.0, 0.75, 1.0):
        gate = ConfidenceGate(Markov1Agent(), threshold)
        days = simulate_days(user, BUILDING, gate, 10, seed=3)
        shown.append((sum(d.accepted for d in days), gate.withheld))
    accepted, withheld = zip(*shown, strict=True)
    assert withheld[0] == 0 and withheld[0] < withheld[1] < withheld[2]
    assert accepted[0] >= accepted[1] >= accepted[2]


def test_the_command_takes_the_threshold(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["assistive", "simulate", "--user", "first-order", "--days", "7", "--json"]
    assert main([*args, "--agent", "markov1", "--min-confidence", "0.9"]) == 0
    gated = json.loads(capsys.readouterr().out.splitlines()[-1])["summary"]
    assert main([*args, "--agent", "markov1"]) == 0
    free = json.loads(capsys.readouterr().out.splitlines()[-1])["summary"]
    assert gated["accept_rate"] <= free["accept_rate"]
    assert main([*args, "--agent", "thesis", "--min-confidence", "0.5"]) == 2
    assert "makes no prediction to be sure of" in capsys.readouterr().err
