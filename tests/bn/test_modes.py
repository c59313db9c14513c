"""Every registered network mode keeps the one shape; a mode defined here joins with one line.

The conformance suite runs over every registered mode (the shipped ones, and ``EAGER``, a toy
mode this file defines and registers for its tests): the engine and the codelet binding give
the same steps to the last bit, a behavior's terms one by one are the engine's, a state and a
selection survive their memories, every link's contribution adds up to its term, and a file
of the mode runs as the network it was saved from.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.bn.test_equivalence import PROPS, behaviors
from triune import Mind
from triune.bn import (
    EXTENDED,
    MAES,
    SPBN,
    Behavior,
    BehaviorNetwork,
    Goals,
    NetworkBinding,
    NetworkMode,
    Parameters,
    Scenario,
    Selection,
    SpbnMode,
    explain,
    load_network,
    modes,
    network_mode,
    register_mode,
    save_network,
    select,
    unregister_mode,
)
from triune.errors import FileFormatError, ValidationError


class EagerMode(SpbnMode):
    """The spBN's terms, but the strongest executable behavior runs at every step, whatever θ."""

    name: ClassVar[str] = "eager"

    def select(
        self,
        scaled: Any,
        inputs: Any,
        theta_now: float,
        theta: float,
        uses: Any,
        amounts: Sequence[int],
        carry: Any = None,
        raw: Any = None,
    ) -> Selection:
        return select(scaled, inputs.fixed.executable, 0.0, theta)

    def describe(self) -> str:
        return "eager"


EAGER = EagerMode()


@pytest.fixture
def eager() -> Iterator[NetworkMode]:
    register_mode(EAGER)
    yield EAGER
    unregister_mode(EAGER.name)


@pytest.fixture(params=[*modes(), EAGER.name])
def mode(request: pytest.FixtureRequest) -> Iterator[NetworkMode]:
    """Each registered mode, and the toy mode (registered for the test)."""
    if request.param == EAGER.name:
        register_mode(EAGER)
    yield network_mode(request.param)
    if request.param == EAGER.name:
        unregister_mode(EAGER.name)


def states(mode: NetworkMode) -> st.SearchStrategy[list[dict[str, float]]]:
    """A few world states the mode reads: truth values where it reads them, else true or not."""
    degrees = [0.25, 0.5, 1.0] if mode.syntax.truth_values else [1.0]
    state = st.dictionaries(st.sampled_from(PROPS), st.sampled_from(degrees), max_size=5)
    return st.lists(state, min_size=1, max_size=4)


def network(mode: NetworkMode, bs: list[Behavior], goals: Goals) -> BehaviorNetwork:
    return BehaviorNetwork(bs, Parameters(gamma=0.2, theta=0.05, mode=mode), goals=goals)


def goal_sets() -> st.SearchStrategy[Goals]:
    names = st.sets(st.sampled_from(PROPS), max_size=3)
    return st.builds(Goals, names, names, names)


SUITE = settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


@SUITE
@given(data=st.data(), bs=behaviors(), goals=goal_sets())
def test_the_engine_and_the_binding_step_alike(
    mode: NetworkMode, data: st.DataObject, bs: list[Behavior], goals: Goals
) -> None:
    engine = network(mode, bs, goals.copy())
    mind = Mind(seed=0)
    binding = NetworkBinding(mind, network(mode, bs, goals.copy()))
    assert binding.mode is engine.mode is mode
    for state in data.draw(states(mode)) * 3:
        engine.set_state(state)
        binding.set_state(state)
        expected = engine.step()
        mind.step()
        assert binding.activation.info == expected.activations()  # the same bits
        assert mode.ran(binding.selected.info) == list(expected.ran)
        assert binding.theta.info == expected.theta
    assert binding.goals.info.achieved == engine.goals.achieved
    assert mind.errors == ()


@SUITE
@given(data=st.data(), bs=behaviors(), goals=goal_sets())
def test_a_behavior_s_terms_one_by_one_are_the_engine_s_and_its_contributions_add_up(
    mode: NetworkMode, data: st.DataObject, bs: list[Behavior], goals: Goals
) -> None:
    net = network(mode, bs, goals)
    net.set_state(data.draw(states(mode))[0])
    for i, name in enumerate(net.names):
        net.set_activation(name, 0.1 * (i + 1))
    links = net.links
    alpha = np.asarray([net.activation(n) for n in links.names])
    inputs = net.step_inputs()
    terms = mode.terms(links, alpha, inputs)
    result = net.step()
    for y, name in enumerate(links.names):
        one_by_one = mode.behavior_terms(links, y, alpha, inputs)
        vector = (terms.state, terms.goals, terms.protect, terms.backward, terms.forward)
        assert one_by_one[:5] == tuple(float(v[y]) for v in vector)
        assert one_by_one[5] == float(terms.take[y])
        explanation = explain(net, result, name)
        for term, value in explanation.terms.items():
            shares = [c.amount for c in explanation.contributions if c.term == term]
            signed = -value if term in ("protect", "take") else value
            assert sum(shares) == pytest.approx(signed, abs=1e-12), (name, term)


@SUITE
@given(data=st.data(), bs=behaviors())
def test_a_state_and_a_selection_survive_their_memories(
    mode: NetworkMode, data: st.DataObject, bs: list[Behavior]
) -> None:
    state = data.draw(states(mode))[0]
    truth = mode.truth_values(state)
    assert mode.truth_of(mode.state_value(state)) == {p: v for p, v in truth.items() if v > 0}
    names = tuple(b.name for b in bs)
    ran = data.draw(st.lists(st.sampled_from(range(len(names))), max_size=1, unique=True))
    selection = Selection(np.zeros(len(names)), ran[0] if ran else None, None, 0, 0, tuple(ran))
    assert mode.ran(mode.selected_value(names, selection)) == [names[x] for x in ran]


def test_a_file_of_the_mode_runs_as_the_network_it_was_saved_from(
    mode: NetworkMode, tmp_path: Path
) -> None:
    bs = [
        Behavior("EAT", ["foundFood"], ["hungry"], ["not_hungry"], ["hungry"]),
        Behavior("FORAGE", ["hungry"], [], ["foundFood"], ["exploring"]),
    ]
    net = network(mode, bs, Goals(permanent=["not_hungry", "exploring"]))
    net.set_state(["hungry"])
    path = tmp_path / "net.yaml"
    save_network(Scenario(net), path)
    loaded = load_network(path).network
    assert loaded.mode is mode
    assert [r.to_json() for r in loaded.run(8)] == [r.to_json() for r in net.run(8)]


def test_a_mode_defined_outside_the_package_steps_after_one_registration(
    eager: NetworkMode, tmp_path: Path
) -> None:
    bs = [Behavior("EAT", ["foundFood"], [], ["not_hungry"], ["hungry"])]
    thesis = BehaviorNetwork(bs, Parameters(), state=["foundFood"])
    hasty = BehaviorNetwork(bs, Parameters(mode=eager), state=["foundFood"])
    assert thesis.step().selected is None  # θ = 1 is far above a first step's activation
    first = hasty.step()
    assert first.selected == "EAT" and first.theta_before == 0.0
    assert "eager" in hasty.parameters.describe()
    path = tmp_path / "eager.yaml"
    path.write_text("mode: eager\nbehaviors: [{name: EAT, preconditions: [foundFood]}]\n")
    assert load_network(path).network.mode is eager


def test_a_name_is_read_once_and_unknown_names_list_the_modes() -> None:
    assert list(modes()) == ["spbn", "maes", "extended", "cst", "dorer"]
    with pytest.raises(
        ValidationError, match="must be one of spbn, maes, extended, cst, dorer, got 'fuzzy'"
    ):
        network_mode("fuzzy")
    with pytest.raises(ValidationError, match=r"mode must be a NetworkMode .*got 'extended'"):
        Parameters(mode="extended")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="a mode named 'spbn' is registered already"):
        register_mode(SpbnMode())


def test_soft_false_reads_as_maes_with_a_warning(tmp_path: Path) -> None:
    with pytest.warns(DeprecationWarning, match="give mode 'maes' instead"):
        assert Parameters(soft=False).mode is MAES
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert Parameters(soft=True).mode is SPBN and Parameters(soft=True).soft is None
    with pytest.raises(ValidationError, match="cannot be given with mode 'extended'"):
        Parameters(soft=False, mode=EXTENDED)
    path = tmp_path / "maes.yaml"
    path.write_text(
        "parameters: {soft: false}\nbehaviors: [{name: EAT, soft_preconditions: [h]}]\n"
    )
    with pytest.warns(FutureWarning, match=f"{path}: parameters: field 'soft': false is Maes'"):
        net = load_network(path).network
    assert net.mode is MAES and net.links.pre_p.size == 0  # h makes no link
    path.write_text("mode: extended\nparameters: {soft: false}\nbehaviors: []\n")
    with pytest.raises(FileFormatError, match="field 'soft': false is Maes' network"):
        load_network(path)
