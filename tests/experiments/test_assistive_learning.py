"""The assistive-learning experiment's figures of merit, on runs made by hand."""

from __future__ import annotations

import numpy as np

from triune.experiments.assistive_learning import (
    CHANGE_DAY,
    _adaptation,
    _seeds_not_ahead,
    _table,
)

WANTS = 8


def runs_of(accepted: list[list[int]]) -> np.ndarray:
    """Seeds × days × (accepted, interactions), with 10 interactions a day."""
    array = np.asarray(accepted, dtype=np.float64)
    return np.stack([array, np.full_like(array, 10.0)], axis=2)


def test_adaptation_counts_the_days_until_three_days_are_back_at_nine_tenths() -> None:
    days = 24
    # 8 of 8 before the change; from day 16: 0, 0, 4, 8, 8, ... for learning
    learning = [8] * (CHANGE_DAY - 1) + [0, 0, 4] + [8] * (days - CHANGE_DAY - 2)
    markov = [8] * (CHANGE_DAY - 1) + [0] * (days - CHANGE_DAY + 1)
    runs = {"routine-change": {"learning": runs_of([learning]), "markov1": runs_of([markov])}}
    # days 16-18 average 4/3, 17-19 (0 + 4 + 8) / 3 = 4, 18-20 (4 + 8 + 8) / 3 = 6.67 < 7.2,
    # 19-21: 8 >= 0.9 · 8: back on day 21, the 6th day counting the day of the change
    assert _adaptation(runs, WANTS, days) == {"learning": 6, "markov1": None}
    assert _adaptation(runs, WANTS, CHANGE_DAY) == {}  # too short to say


def test_the_table_and_the_seeds_where_learning_is_not_ahead() -> None:
    days = 7
    runs = {
        "two-history": {
            "learning": runs_of([[8] * days, [4] * days]),
            "markov1": runs_of([[6] * days, [4] * days]),
        }
    }
    table = _table(runs, WANTS)
    assert table["two-history"]["learning"]["accept_rate"] == (8 + 4) / 2 / 8
    assert table["two-history"]["markov1"]["interactions_per_want_last_7_days"] == 10 / 8
    assert _seeds_not_ahead(runs) == {"two-history": 1}  # level on the second seed
