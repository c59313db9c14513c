"""A learner's advice: goal energy for the behaviors that add what it advises."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from triune import Mind
from triune.bn import (
    EXTENDED,
    Behavior,
    BehaviorNetwork,
    Goals,
    NetworkBinding,
    Parameters,
    explain,
)
from triune.errors import ValidationError

from .test_equivalence import PROPS, World, behaviors, worlds


def pair() -> BehaviorNetwork:
    return BehaviorNetwork(
        [Behavior("A", add=["g"]), Behavior("B", add=["h", "i"])],
        Parameters(gamma=0.2),
        goals=Goals(permanent=["g"]),
    )


def test_advice_is_goal_energy_of_its_weight() -> None:
    net = pair()
    net.advise({"h": 0.5, "g": 1.0})
    result = net.step()
    # A adds the goal g, advised 1 besides: γ · (1 + 1); B adds h advised 0.5, one of its
    # two adds: γ / 1 / 2 · 0.5
    assert result.terms.goals.tolist() == pytest.approx([0.4, 0.05])
    assert result.to_json()["advice"] == {"g": 1.0, "h": 0.5}
    b = explain(net, result, "B")
    (only,) = b.contributions
    assert (only.proposition, only.note) == ("h", "(advice 0.5)")
    assert only.amount == pytest.approx(0.05)
    a = explain(net, result, "A")
    assert a.contributions[0].note == "(goal, and advice 1)"
    net.advise({})
    assert net.step().terms.goals.tolist() == pytest.approx([0.2, 0.0])


def test_an_extended_network_weighs_advice_as_its_goals() -> None:
    net = BehaviorNetwork(
        [Behavior("EAT", add={"fed": 0.8})],
        Parameters(gamma=0.5, mode=EXTENDED),
        state={"fed": 0.25},
    )
    net.advise({"fed": 2.0})
    # γ · advice 2 · expectation 0.8 · (1 − 0.25)
    assert float(net.step().terms.goals[0]) == pytest.approx(0.5 * 2 * 0.8 * 0.75)


def test_bad_advice_is_refused_by_name() -> None:
    with pytest.raises(ValidationError, match="the advice for 'h' must be a finite number"):
        pair().advise({"h": float("nan")})
    with pytest.raises(ValidationError, match="advice names propositions"):
        pair().advise({"": 1.0})


@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    bs=behaviors(),
    world=worlds,
    advice=st.dictionaries(st.sampled_from(PROPS), st.sampled_from([0.0, 0.5, 2.0])),
)
def test_in_a_mind_advice_steps_exactly_as_the_engine(
    bs: list[Behavior], world: World, advice: dict[str, float]
) -> None:
    def build() -> BehaviorNetwork:
        return BehaviorNetwork(bs, Parameters(gamma=0.2), goals=Goals(world.permanent))

    engine, mind = build(), Mind(seed=0)
    binding = NetworkBinding(mind, build())
    engine.advise(advice)
    binding.advise(advice)
    for state in world.timeline * 2:
        engine.set_state(state)
        binding.set_state(state)
        expected = engine.step()
        mind.step()
        assert binding.activation.info == expected.activations()  # exactly
        assert binding.selected.info == expected.selected
