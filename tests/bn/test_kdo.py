"""``mode: dorer`` computes what Dorer's ``kdo.ebn`` computes.

Each network file in ``tests/bn/kdo/`` is one of kdo's unit tests (kdolib of
magmaOffenburg/magmaRelease, commit 98aedca, ``kdolib/src/test/java/kdo/ebn/``) written as a
network: its mocked links become behaviors and goals that give the link the values the mock
gave. ``tests/bn/kdo/recorded/`` holds what kdo itself computed on each file, decision by
decision and spreading by spreading (``KdoReplay.java`` there ran kdo's own ``decide()``; see
the README there). Each test compares triune's numbers with kdo's to 1e-9, and asserts the
value kdo's test asserts, within that test's own tolerance.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from triune.bn import DORER, BehaviorNetwork, StepResult, explain, load_network
from triune.errors import ValidationError

HERE = Path(__file__).parent / "kdo"
NETWORKS = sorted(p.stem for p in HERE.glob("*.json"))


def recorded(name: str) -> list[dict[str, Any]]:
    decisions: list[dict[str, Any]] = json.loads((HERE / "recorded" / f"{name}.json").read_text())[
        "decisions"
    ]
    return decisions


def run(name: str, steps: int = 3) -> tuple[BehaviorNetwork, list[StepResult]]:
    net = load_network(HERE / f"{name}.json").network
    assert net.mode is DORER
    return net, net.run(steps)


@pytest.mark.parametrize("name", NETWORKS)
def test_every_spreading_of_every_decision_is_kdo_s(name: str) -> None:
    net, results = run(name)
    for result, decision in zip(results, recorded(name), strict=True):
        spreads = result.carry.spreads
        assert len(spreads) == len(decision["spreads"])
        for (activation, ran), theirs in zip(spreads, decision["spreads"], strict=True):
            assert dict(zip(result.names, activation, strict=True)) == pytest.approx(
                theirs["activation"], abs=1e-9
            )
            assert sorted(result.names[x] for x in ran) == sorted(theirs["ran"])
        last = decision["spreads"][-1]
        executability = dict(zip(result.names, result.inputs.executability.tolist(), strict=True))
        assert executability == pytest.approx(last["executability"], abs=1e-9)
        for x, behavior in enumerate(result.names):
            assert list(result.carry.tracks[x]) == pytest.approx(last["tracks"][behavior], abs=1e-9)
        thresholds = dict(zip(net.resources, result.carry.thresholds, strict=True))
        assert thresholds == pytest.approx(last["thresholds"], abs=1e-9)


def first(name: str) -> StepResult:
    return run(name, 1)[1][0]


def activation(result: StepResult, behavior: str) -> float:
    return float(result.terms.raw[result.names.index(behavior)])


def test_extended_behavior_network_test() -> None:
    """testSpreadActivation, testDecide, testDecideConcurrent (kdo allows ±0.01)."""
    _, results = run("full_network")
    one = results[0]
    assert one.inputs.executability.tolist() == pytest.approx([1.0, 1.0], abs=0.01)
    assert [activation(one, b) for b in one.names] == pytest.approx([0.43, 0.43], abs=0.01)
    assert [r.activation_of("competence1") for r in results] == pytest.approx(
        [0.43, 0.645, 0.7525], abs=1e-12
    )  # spreading as the three steps the issue of kdo's numbers quotes
    assert one.ran == ("competence1",)  # testDecide: resource1's threshold 0.8 > 0.43
    assert first("full_network_concurrent").ran == ("competence1", "competence2")


def test_goal_and_protected_goal_link_tests() -> None:
    one = first("goal_links")
    assert activation(one, "GOAL_FULL") == pytest.approx(0.8 * 1.0 * 1.0, abs=1e-4)
    assert activation(one, "GOAL_WEAK") == pytest.approx(0.8 * 0.6 * 0.4, abs=1e-4)
    assert activation(one, "PROTECTED_FULL") == pytest.approx(-0.7 * 1.0 * 1.0, abs=1e-4)
    assert activation(one, "PROTECTED_WEAK") == pytest.approx(-0.7 * 0.6 * 0.4, abs=1e-4)


def test_successor_and_conflictor_link_tests() -> None:
    one = first("successor_links")
    assert activation(one, "MAKES_TRUE") == pytest.approx(0.0, abs=1e-4)
    assert activation(one, "MAKES_PARTLY") == pytest.approx(0.8 * 0.5 * 0.7 * 0.5, abs=1e-4)
    one = first("conflictor_links")
    assert activation(one, "UNDOES_TRUE") == pytest.approx(-0.7, abs=1e-4)
    assert activation(one, "UNDOES_HALF") == pytest.approx(-0.7 * 0.5 * 0.5 * 0.5, abs=1e-4)


def test_resource_test() -> None:
    assert first("resource_threshold").theta == pytest.approx(0.4, abs=0.001)
    assert first("resource_threshold_bottom").theta == pytest.approx(0.00001, abs=1e-7)


def test_competence_test_activations_and_executability() -> None:
    one = first("competence")
    e = dict(zip(one.names, one.inputs.executability.tolist(), strict=True))
    assert e["EMPTY"] == pytest.approx(1.0, abs=0.001)  # testCalculateExecutability
    assert e["FUZZY"] == pytest.approx(0.6 * 0.7, abs=0.001)  # ...Fuzzy
    assert activation(one, "EMPTY") == pytest.approx(0.0, abs=0.001)  # ...ActivationEmpty
    tracks = dict(zip(one.names, one.carry.tracks, strict=True))
    at = {g: i for i, g in enumerate(one.carry.goals)}
    assert tracks["ONE_GOAL_LINK"][at["g1"]] == pytest.approx(0.7, abs=0.001)  # ExternOne
    assert tracks["TWO_LINKS"][at["g2"]] == pytest.approx(0.7, abs=0.001)  # ExternTwo
    spreading = tracks["SPREADING"]  # testCalculateSpreadingActivation
    assert (spreading[at["h0"]], spreading[at["h1"]]) == pytest.approx((0.7, 0.4), abs=0.001)
    _, results = run("competence_activation", 2)  # testCalculateActivation
    assert [r.activation_of("TWO_GOALS") for r in results] == pytest.approx(
        [0.4, 0.5 * 0.4 + 0.4], abs=1e-5
    )
    assert first("perform_with_resource").ran == ("competence1",)  # testPerformWithResource


def test_a_behavior_that_needs_units_the_network_lacks_is_refused(tmp_path: Path) -> None:
    """testPerformWithResourceNotEnoughAmount: kdo never runs it; triune refuses the file."""
    network = json.loads((HERE / "perform_with_resource.json").read_text())
    network["resources"] = {"resource0": 1}
    network["behaviors"][0]["uses"] = {"resource0": 2}
    path = tmp_path / "lacking.json"
    path.write_text(json.dumps(network))
    with pytest.raises(ValidationError, match="could never run"):
        load_network(path)


def test_explain_gives_each_goal_s_strongest_link_and_every_spreading() -> None:
    net = load_network(HERE / "conflictor_links.json").network
    result = net.step()
    why = explain(net, result, "UNDOES_HALF")
    (take,) = why.contributions
    assert (take.term, take.source, take.proposition) == ("take", "NEEDS_HALF", "p2")
    assert take.amount == pytest.approx(-0.7 * 0.5 * 0.5 * 0.5)
    assert why.terms["take"] == pytest.approx(0.0875)
    assert why.reason.startswith("did not run (spread 1: α = -0.0875")
    assert why.reason.count("spread ") == len(result.carry.spreads) == 1


def test_a_decision_spreads_again_until_something_runs(tmp_path: Path) -> None:
    """A = 0.8·0.25 = 0.2 < θ = 0.5 at the first spreading; 0.5·0.2 + 0.2 = 0.3 at the second
    (the threshold now 0.5 − 0.1 = 0.4), 0.35 at the third (0.3), which runs."""
    path = tmp_path / "slow.json"
    path.write_text(
        json.dumps(
            {
                "mode": "dorer",
                "parameters": {"theta": 0.5},
                "resources": {"hands": 1},
                "behaviors": [{"name": "A", "add": ["g"], "uses": {"hands": 1}}],
                "goals": {"permanent": ["g"], "importance": {"g": 0.25}},
            }
        )
    )
    result = load_network(path).network.step()
    assert [spread[0][0] for spread in result.carry.spreads] == pytest.approx([0.2, 0.3, 0.35])
    assert [spread[1] for spread in result.carry.spreads] == [(), (), (0,)]
    assert result.ran == ("A",) and result.activation_of("A") == pytest.approx(0.35)
    assert result.theta == pytest.approx(0.2)  # asked three times: 0.5 − 3 · 0.1


def test_extended_networks_read_negated_propositions() -> None:
    from triune.bn import EXTENDED, Behavior, BehaviorNetwork, Goals, Parameters

    rest = Behavior("REST", ["not busy"], [], ["rested"], [])
    net = BehaviorNetwork(
        [rest], Parameters(mode=EXTENDED), state={"busy": 0.25}, goals=Goals(["rested"])
    )
    result = net.step()
    assert result.terms.executability is not None
    assert float(result.terms.executability[0]) == pytest.approx(0.75)  # 1 − τ(busy)
    assert float(result.terms.state[0]) == pytest.approx(0.1 * 0.75)  # φ / 1 / 1 · τ(not busy)


def test_a_simulated_not_p_effect_makes_p_false(tmp_path: Path) -> None:
    from triune.bn import Simulation

    path = tmp_path / "rest.json"
    path.write_text(
        json.dumps(
            {
                "mode": "dorer",
                "behaviors": [
                    {"name": "STOP", "add": ["not busy", "rested"], "delete": ["not calm"]}
                ],
                "state": {"busy": 1.0},
                "goals": {"permanent": ["rested"]},
            }
        )
    )
    step = Simulation(load_network(path)).step()
    assert step.result.ran == ("STOP",)
    assert step.truth_after == {"rested": 1.0, "calm": 1.0}  # busy is 0 now, calm made true
