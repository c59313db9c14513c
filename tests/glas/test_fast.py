"""The compiled walk (numba, the extra ``fast``) gives the numpy path's numbers to the last bit."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import triune.glas._fast as fast
from tests.glas.rules import ANY_PROFILE
from triune.glas import Evaluation, Events, WalkProfile, evaluate

pytest.importorskip("numba")


@st.composite
def populations(draw: st.DrawFn) -> tuple[np.ndarray, np.ndarray, np.ndarray, Events, int]:
    n = draw(st.integers(1, 9))
    s_count = draw(st.integers(1, 9))
    p_count = draw(st.integers(1, 6))
    parents = np.zeros((p_count, n), dtype=np.intp)
    stimuli = np.zeros((p_count, n), dtype=np.intp)
    actions = np.zeros((p_count, n), dtype=np.intp)
    for p in range(p_count):
        for k in range(1, n):
            parents[p, k] = draw(st.integers(1, k))
            stimuli[p, k] = draw(st.integers(0, s_count - 1))
            actions[p, k] = draw(st.integers(0, 3))
    rewards = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)  # fractions too
    rows = draw(
        st.lists(st.tuples(st.integers(0, s_count - 1), st.integers(0, 3), rewards), max_size=40)
    )
    return parents, stimuli, actions, Events.from_rows(rows), s_count


@contextmanager
def numpy_path(cache: list[Any]) -> Iterator[None]:
    """Within the block, ``cache`` holds ``None``: what it caches runs on the numpy path."""
    saved = list(cache)
    cache[:] = [None]
    try:
        yield
    finally:
        cache[:] = saved


def both(case: tuple[np.ndarray, np.ndarray, np.ndarray, Events, int], assign: bool,
         profile: WalkProfile) -> tuple[Evaluation, Evaluation]:  # fmt: skip
    parents, stimuli, actions, events, s_count = case
    given_actions = None if assign else actions

    def run() -> Evaluation:
        return evaluate(parents, stimuli, given_actions, events, n_stimuli=s_count,
                        n_actions=4, profile=profile)  # fmt: skip

    compiled = run()
    with numpy_path(fast._KERNEL):
        plain = run()
    return compiled, plain


@settings(max_examples=250, deadline=None)
@given(
    case=populations(),
    assign=st.booleans(),
    profile=ANY_PROFILE,
)
def test_the_compiled_walk_equals_the_numpy_path_bit_for_bit(
    case: tuple[np.ndarray, np.ndarray, np.ndarray, Events, int], assign: bool, profile: WalkProfile
) -> None:
    assert fast.kernel() is not None
    compiled, plain = both(case, assign, profile)
    for field in ("nodes", "actions"):
        assert np.array_equal(getattr(compiled, field), getattr(plain, field)), field
    for field in ("fitness", "reward"):  # the same bits, not only close
        assert getattr(compiled, field).tobytes() == getattr(plain, field).tobytes(), field


def test_the_environment_can_choose_the_numpy_path(monkeypatch: pytest.MonkeyPatch) -> None:
    saved = list(fast._KERNEL)
    monkeypatch.setenv("TRIUNE_GLAS_NUMBA", "0")
    fast._KERNEL.clear()
    try:
        assert fast.kernel() is None
    finally:
        fast._KERNEL[:] = saved
    assert fast.kernel() is not None


@settings(max_examples=150, deadline=None)
@given(case=populations(), profile=ANY_PROFILE)
def test_the_exhaustive_search_s_batches_are_the_same_compiled(
    case: tuple[np.ndarray, np.ndarray, np.ndarray, Events, int], profile: WalkProfile
) -> None:
    from triune.glas._exhaustive import COMPILED_UP_TO, _Structure

    parents, stimuli, _, events, s_count = case
    if parents.shape[1] > COMPILED_UP_TO:
        return
    structure = _Structure(tuple(int(p) for p in parents[0]))
    compiled = structure.evaluate(stimuli, events, s_count, 4, profile)
    with numpy_path(fast._KERNEL):
        plain = structure.evaluate(stimuli, events, s_count, 4, profile)
    assert compiled[0].tobytes() == plain[0].tobytes()  # fitness, the same bits
    assert np.array_equal(compiled[1], plain[1])  # actions


@settings(max_examples=60, deadline=None)
@given(
    case=populations(),
    exact=st.booleans(),
    rounds=st.lists(st.lists(st.integers(0, 5), min_size=1, max_size=300), min_size=1, max_size=4),
)
def test_a_search_s_memo_gives_every_tree_the_numbers_walking_it_gives(
    case: tuple[np.ndarray, np.ndarray, np.ndarray, Events, int],
    exact: bool,
    rounds: list[list[int]],
) -> None:
    from triune.glas import Problem
    from triune.glas._memo import EvaluationMemo

    parents, stimuli, actions, events, s_count = case
    problem = Problem(events, s_count, 4, exact_actions=exact)
    memo = EvaluationMemo(problem, parents.shape[1])
    asked = 0
    for picks in rounds:  # populations that repeat trees, within a call and across calls
        rows = np.asarray(picks) % parents.shape[0]
        fitness, chosen = memo.evaluate(parents[rows], stimuli[rows], actions[rows])
        expected = problem.evaluate(parents[rows], stimuli[rows], actions[rows])
        assert fitness.tobytes() == expected.fitness.tobytes()
        assert np.array_equal(chosen, expected.actions)
        asked += rows.size
    distinct = {  # the genes the fitness depends on: actions only when they are not assigned
        (*parents[r], *stimuli[r], *(() if exact else actions[r]))
        for r in {p % parents.shape[0] for picks in rounds for p in picks}
    }
    assert memo.walked == len(distinct) <= asked


def test_a_memo_makes_room_for_many_trees_and_walks_only_new_ones() -> None:
    from triune.glas import Problem
    from triune.glas._memo import EvaluationMemo

    rng = np.random.default_rng(2)
    n, size = 6, 3000  # more trees than the first table and rows hold
    parents = np.zeros((size, n), dtype=np.intp)
    for k in range(1, n):
        parents[:, k] = rng.integers(1, k + 1, size=size)
    stimuli = rng.integers(0, 9, size=(size, n))
    stimuli[:, 0] = 0
    actions = np.zeros((size, n), dtype=np.intp)
    events = Events.from_rows([(int(s), int(s) % 3, 1.0) for s in rng.integers(0, 9, 50)])
    problem = Problem(events, 9, 3, exact_actions=True)
    memo = EvaluationMemo(problem, n)
    first, _ = memo.evaluate(parents, stimuli, actions)
    walked = memo.walked
    again, _ = memo.evaluate(parents[::-1], stimuli[::-1], actions[::-1])
    assert memo.walked == walked  # nothing new: every tree looked up
    assert again.tobytes() == first[::-1].tobytes()
    assert walked == len({(*p, *s) for p, s in zip(parents, stimuli, strict=True)})


def test_genomes_beyond_an_int64_are_walked_every_time() -> None:
    from triune.glas import Problem
    from triune.glas._memo import EvaluationMemo

    n = 40  # 39! parent choices alone are beyond 2**62
    parents = np.asarray([[0] + [1] * (n - 1)] * 3, dtype=np.intp)
    stimuli = np.zeros((3, n), dtype=np.intp)
    events = Events.from_rows([(1, 1, 1.0)])
    memo = EvaluationMemo(Problem(events, 2, 2, exact_actions=True), n)
    memo.evaluate(parents, stimuli, stimuli)
    memo.evaluate(parents, stimuli, stimuli)
    assert memo.walked == 6


@pytest.mark.parametrize(
    ("n", "swap_rate", "exact"), [(2, 0.3, True), (6, 0.3, True), (5, 0.0, False)]
)
def test_annealing_compiled_moves_as_the_numpy_path_does(
    n: int, swap_rate: float, exact: bool
) -> None:
    from triune.glas import Problem, SimulatedAnnealing

    draw = np.random.default_rng(8)
    stimuli, rewards = draw.integers(0, 7, 80), draw.normal(size=80)
    rows = [(int(s), int(s + 1) % 3, float(r)) for s, r in zip(stimuli, rewards, strict=True)]
    problem = Problem(Events.from_rows(rows), 7, 3, exact_actions=exact)
    annealing = SimulatedAnnealing(iterations=60, chains=16, swap_rate=swap_rate)

    def search() -> tuple[object, ...]:
        result = annealing.optimize(problem, n, np.random.default_rng(5))
        return result.tree.to_json(), result.fitness, result.evaluations, result.history

    compiled = search()
    with numpy_path(fast._ANNEALING):
        plain = search()
    assert fast.annealing_steps() is not None
    assert compiled == plain
