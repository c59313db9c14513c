"""MemoryContainer: members read through a policy, ties stable until the next write."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from triune import MemoryContainer, MemoryObject, Policy
from triune.core import Memory
from triune.errors import ValidationError, WiringError

evaluations = st.lists(st.sampled_from([0.0, 0.25, 0.5, 1.0]), min_size=1, max_size=8)


def container_with(values: list[float], policy: Policy, seed: int = 0) -> MemoryContainer:
    c = MemoryContainer("c", policy, seed=seed)
    for i, v in enumerate(values):
        c.set(f"m{i}", i, evaluation=v)
    return c


@given(values=evaluations, seed=st.integers(0, 2**16))
def test_max_always_returns_a_maximal_member(values: list[float], seed: int) -> None:
    c = container_with(values, Policy.MAX, seed)
    for _ in range(3):
        member = c.pick()
        assert member is not None and member.evaluation == max(values)


@given(values=evaluations, seed=st.integers(0, 2**16))
def test_min_always_returns_a_minimal_member(values: list[float], seed: int) -> None:
    c = container_with(values, Policy.MIN, seed)
    member = c.pick()
    assert member is not None and member.evaluation == min(values)


@given(
    values=evaluations, seed=st.integers(0, 2**16), policy=st.sampled_from([Policy.MAX, Policy.MIN])
)
def test_ties_are_stable_until_the_next_write(
    values: list[float], seed: int, policy: Policy
) -> None:
    c = container_with(values, policy, seed)
    first = c.pick()
    assert all(c.pick() is first for _ in range(5))
    assert c.info == first.info if first is not None else c.info is None


def test_ties_are_drawn_again_after_a_write() -> None:
    c = container_with([1.0] * 6, Policy.MAX, seed=3)
    picks = set()
    for _ in range(40):
        picks.add(c.pick().name)  # type: ignore[union-attr]
        c.set("m0", 0, evaluation=1.0)  # a write that keeps the tie
    assert len(picks) > 1


def test_the_same_seed_breaks_ties_the_same_way() -> None:
    def sequence(seed: int) -> list[str]:
        c = container_with([0.5] * 5, Policy.MAX, seed)
        out = []
        for _ in range(20):
            out.append(c.pick().name)  # type: ignore[union-attr]
            c.set("m1", 1, evaluation=0.5)
        return out

    assert sequence(7) == sequence(7)
    assert sequence(7) != sequence(8)


def test_random_flat_draws_at_every_read_and_covers_every_member() -> None:
    c = container_with([0.0, 0.0, 5.0], Policy.RANDOM_FLAT, seed=0)
    assert {c.info for _ in range(200)} == {0, 1, 2}


def test_random_proportional_follows_the_evaluations() -> None:
    c = container_with([1.0, 3.0], Policy.RANDOM_PROPORTIONAL, seed=0)
    share = np.mean([c.info for _ in range(4000)])
    assert share == pytest.approx(0.75, abs=0.03)


def test_iterate_cycles_through_the_members_in_order() -> None:
    c = container_with([0.9, 0.1, 0.5], Policy.ITERATE)
    assert [c.info for _ in range(7)] == [0, 1, 2, 0, 1, 2, 0]


def test_evaluation_is_that_of_the_member_last_read() -> None:
    c = container_with([0.9, 0.1, 0.5], Policy.ITERATE)
    assert c.info == 0 and c.evaluation == 0.9
    assert c.evaluation == 0.9  # reading the evaluation does not move the iteration
    assert c.info == 1 and c.evaluation == 0.1


def test_an_empty_container_reads_none() -> None:
    c = MemoryContainer("c")
    assert (c.pick(), c.info, c.evaluation, c.version) == (None, None, 0.0, 0)


def test_set_creates_a_member_then_writes_it() -> None:
    c = MemoryContainer("plan")
    created = c.set("explore", "walk", evaluation=0.2)
    again = c.set("explore", "run", evaluation=0.4)
    assert created is again and isinstance(created, MemoryObject)
    assert (again.info, again.evaluation, again.version) == ("run", 0.4, 1)
    assert [m.name for m in c.members] == ["explore"]


def test_version_counts_member_writes_and_membership_changes() -> None:
    c = MemoryContainer("c")
    seen: list[int] = []
    c.add_observer(lambda m: seen.append(m.version))
    member = MemoryObject("a")
    c.add(member)  # 1
    member.set(1)  # 2
    c.set("b", 2)  # 3 (created)
    c.set("b", 3)  # 4
    c.remove("a")  # 5
    member.set(9)  # no longer a member: not counted
    assert c.version == 5
    assert seen == [1, 2, 3, 4, 5]


def test_membership_errors_name_the_container_and_member() -> None:
    c = MemoryContainer("plan")
    c.set("eat", 1)
    with pytest.raises(WiringError, match="'plan' already has a member 'eat'"):
        c.add(MemoryObject("eat"))
    with pytest.raises(WiringError, match="'plan' has no member 'sleep'; members: eat"):
        c.remove("sleep")
    with pytest.raises(ValidationError, match="cannot contain itself"):
        c.add(c)


def test_a_nested_container_cannot_be_written_through_set() -> None:
    outer = MemoryContainer("outer")
    outer.add(MemoryContainer("inner"))
    with pytest.raises(WiringError, match="member 'inner' is a container"):
        outer.set("inner", 1)


def test_a_container_is_a_memory() -> None:
    c: Memory = MemoryContainer("c", "min")
    assert c.kind == "container" and c.name == "c"
