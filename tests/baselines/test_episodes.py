"""Learners on episodic tasks scored by their own rewards (popgym's easy memory tasks)."""

from __future__ import annotations

import pytest

from triune.baselines import SCORED, run_episodes
from triune.errors import ValidationError

pytest.importorskip("popgym")

REPEAT_FIRST = "popgym-RepeatFirstEasy-v0"


def test_the_random_policy_is_the_floor_and_every_run_is_seeded() -> None:
    result = run_episodes("random", REPEAT_FIRST, 0, 30)
    assert (
        len(result.returns) == 30
        and result.returns == run_episodes("random", REPEAT_FIRST, 0, 30).returns
    )
    # one suit in four is right by chance: a return of 1/4 - 3/4 = -0.5 on average
    assert result.score == pytest.approx(-0.5, abs=0.15)
    assert all(-1.0 <= r <= 1.0 for r in result.returns)


def test_glas_learns_repeat_first_from_the_reward() -> None:
    glas = run_episodes("GLAS", REPEAT_FIRST, 0, 40)
    floor = run_episodes("random", REPEAT_FIRST, 0, 40)
    # the episode's first card has codes of its own, so a tree can hold it and repeat it
    assert glas.score > floor.score + 0.5 and glas.nodes is not None and glas.nodes >= 5
    assert glas.returns == run_episodes("GLAS", REPEAT_FIRST, 0, 40).returns


def test_glas_plays_with_the_walk_it_is_named_for() -> None:
    task = "popgym-RepeatPreviousEasy-v0"
    published = run_episodes("GLAS", task, 0, 70)
    resetting = run_episodes("GLAS, resetting walk", task, 0, 70)
    # the same returns for 50 episodes; by episode 70 the walks part, the resetting one lower
    # (-0.471 against -0.396: RepeatPrevious wants a card kept across the next ones)
    assert published.returns[:50] == resetting.returns[:50]
    assert resetting.score < published.score and resetting.learner == "GLAS, resetting walk"


def test_the_lstm_from_reward_is_seeded() -> None:
    pytest.importorskip("torch")
    first = run_episodes("LSTM (reward)", REPEAT_FIRST, 3, 5)
    assert first.returns == run_episodes("LSTM (reward)", REPEAT_FIRST, 3, 5).returns
    assert len(first.returns) == 5 and SCORED == 10 and first.to_json()["score"] == first.score


def test_bad_requests_are_named() -> None:
    with pytest.raises(ValidationError, match="episodes must be >= 1, got 0"):
        run_episodes("random", REPEAT_FIRST, 0, 0)
    with pytest.raises(ValidationError, match="learner must be one of GLAS"):
        run_episodes("nobody", REPEAT_FIRST, 0, 1)  # type: ignore[arg-type]
