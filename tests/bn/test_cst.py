"""``mode: cst`` computes what CST's ``br.unicamp.cst.behavior.bn`` computes.

The numbers of the first tests are the values CST's own ``TestBehavior.java`` asserts
(CST-Group/cst, commit d1b727f; src/test/java/br/unicamp/cst/behavior/bn/TestBehavior.java),
each on the forager those tests build (``examples/networks/cst_forager.yaml``), with CST's
defaults: φ = 0.05, γ = 0.2, δ = 0.05, θ = 1. CST's tests give a behavior no coalition for the
spreading asserts; a step from activations of 0 spreads nothing either, so the first step of
the whole network gives the same terms. The later tests follow the update, the selection and
θ_now over steps, with values worked out by hand.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from triune import Mind
from triune.bn import (
    CST,
    Behavior,
    BehaviorNetwork,
    CarriedSelection,
    Goals,
    NetworkBinding,
    Parameters,
    explain,
    load_network,
    save_network,
)
from triune.bn._scenario import Scenario
from triune.errors import ValidationError

FORAGER = Path(__file__).parents[2] / "examples" / "networks" / "cst_forager.yaml"
GOALS = ("NOT_hungry", "exploring")


def forager(state: list[str], goals: Goals | None = None) -> BehaviorNetwork:
    net = load_network(FORAGER).network
    net.set_state(state)
    net.goals = goals if goals is not None else Goals()
    return net


def terms_of(net: BehaviorNetwork) -> dict[str, dict[str, float]]:
    result = net.step()
    t = result.terms
    return {
        name: {
            "goals": float(t.goals[i]),
            "state": float(t.state[i]),
            "backward": float(t.backward[i]),
            "forward": float(t.forward[i]),
            "take": float(t.take[i]),
            "protect": float(t.protect[i]),
            "activation": float(result.activation[i]),
        }
        for i, name in enumerate(result.names)
    }


def test_the_file_takes_cst_s_defaults() -> None:
    p = load_network(FORAGER).network.parameters
    assert p.mode is CST
    assert (p.phi, p.gamma, p.delta, p.theta) == (0.05, 0.2, 0.05, 1.0)


# CST's testSpreadActivationExploreSelected, ...EatSelected and ...ForageFoodSelected:
# (inputfromgoals, inputfromstate, activation) of EXPLORE, EAT and FORAGE; spreading 0.
SPREAD_ACTIVATION: dict[tuple[str, ...], dict[str, tuple[float, float, float]]] = {
    ("NOT_hungry", "NOT_foundFood", "NOT_exploring"): {
        "EXPLORE": (0.1, 0.05, 0.15000000000000002),
        "EAT": (0.2, 0.0, 0.2),
        "FORAGE": (0.0, 0.0, 0.0),
    },
    ("hungry", "foundFood", "exploring"): {
        "EXPLORE": (0.1, 0.0, 0.1),
        "EAT": (0.2, 0.037500000000000006, 0.23750000000000002),
        "FORAGE": (0.0, 0.025, 0.025),
    },
    ("hungry", "NOT_foundFood", "exploring"): {
        "EXPLORE": (0.1, 0.0, 0.1),
        "EAT": (0.2, 0.0125, 0.21250000000000002),
        "FORAGE": (0.0, 0.025, 0.025),
    },
}


@pytest.mark.parametrize("state", SPREAD_ACTIVATION, ids=lambda s: s[0] + "-" + s[1])
def test_cst_s_spread_activation_asserts(state: tuple[str, ...]) -> None:
    got = terms_of(forager(list(state), Goals(permanent=GOALS)))
    for name, (goals, from_state, activation) in SPREAD_ACTIVATION[state].items():
        assert got[name]["goals"] == pytest.approx(goals, abs=1e-12)
        assert got[name]["state"] == pytest.approx(from_state, abs=1e-12)
        assert got[name]["backward"] == got[name]["forward"] == 0.0
        assert got[name]["activation"] == pytest.approx(activation, abs=1e-12)
    # the exact sums CST prints: its float order is kept
    assert got["EAT"]["activation"] == SPREAD_ACTIVATION[state]["EAT"][2]


def test_cst_s_taken_away_asserts() -> None:
    assert terms_of(forager([]))["EAT"]["take"] == 0.0  # testTakenAway
    net = forager(["hungry"])  # testTakenAwayWithConflicters: FORAGE at 0.5
    net.set_activation("FORAGE", 0.5)
    assert terms_of(net)["EAT"]["take"] == pytest.approx(0.125, abs=1e-12)


def test_cst_s_backward_forward_and_protected_asserts() -> None:
    net = forager([])  # testSpreadBwExploreCompetence: FORAGE (not executable) at 0.5
    net.set_activation("FORAGE", 0.5)
    assert terms_of(net)["EXPLORE"]["backward"] == pytest.approx(0.0625, abs=1e-12)
    # testSpreadFwForageFoodCompetence: EXPLORE executable (at the last step) and at 0.5
    net = forager(["NOT_hungry"])
    net.step()
    net.set_activation("EXPLORE", 0.5)
    assert terms_of(net)["FORAGE"]["forward"] == pytest.approx(0.0625, abs=1e-12)
    # testInputFromGoalsOfTypeProtected: NOT_hungry protected (false), EXPLORE deletes it
    protect = terms_of(forager([], Goals(protected=["NOT_hungry"])))["EXPLORE"]["protect"]
    assert protect == pytest.approx(0.05, abs=1e-12)


def test_the_thesis_network_gives_other_numbers_on_the_same_asserts() -> None:
    """Where the modes part: δ/γ on backward links, and goal energy for protected goals."""
    spbn = Parameters(phi=0.05, gamma=0.2, delta=0.05, theta=1.0)
    net = forager([])
    net.parameters = spbn
    net.set_activation("FORAGE", 0.5)
    assert terms_of(net)["EXPLORE"]["backward"] == pytest.approx(0.25)  # no δ/γ
    cst = terms_of(forager(["NOT_hungry"], Goals(protected=["NOT_hungry"])))
    assert cst["EAT"]["goals"] == pytest.approx(0.2)  # a protected goal is a goal in CST
    net = forager(["NOT_hungry"], Goals(protected=["NOT_hungry"]))
    net.parameters = spbn
    assert terms_of(net)["EAT"]["goals"] == 0.0


def one_eater(gamma: float = 0.2, theta: float = 1.0) -> BehaviorNetwork:
    eat = Behavior("EAT", ["food"], [], ["full"], [])
    params = Parameters.for_mode(CST, gamma=gamma, theta=theta)
    return BehaviorNetwork([eat], params, state=["food"], goals=Goals(permanent=["full"]))


def test_the_update_the_active_behavior_and_theta_step_by_step() -> None:
    net = one_eater()
    # raw = φ + γ = 0.25; α' = 0.25·(1 − 0)/1 + 0; below θ = 1: θ_now × 0.01
    first = net.step()
    assert first.activation_of("EAT") == pytest.approx(0.25)
    assert first.selected is None and first.theta == pytest.approx(0.01)
    # α' = 0.25·(1 − 0.25)/1 + 0.25 = 0.4375 ≥ 0.01: chosen, keeps it, θ_now back to 1
    second = net.step()
    assert second.selected == "EAT" and second.selected_activation == pytest.approx(0.4375)
    assert second.activation_of("EAT") == pytest.approx(0.4375) and second.theta == 1.0
    # still active in the same state: at 0, and it runs again
    third = net.step()
    assert third.ran == ("EAT",) and third.activation_of("EAT") == 0.0
    # the state changed: it stops, nothing runs this step
    net.update_state(set=["hungry"])
    fourth = net.step()
    assert fourth.ran == () and fourth.activation_of("EAT") == 0.0 and fourth.theta == 1.0
    # free again: from 0, 0.25 again, below θ = 1
    fifth = net.step()
    assert fifth.activation_of("EAT") == pytest.approx(0.25) and fifth.selected is None


def test_a_raw_sum_above_one_becomes_the_behavior_s_maximum() -> None:
    net = one_eater(gamma=2.0, theta=5.0)
    # raw = 0.05 + 2 = 2.05 > 1: max 2.05, α' = 2.05·1/2.05 = 1; then 2.05·0/2.05 + 1 = 1
    first, second = net.run(2)
    assert first.activation_of("EAT") == pytest.approx(1.0) and first.selected is None
    assert second.selected == "EAT" and second.selected_activation == pytest.approx(1.0)


def test_once_only_goals_stay_goals_and_true_goals_feed_energy() -> None:
    eat = Behavior("EAT", [], [], ["full"], [])
    net = BehaviorNetwork(
        [eat], Parameters.for_mode(CST), state=["full"], goals=Goals(once_only=["full"])
    )
    result = net.step()
    assert result.achieved == () and net.goals.once_only == {"full"}
    assert float(result.terms.goals[0]) == pytest.approx(0.2)


def test_the_binding_carries_the_step_in_the_selection_memory() -> None:
    engine = load_network(FORAGER).network
    mind = Mind(seed=0)
    binding = NetworkBinding(mind, load_network(FORAGER).network)
    for _ in range(10):
        expected = engine.step()
        mind.step()
        assert binding.activation.info == expected.activations()
        assert CST.ran(binding.selected.info) == list(expected.ran)
    assert isinstance(binding.selected.info, CarriedSelection)
    assert binding.selected.info.carry is not None
    assert "bn.selected" in [memory.name for memory in binding.codelets[0].inputs]


def test_explain_shows_cst_s_update_and_its_links(tmp_path: Path) -> None:
    net = forager([])
    net.set_activation("FORAGE", 0.5)
    result = net.step()
    why = explain(net, result, "EXPLORE")
    backward = [c for c in why.contributions if c.term == "backward"]
    assert [(c.source, c.proposition) for c in backward] == [("FORAGE", "hungry")]
    assert backward[0].amount == pytest.approx(0.0625)
    assert "raw·(1 − α)/max + α" in why.reason
    path = tmp_path / "saved.yaml"
    save_network(Scenario(load_network(FORAGER).network), path)
    assert "mode: cst" in path.read_text() and "pi" not in path.read_text()


def test_cst_networks_refuse_what_cst_does_not_read(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("mode: cst\nparameters: {pi: 0.3}\nbehaviors: []\n")
    with pytest.raises(ValidationError, match="pi"):
        load_network(path)
