"""The indexed engine equals the straightforward implementation; invariants hold."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.bn.reference import ReferenceNetwork
from triune.bn import (
    MAES,
    SPBN,
    THETA_DECAY,
    Behavior,
    BehaviorNetwork,
    Goals,
    Parameters,
    step_terms,
)

PROPS = [f"p{i}" for i in range(7)]


@st.composite
def behaviors(draw: st.DrawFn) -> list[Behavior]:
    n = draw(st.integers(1, 6))
    out = []
    for i in range(n):
        pool = draw(st.permutations(PROPS))
        sizes = draw(st.lists(st.integers(0, 2), min_size=4, max_size=4))
        c = pool[: sizes[0]]
        s = pool[sizes[0] : sizes[0] + sizes[1]]
        a = draw(st.lists(st.sampled_from(PROPS), max_size=3, unique=True))
        d = [
            p for p in draw(st.lists(st.sampled_from(PROPS), max_size=2, unique=True)) if p not in a
        ]
        out.append(Behavior(f"b{i}", c, s, a, d))
    return out


@dataclass
class World:
    timeline: list[set[str]]
    permanent: set[str]
    once_only: set[str]
    protected: set[str]


subsets = st.sets(st.sampled_from(PROPS))
worlds = st.builds(World, st.lists(subsets, min_size=1, max_size=6), subsets, subsets, subsets)
parameters = st.builds(
    Parameters,
    phi=st.sampled_from([0.0, 0.1, 0.5]),
    gamma=st.sampled_from([0.01, 0.2]),
    delta=st.sampled_from([0.0, 0.02, 0.3]),
    pi=st.sampled_from([0.05, 0.5, 5.0]),
    theta=st.sampled_from([0.0, 0.05, 1.0]),
    mode=st.sampled_from([SPBN, MAES]),
)


def near_tie(values: list[float], threshold: float) -> bool:
    """Whether a selection could flip on rounding: two candidates, or one and θ, within 1e-9."""
    close = [v for v in values if abs(v - threshold) < 1e-9]
    ordered = sorted(values, reverse=True)
    return bool(close) or any(a - b < 1e-9 for a, b in itertools.pairwise(ordered))


@settings(max_examples=300, deadline=None)
@given(bs=behaviors(), world=worlds, params=parameters)
def test_the_engine_equals_the_reference_step_after_step(
    bs: list[Behavior], world: World, params: Parameters
) -> None:
    engine = BehaviorNetwork(
        bs, params, goals=Goals(world.permanent, world.once_only, world.protected)
    )
    reference = ReferenceNetwork(bs, params)
    for state in world.timeline * 3:
        engine.set_state(state)
        theta_now = engine.theta_now
        ours = engine.step()
        theirs = reference.step(state, world.permanent, world.once_only, world.protected)
        for name, value in theirs.raw.items():
            assert ours.terms.raw[ours.names.index(name)] == pytest.approx(
                value, rel=1e-9, abs=1e-12
            )
        if ours.selected != theirs.selected:
            candidates = [
                v
                for v, e in zip(ours.terms.scaled.tolist(), ours.terms.executable, strict=True)
                if e
            ]
            assert near_tie(candidates, theta_now)
            return
        assert ours.activations() == pytest.approx(theirs.activation, rel=1e-9, abs=1e-12)
        assert ours.theta == pytest.approx(theirs.theta, rel=1e-12)


@settings(max_examples=200, deadline=None)
@given(bs=behaviors(), world=worlds, params=parameters)
def test_invariants(bs: list[Behavior], world: World, params: Parameters) -> None:
    net = BehaviorNetwork(
        bs, params, goals=Goals(world.permanent, world.once_only, world.protected)
    )
    for state in world.timeline * 3:
        net.set_state(state)
        theta_now = net.theta_now
        result = net.step()
        assert (result.activation >= 0).all()
        assert result.terms.scaled.sum() <= len(bs) * params.pi * (1 + 1e-12)
        if result.selected is None:
            assert result.theta == pytest.approx(theta_now * THETA_DECAY)
            assert not any(
                e and v >= theta_now
                for v, e in zip(result.terms.scaled, result.terms.executable, strict=True)
            )
        else:
            assert result.theta == params.theta
            assert result.activation_of(result.selected) == 0.0
            assert net.executable(result.selected)
            assert result.selected_activation is not None
            assert result.selected_activation >= theta_now
        assert not (result.goals & set(state) & (world.once_only - world.permanent))


@settings(max_examples=150, deadline=None)
@given(bs=behaviors(), world=worlds, params=parameters, holds=st.integers(1, 3))
def test_a_state_that_holds_gives_the_terms_computed_anew(
    bs: list[Behavior], world: World, params: Parameters, holds: int
) -> None:
    """What a step keeps from a state while it holds changes no number, to the last bit."""
    network = BehaviorNetwork(
        bs, params, goals=Goals(world.permanent, world.once_only, world.protected)
    )
    for state in world.timeline:
        network.set_state(state)
        for _ in range(holds):
            network.set_state(set(state))  # the same state again: what was kept holds
            links = network.links
            alpha = np.array([network.activation(n) for n in links.names])
            ours = network.step()
            s = np.array([p in state for p in links.propositions], dtype=bool)
            g = np.array([p in ours.goals for p in links.propositions], dtype=bool)
            r = np.array(
                [p in world.protected and p in state for p in links.propositions], dtype=bool
            )
            anew = step_terms(links, alpha, s, g, r)
            assert ours.terms.raw.tobytes() == anew.raw.tobytes()
            assert ours.terms.executable.tolist() == anew.executable.tolist()
