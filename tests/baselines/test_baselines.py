"""The criterion, the baselines, and GLAS in the same harness."""

from __future__ import annotations

import pytest

from triune.baselines import Criterion, TabularQ, learners, run_glas, run_qlearning
from triune.errors import ValidationError


def test_the_criterion_needs_two_clean_consecutive_epochs() -> None:
    c = Criterion(loops_per_epoch=2)
    for loop, correct in [(0, False), (1, True), (2, True), (3, True), (4, True), (5, True)]:
        c.record(loop, correct)
    before = c.reached_at  # epochs 1 and 2 are clean, but epoch 2 is not over yet
    c.record(6, True)  # a stimulus of epoch 3: epoch 2 is complete
    after = c.reached_at
    assert before is None and after == 6 and c.reached
    assert c.curve() == [0.5, 0.0, 0.0]


def test_an_error_restarts_the_count() -> None:
    c = Criterion(loops_per_epoch=1)
    for loop, correct in enumerate([True, False, True, False, True, True, True]):
        c.record(loop, correct)
    assert c.reached_at == 6  # epochs 4 and 5 are the first clean pair; seen complete at loop 6


def test_q_learning_has_no_memory_and_fails() -> None:
    result = run_qlearning(0, 300)
    assert not result.reached and result.loops_to_criterion is None and result.loops_run == 301
    assert min(result.curve) > 0.02


def test_glas_reaches_the_criterion_in_the_same_harness() -> None:
    result = run_glas(0, 400)
    assert (
        result.reached
        and result.loops_to_criterion is not None
        and result.loops_to_criterion <= 400
    )
    assert result.curve[-1] == 0.0


def test_q_learning_settings_are_checked() -> None:
    with pytest.raises(ValidationError, match="epsilon must be in"):
        TabularQ(9, 3, 0, epsilon=2.0)
    q = TabularQ(2, 2, 0, alpha=0.5, epsilon=0.0)
    q.learn(0, 1, 1.0, 1)
    assert q.q[0].tolist() == [0.0, 0.5] and q.greedy(0) == 1 and q.act(0) == 1


def test_the_lstm_learns_with_supervision() -> None:
    pytest.importorskip("torch")
    from triune.baselines import run_lstm

    result = run_lstm(0, 1000)
    assert result.reached and result.loops_to_criterion == 750
    assert set(learners()) == {"GLAS", "Q-learning", "LSTM (supervised)"}


def test_without_torch_the_lstm_is_left_out() -> None:
    assert set(learners(with_torch=False)) == {"GLAS", "Q-learning"}
