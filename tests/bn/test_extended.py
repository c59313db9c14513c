"""Extended behavior networks: hand-computed steps, concurrency, and the spBN kept exact."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from triune import Mind
from triune.bn import EXTENDED, Behavior, BehaviorNetwork, Goals, NetworkBinding, Parameters
from triune.bn._extended import executability, extended_behavior_terms, extended_terms
from triune.errors import ValidationError

from .test_equivalence import PROPS, behaviors


def chain(
    theta: float,
    uses_a: dict[str, int] | None = None,
    uses_b: dict[str, int] | None = None,
    resources: dict[str, int] | None = None,
) -> BehaviorNetwork:
    """A needs p (0.8) and adds q with expectation 0.5; B needs q (0.4) and adds the goal g."""
    net = BehaviorNetwork(
        [
            Behavior("A", ["p"], add={"q": 0.5}, uses=uses_a),
            Behavior("B", ["q"], add=["g"], uses=uses_b),
        ],
        extended(theta=theta),
        state={"p": 0.8, "q": 0.4},
        goals=Goals(permanent=["g"]),
        resources=resources,
    )
    net.set_activation("A", 1.0)
    net.set_activation("B", 2.0)
    return net


def extended(theta: float = 1.0) -> Parameters:
    return Parameters(phi=0.2, gamma=0.5, delta=0.1, pi=10.0, theta=theta, mode=EXTENDED)


def test_a_step_weights_every_link_by_truth_values_and_expectations() -> None:
    result = chain(theta=5.0).step()
    t = result.terms
    # state: φ·τ — A: 0.2·0.8, B: 0.2·0.4
    assert t.state.tolist() == pytest.approx([0.16, 0.08])
    # goals: B adds g, untrue: γ·1·1·(1 − 0) = 0.5
    assert t.goals.tolist() == pytest.approx([0.0, 0.5])
    # backward B→A through q: α_B·(1 − e_B)·(1 − τ_q)·ex(A, q) = 2·0.6·0.6·0.5
    assert t.backward.tolist() == pytest.approx([0.36, 0.0])
    # forward A→B through q: α_A·(φ/γ)·e_A·(1 − τ_q)·ex(A, q) = 1·0.4·0.8·0.6·0.5
    assert t.forward.tolist() == pytest.approx([0.0, 0.096])
    assert t.raw.tolist() == pytest.approx([1.52, 2.676])
    assert t.executability is not None
    assert t.executability.tolist() == pytest.approx([0.8, 0.4])
    # execution values 1.216 and 1.0704, below θ = 5: nothing runs, θ_now decays
    assert result.ran == () and result.selected is None
    assert result.theta == pytest.approx(4.5)


def test_behaviors_without_resources_run_together_highest_first() -> None:
    result = chain(theta=1.0).step()
    assert result.ran == ("A", "B")  # 1.216 before 1.0704
    assert result.ran_activations == pytest.approx((1.52, 2.676))
    assert result.activations() == {"A": 0.0, "B": 0.0}
    assert result.theta == 1.0
    assert result.to_json()["selected"] == ["A", "B"]


def test_a_shared_resource_lets_only_the_higher_execution_value_run() -> None:
    one = chain(theta=1.0, uses_a={"hands": 1}, uses_b={"hands": 1}, resources={"hands": 1})
    result = one.step()
    assert result.ran == ("A",)  # B's activation (higher) times its executability is lower
    assert result.activation_of("B") == pytest.approx(2.676)
    two = chain(theta=1.0, uses_a={"hands": 1}, uses_b={"hands": 1}, resources={"hands": 2})
    assert two.step().ran == ("A", "B")
    apart = chain(
        theta=1.0, uses_a={"hands": 1}, uses_b={"legs": 1}, resources={"hands": 1, "legs": 1}
    )
    assert apart.step().ran == ("A", "B")


def test_a_behavior_whose_effects_are_already_true_gains_nothing_from_its_goal() -> None:
    def goals_term(truth: float) -> float:
        net = BehaviorNetwork(
            [Behavior("EAT", add={"fed": 0.9})],
            extended(),
            state={"fed": truth} if truth else {},
            goals=Goals(permanent=["fed"]),
        )
        return float(net.step().terms.goals[0])

    assert goals_term(0.0) == pytest.approx(0.5 * 0.9)
    assert goals_term(0.25) == pytest.approx(0.5 * 0.9 * 0.75)
    assert goals_term(1.0) == 0.0


def test_goal_strength_is_importance_times_relevance() -> None:
    # the thesis' EAT with hunger as the relevance of the goal fed, importance 2
    def step(hungry: float) -> tuple[float, float]:
        net = BehaviorNetwork(
            [Behavior("EAT", ["food"], add={"fed": 0.9}, delete=["food"])],
            extended(),
            state={"food": 0.5, "hungry": hungry, "fed": 0.2},
            goals=Goals(permanent=["fed"], importance={"fed": 2}, relevance={"fed": "hungry"}),
        )
        t = net.step().terms
        return float(t.state[0]), float(t.goals[0])

    state, goals = step(0.8)
    assert state == pytest.approx(0.2 * 0.5)
    assert goals == pytest.approx(0.5 * (2 * 0.8) * 0.9 * (1 - 0.2))  # 0.576
    assert step(0.0)[1] == 0.0  # not hungry: the goal does not matter now


def test_protected_goals_and_conflicters_weigh_by_truth_and_expectation() -> None:
    net = BehaviorNetwork(
        [Behavior("C", ["r"], delete={"s": 0.5}), Behavior("D", ["s"], add=["t"])],
        extended(),
        state={"r": 1.0, "s": 0.6},
        goals=Goals(protected=["s"], importance={"s": 2}),
    )
    net.set_activation("C", 0.5)
    net.set_activation("D", 1.0)
    t = net.step().terms
    # protect(C) = δ·(importance 2 · truth 0.6)·expectation 0.5
    assert float(t.protect[0]) == pytest.approx(0.1 * 1.2 * 0.5)
    # D needs s, C deletes it: α_D·(δ/γ)·τ_s·ex = 1·0.2·0.6·0.5, under α_C = 0.5
    assert float(t.take[0]) == pytest.approx(0.06)


def test_once_only_goals_are_dropped_when_fully_true() -> None:
    net = BehaviorNetwork(
        [Behavior("GO", add=["there"])],
        Parameters(mode=EXTENDED),
        state={"there": 0.9},
        goals=Goals(once_only=["there"]),
    )
    assert net.step().achieved == ()
    net.update_state(set={"there": 1.0})
    assert net.step().achieved == ("there",)


def test_the_spbn_refuses_what_only_an_extended_network_reads() -> None:
    with pytest.raises(
        ValidationError, match=r"truth values between 0 and 1 \(p\) need .*mode: extended"
    ):
        BehaviorNetwork([Behavior("A", ["p"])], state={"p": 0.5})
    with pytest.raises(ValidationError, match="expectations and resource uses need"):
        BehaviorNetwork([Behavior("A", add={"p": 0.5})]).step()
    with pytest.raises(ValidationError, match="importance and relevance need"):
        BehaviorNetwork([Behavior("A")], goals=Goals(importance={"p": 2})).step()
    crisp = BehaviorNetwork([Behavior("A", ["p"])], state={"p": 1.0, "q": 0.0})
    assert crisp.state == {"p"}


def test_a_use_of_an_undeclared_or_too_large_resource_is_refused_by_name() -> None:
    extended = Parameters(mode=EXTENDED)
    with pytest.raises(ValidationError, match="'uses' names the resource 'legs'"):
        BehaviorNetwork([Behavior("A", uses={"legs": 1})], extended, resources={"hands": 2}).step()
    with pytest.raises(ValidationError, match="needs 3 of 'hands', of which the network has 2"):
        BehaviorNetwork([Behavior("A", uses={"hands": 3})], extended, resources={"hands": 2}).step()


truths = st.dictionaries(st.sampled_from(PROPS), st.sampled_from([0.0, 0.25, 0.5, 0.9, 1.0]))


@settings(max_examples=150, deadline=None, derandomize=True)
@given(behaviors(), truths, st.sets(st.sampled_from(PROPS)), st.sets(st.sampled_from(PROPS)))
def test_the_vector_step_equals_the_link_by_link_equations(
    bs: list[Behavior], truth: dict[str, float], goals: set[str], protected: set[str]
) -> None:
    net = BehaviorNetwork(
        bs,
        Parameters(mode=EXTENDED, gamma=0.2, delta=0.3),
        state=truth,
        goals=Goals(permanent=goals, protected=protected, importance={g: 0.5 for g in goals}),
    )
    for i, name in enumerate(net.names):
        net.set_activation(name, 0.1 * (i + 1))
    links = net.links
    alpha = np.asarray([net.activation(n) for n in links.names])
    inputs = net.step_inputs()
    tau, g, r = inputs.tau, inputs.g, inputs.r
    terms = extended_terms(links, alpha, tau, g, r)
    e = executability(links, tau)
    for y in range(links.n):
        one_by_one = extended_behavior_terms(links, y, alpha, tau, g, r, e)
        vector = (
            terms.state,
            terms.goals,
            terms.protect,
            terms.backward,
            terms.forward,
            terms.take,
        )
        assert one_by_one == tuple(float(v[y]) for v in vector)


@settings(max_examples=150, deadline=None, derandomize=True)
@given(behaviors(), st.sets(st.sampled_from(PROPS)), st.sets(st.sampled_from(PROPS)))
def test_on_crisp_values_with_no_goal_true_the_extended_terms_are_the_spbns_to_the_bit(
    bs: list[Behavior], state: set[str], goals: set[str]
) -> None:
    goals -= state
    spbn = BehaviorNetwork(bs, Parameters(gamma=0.2), state=state, goals=Goals(permanent=goals))
    extended = BehaviorNetwork(
        bs, Parameters(gamma=0.2, mode=EXTENDED), state=state, goals=Goals(permanent=goals)
    )
    for _ in range(3):
        for i, name in enumerate(spbn.names):
            spbn.set_activation(name, 0.3 * (i + 1))
            extended.set_activation(name, 0.3 * (i + 1))
        a, b = spbn.step().terms, extended.step().terms
        assert a.scaled.tobytes() == b.scaled.tobytes()
        assert a.executable.tolist() == b.executable.tolist()


@settings(max_examples=40, deadline=None, derandomize=True)
@given(behaviors(), st.lists(truths, min_size=1, max_size=4), st.sets(st.sampled_from(PROPS)))
def test_in_a_mind_an_extended_network_steps_exactly_as_the_engine(
    bs: list[Behavior], timeline: list[dict[str, float]], goals: set[str]
) -> None:
    def build() -> BehaviorNetwork:
        return BehaviorNetwork(
            [handed(b) if i % 2 else b for i, b in enumerate(bs)],
            Parameters(mode=EXTENDED, gamma=0.2, theta=0.05),
            goals=Goals(permanent=goals, once_only=set(PROPS[:2]) - goals),
            resources={"hands": 1},
        )

    engine, mind = build(), Mind(seed=0)
    binding = NetworkBinding(mind, build())
    for truth in timeline * 3:
        engine.set_state(truth)
        binding.set_state(truth)
        expected = engine.step()
        mind.step()
        assert binding.activation.info == expected.activations()  # exactly
        assert binding.selected.info == expected.ran
        assert binding.theta.info == expected.theta
    assert binding.goals.info.achieved == engine.goals.achieved
    assert mind.errors == ()


def handed(b: Behavior) -> Behavior:
    """``b`` using one unit of the resource ``hands``."""
    lists = (b.preconditions, b.soft_preconditions, b.add, b.delete)
    return Behavior(b.name, *lists, uses={"hands": 1})


class Pantry:
    """A world of degrees: each STOCK fills a quarter of the shelf, and the shelf is the truth."""

    def __init__(self) -> None:
        self.shelf = 0.0
        self.acted: list[str] = []

    def propositions(self) -> dict[str, float]:
        return {"stocked": self.shelf, "open": 1.0}

    def act(self, behavior: str) -> None:
        self.acted.append(behavior)
        if behavior == "STOCK":
            self.shelf = min(1.0, self.shelf + 0.25)


def test_a_mind_hands_every_behavior_that_ran_to_a_world_of_truth_values() -> None:
    net = BehaviorNetwork(
        [Behavior("STOCK", ["open"], add={"stocked": 0.5}), Behavior("SING", add=["song"])],
        extended(theta=0.05),
        goals=Goals(once_only=["stocked"], permanent=["song"]),
    )
    mind, world = Mind(seed=0), Pantry()
    binding = NetworkBinding(mind, net, world=world)
    assert binding.state.info == {"open": 1.0}  # the world as it is; 0 is left out
    mind.step()
    # SING: goals γ·(1 − 0) = 0.5; STOCK: state φ·1 = 0.2 + goals γ·0.5·(1 − 0) = 0.25: 0.45
    assert binding.selected.info == ("SING", "STOCK") and world.acted == ["SING", "STOCK"]
    assert binding.state.info == {"stocked": 0.25, "open": 1.0}
    mind.run(4)
    assert world.shelf == 1.0 and binding.goals.info.achieved == ["stocked"]


def test_a_truth_value_of_zero_makes_a_proposition_false() -> None:
    net = BehaviorNetwork([Behavior("A", ["p"])], extended(), state={"p": 0.5, "q": 0.0})
    assert net.truth == {"p": 0.5} and net.executability("A") == 0.5
    net.update_state(set={"p": 0.0, "r": 0.3})
    assert net.truth == {"r": 0.3} and not net.executable("A")
    assert net.resources == {}
