"""Expression 4.10 is not decided by rounding: activations equal but for it are ties."""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from triune.bn._cst import CstInputs, cst_select
from triune.bn._dynamics import highest_first, select
from triune.bn._extended import select_concurrent

TERMS = 7  # previous, state, goals, −protect, backward, forward, −take


def summed(terms: list[list[float]], orders: list[list[int]]) -> np.ndarray:
    """Each behavior's raw activation: its signed terms added one by one in its own order."""
    out = []
    for row, order in zip(terms, orders, strict=True):
        total = 0.0
        for k in order:
            total += row[k]
        out.append(max(total, 0.0))
    return np.array(out)


term = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False, width=64)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(
    st.lists(term, min_size=TERMS, max_size=TERMS),
    st.lists(st.lists(term, min_size=TERMS, max_size=TERMS), min_size=0, max_size=4),
    st.integers(min_value=0, max_value=2**32 - 1),
)
def test_summing_a_steps_terms_in_other_orders_selects_the_same(
    shared: list[float], others: list[list[float]], seed: int
) -> None:
    """Behaviors 0 and 1 have the same terms in another order: equal sums, in exact arithmetic."""
    draw = random.Random(seed)
    rows = [shared, draw.sample(shared, TERMS), *others]
    firsts = [list(range(TERMS)) for _ in rows]
    seconds = [draw.sample(range(TERMS), TERMS) for _ in rows]
    a, b = summed(rows, firsts), summed(rows, seconds)
    executable = np.ones(len(rows), dtype=bool)
    chosen = [select(x, executable, 0.0, 1.0).selected for x in (a, b)]
    assert chosen[0] == chosen[1]
    if chosen[0] == 1:  # behavior 1 never wins over its equal, declared before it
        assert a[0] < a[1] - 1e-9
    values = [
        select_concurrent(x, np.ones(len(rows)), 0.0, 1.0, [()] * len(rows), []) for x in (a, b)
    ]
    assert values[0].ran == values[1].ran
    none: Any = None  # CST's choice reads only executability (and the state, for the active)
    cst = CstInputs(none, executable, np.zeros(0), executable, executable, frozenset())
    assert cst_select(a, cst, 0.0, 1.0, None, a).ran == cst_select(b, cst, 0.0, 1.0, None, b).ran


def test_two_activations_a_bit_apart_are_a_tie_and_the_first_declared_wins() -> None:
    alpha = 0.0899305555555555
    later = math.nextafter(alpha, 1.0)  # the second is higher in its last bit only
    scaled = np.array([alpha, later, 0.05])
    assert select(scaled, np.ones(3, dtype=bool), 0.0, 1.0).selected == 0
    assert select(scaled[::-1].copy(), np.ones(3, dtype=bool), 0.0, 1.0).selected == 1
    apart = np.array([alpha, alpha + 1e-9, 0.05])  # more than rounding: the higher wins
    assert select(apart, np.ones(3, dtype=bool), 0.0, 1.0).selected == 1


def test_the_order_of_running_puts_ties_in_declaration_order() -> None:
    values = np.array([0.3, 0.5, math.nextafter(0.5, 0.0), 0.5 + 1e-6, 0.1])
    assert highest_first(values, np.ones(5, dtype=bool)) == [3, 1, 2, 0, 4]
    assert highest_first(values, np.array([True, False, True, False, True])) == [2, 0, 4]
