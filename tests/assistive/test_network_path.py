"""One path for every prediction: advice into the thesis' network, or the suggestion itself."""

from __future__ import annotations

import pytest

from triune.assistive.agent import LearningAgent
from triune.assistive.users import (
    Markov1Agent,
    NgramAgent,
    NoAgent,
    ThroughNetwork,
    parse_profile,
    routed,
    simulate_days,
)
from triune.assistive.world import load_building
from triune.cli import main
from triune.errors import ValidationError

from .test_simulated_users import SURE

BUILDING = load_building()


def test_a_sure_prediction_through_the_network_is_the_suggestion() -> None:
    # COFFEE and WATER alternate for sure: once counted, markov1 is sure (confidence 1), its
    # advice weighs φ, and the network deliberating toward the predicted want suggests it
    sure = parse_profile(SURE, BUILDING)
    direct = simulate_days(sure, BUILDING, Markov1Agent(), 7)
    through = simulate_days(sure, BUILDING, ThroughNetwork(Markov1Agent(), BUILDING), 7)
    assert [d.accepted for d in direct] == [1] + [4] * 6
    assert [d.accepted for d in through][1:] == [d.suggested for d in through][1:] == [4] * 6
    # on day 1 markov1 has counted nothing before its fourth want: the network, unadvised,
    # suggests from the room's DO behaviors by itself (HALL1 offers COFFEE and WATER)
    assert through[0].suggested == 4


def test_the_network_path_keeps_the_agents_confidence_and_what_it_learns() -> None:
    sure = parse_profile(SURE, BUILDING)
    ngram = NgramAgent()
    wrapped = ThroughNetwork(ngram, BUILDING)
    simulate_days(sure, BUILDING, wrapped, 7)
    assert wrapped.confidence == ngram.confidence == 1.0
    assert [len(wants) for _, wants in ngram.days] == [4] * 7


def test_a_path_is_chosen_for_predicting_agents_only() -> None:
    learning = LearningAgent(BUILDING)
    assert routed(learning, "direct", BUILDING, None) is learning
    assert not learning.through_network
    assert isinstance(routed(Markov1Agent(), "network", BUILDING, None), ThroughNetwork)
    markov = Markov1Agent()
    assert routed(markov, "direct", BUILDING, None) is markov
    with pytest.raises(ValidationError, match="--path must be one of direct, network"):
        routed(markov, "sideways", BUILDING, None)
    with pytest.raises(ValidationError, match="the agent none makes no prediction"):
        routed(NoAgent(), "network", BUILDING, None)
    with pytest.raises(ValidationError, match="learning advises the network already"):
        ThroughNetwork(LearningAgent(BUILDING), BUILDING)


def test_learning_on_the_direct_path_suggests_glas_prediction() -> None:
    sure = parse_profile(SURE, BUILDING)
    agent = LearningAgent(BUILDING, through_network=False)
    days = simulate_days(sure, BUILDING, agent, 7)
    # nothing learned before day 2; from then on GLAS foresees every want of the sure routine
    assert [d.accepted for d in days][1:] == [4] * 6
    assert agent.prediction is not None and agent.confidence == 1.0


def test_the_command_takes_a_path(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["assistive", "simulate", "--user", "first-order", "--days", "7", "--json"]
    assert main([*args, "--agent", "ngram", "--path", "network"]) == 0
    assert '"summary"' in capsys.readouterr().out
    assert main([*args, "--agent", "none", "--path", "network"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["triune: error: --path: the agent none makes no prediction"]
