"""The criterion, the baselines, and GLAS in the same harness."""

from __future__ import annotations

import pytest

from triune.baselines import (
    Criterion,
    StreakCriterion,
    TabularQ,
    learners,
    run_glas,
    run_qlearning,
)
from triune.errors import ValidationError
from triune.glas import RESETTING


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


def test_the_strong_criterion_needs_a_streak_judged_stimulus_by_stimulus() -> None:
    c = StreakCriterion(loops_per_epoch=2, streak=3)
    answers = [(0, True), (0, True), (0, False), (1, True), (1, True), (2, True), (2, True)]
    met_at = []
    for loop, correct in answers:
        c.record(loop, correct)
        met_at.append(c.reached_at)
    # the error resets the run; the third correct answer after it (in outer loop 2) meets it
    assert met_at == [None, None, None, None, None, 3, 3] and c.run == 4
    assert c.curve() == [0.2]  # epoch 0 (loops 0 and 1): one error in five stimuli


def test_glas_under_the_strong_criterion_runs_longer_than_under_the_standard() -> None:
    standard, strong = run_glas(0, 400), run_glas(0, 400, "strong")
    assert standard.loops_to_criterion == 150
    # seed 0's last error is in its fourth epoch (loops 75-99): two clean epochs end at 150,
    # 1,000 answers in a row a hundred loops later
    assert strong.reached and strong.loops_to_criterion == 250
    assert strong.curve[3] > 0 and strong.curve[4:] == [0.0] * 5
    with pytest.raises(ValidationError, match="criterion must be 'standard' or 'strong'"):
        run_glas(0, 10, "weak")  # type: ignore[arg-type]


def test_glas_with_the_resetting_walk_makes_no_error_after_its_first_epoch() -> None:
    standard = run_glas(0, 400, profile=RESETTING)
    strong = run_glas(0, 400, "strong", profile=RESETTING)
    # every error of seed 0 falls in epoch 0 (loops 0-24): epochs 1 and 2 are clean, so the
    # standard criterion is met at 75 (150 with the published walk), and 1,000 answers in a
    # row end in loop 189 (250)
    assert standard.curve[0] > 0 and standard.curve[1:] == [0.0, 0.0]
    assert standard.loops_to_criterion == 75
    assert strong.curve[0] > 0 and strong.curve[1:] == [0.0] * 6
    assert strong.loops_to_criterion == 189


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


def test_a_step_of_the_lstm_is_its_forward_to_the_bit() -> None:
    torch = pytest.importorskip("torch")
    from triune.baselines.lstm import lstm_step, seeded_network

    lstm, _head, codes, _adam = seeded_network(9, 2, 32, 0.01, torch.Generator().manual_seed(3))
    ours, theirs = None, None
    with torch.inference_mode():
        for stimulus in [1, 4, 4, 8, 0, 2, 7]:
            one_hot = codes[stimulus : stimulus + 1]
            out, ours = lstm_step(lstm, one_hot, ours)
            expected, theirs = lstm(one_hot, theirs)
            assert torch.equal(out, expected)
            assert torch.equal(ours[0], theirs[0]) and torch.equal(ours[1], theirs[1])


def test_the_lstm_answers_a_loop_in_one_pass_as_it_would_stimulus_by_stimulus() -> None:
    torch = pytest.importorskip("torch")
    import random

    from triune.baselines.lstm import SupervisedLSTM

    draw = random.Random(4)
    stepwise, in_one_pass = SupervisedLSTM(9, 3, 5), SupervisedLSTM(9, 3, 5)
    answers = []
    for _ in range(40):  # loops of 2 to 12 stimuli, trained on after each
        stimuli = [draw.randrange(9) for _ in range(draw.randrange(2, 13))]
        stepwise.begin_loop()
        in_one_pass.begin_loop()
        expected = [stepwise.act(s) for s in stimuli]
        for s in stimuli:
            stepwise.observe(s, s % 3)
            in_one_pass.observe(s, s % 3)
        stepwise.end_loop()
        answers.append(in_one_pass.end_loop())
        assert answers[-1] == expected
    assert len({a for loop in answers for a in loop}) == 3  # it answered with every action
    for ours, theirs in zip(in_one_pass.lstm.parameters(), stepwise.lstm.parameters(), strict=True):
        assert torch.equal(ours, theirs)  # the same training, to the bit
