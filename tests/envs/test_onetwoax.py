"""The 1-2-AX environment."""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from triune.envs import ENV_ID, OneTwoAXEnv, correct_action, reward
from triune.envs._onetwoax_rules import ONE, TWO, A, B, C, StandardStream, X, Y, Z
from triune.errors import ValidationError
from triune.glas import load_events

TABLE_5_3 = Path(__file__).resolve().parents[2] / "src" / "triune" / "data" / "table-5.3-events.csv"


@pytest.mark.parametrize("generator", ["thesis", "standard"])
def test_check_env_passes(generator: str) -> None:
    env = gym.make(ENV_ID, generator=generator)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    assert env.observation_space.n == (7 if generator == "thesis" else 9)  # type: ignore[attr-defined]


def test_the_rewards_of_table_5_3_are_replayed_row_by_row() -> None:
    events = load_events(TABLE_5_3)
    env = OneTwoAXEnv()
    obs, _ = env.reset(options={"stimuli": events.stimuli.tolist()})
    for i, (s, a, r) in enumerate(events.rows()):
        assert obs == s
        obs, value, terminated, truncated, info = env.step(a)
        assert value == r, f"row {i}"
        assert info["stimulus"] == s
    assert terminated and not truncated


def test_the_rules() -> None:
    assert correct_action(X, A, ONE) == 2 and correct_action(X, A, TWO) == 1
    assert correct_action(Y, B, TWO) == 2 and correct_action(Y, A, TWO) == 1
    assert correct_action(X, C, ONE) == 1 and correct_action(Z, A, ONE) == 1
    assert reward(X, 2, 2) == 10 and reward(X, 1, 2) == -10 and reward(Y, 2, 1) == -10
    assert reward(Y, 1, 1) == 1 and reward(A, 0, 1) == -1 and reward(ONE, 2, 1) == -1


def test_info_and_episode_ends() -> None:
    env = OneTwoAXEnv(episode_length=30)
    obs, info = env.reset(seed=3)
    assert info == {"outer_loop": 0, "epoch": 0} and 1 <= obs <= 6
    steps = 0
    while True:
        obs, _, terminated, truncated, info = env.step(1)
        steps += 1
        assert set(info) == {"stimulus", "correct_action", "target", "outer_loop", "epoch"}
        assert info["target"] == (info["correct_action"] == 2)
        if terminated or truncated:
            break
    assert (steps, truncated, terminated) == (30, True, False)
    standard = OneTwoAXEnv("standard", outer_loops=5, epochs=2)
    standard.reset(seed=0)
    loops = set()
    while True:
        _, _, terminated, truncated, info = standard.step(1)
        loops.add((info["epoch"], info["outer_loop"]))
        if terminated:
            break
    assert max(loop for _, loop in loops) == 9 and {e for e, _ in loops} == {0, 1}


def test_the_same_seed_gives_the_same_stream() -> None:
    def stream(seed: int) -> list[int]:
        env = OneTwoAXEnv("standard")
        obs, _ = env.reset(seed=seed)
        out = [int(obs)]
        for _ in range(40):
            obs, *_ = env.step(1)
            out.append(int(obs))
        return out

    assert stream(7) == stream(7) and stream(7) != stream(8)


def test_the_standard_generator_statistics_over_10000_outer_loops() -> None:
    """Digits 1 and 2 each 0.5; 1-4 pairs (mean 2.5); a pair is a target with probability
    0.5 · 0.5 (a target-like pair matching the digit) + 0.5 · 1/9 (a random AX or BY that
    matches the digit) = 0.3056."""
    stream = iter(StandardStream(np.random.default_rng(0)))
    loops: dict[int, list[int]] = {}
    digits, pairs, targets = [], 0, 0
    first = next(stream)
    current = [first]
    for item in stream:
        if item.outer_loop >= 10_000:
            break
        current.append(item)
    for item in current:
        loops.setdefault(item.outer_loop, []).append(item.code)
        if item.code in (ONE, TWO):
            digits.append(item.code)
        elif item.code in (X, Y, Z):
            pairs += 1
            targets += item.correct == 2
    assert len(loops) == 10_000
    assert np.mean([d == ONE for d in digits]) == pytest.approx(0.5, abs=0.015)
    assert pairs / 10_000 == pytest.approx(2.5, abs=0.04)
    assert targets / pairs == pytest.approx(0.5 * 0.5 + 0.5 / 9, abs=0.01)
    lengths = {(len(codes) - 1) // 2 for codes in loops.values()}
    assert lengths == {1, 2, 3, 4}


def test_bad_use_is_named() -> None:
    with pytest.raises(ValidationError, match="unknown generator 'pbwm'"):
        OneTwoAXEnv("pbwm")
    env = OneTwoAXEnv()
    with pytest.raises(ValidationError, match="call reset"):
        env.step(1)
    env.reset(seed=0)
    with pytest.raises(ValidationError, match="action must be 0"):
        env.step(5)
    with pytest.raises(ValidationError, match=r"replayed stimuli must be codes 0\.\.6"):
        env.reset(options={"stimuli": [B, 8]})


def test_ansi_rendering() -> None:
    env = OneTwoAXEnv(render_mode="ansi")
    env.reset(options={"stimuli": [ONE, A, X]})
    env.step(1)
    env.step(1)
    env.step(1)
    assert env.render() == "stimulus X -> L (correct R), reward -10"


def test_a_saved_state_continues_the_episode_exactly() -> None:
    for generator in ("thesis", "standard"):
        env = OneTwoAXEnv(generator)
        env.reset(seed=4)
        for _ in range(17):
            env.step(2)
        state = env.get_state()
        expected = [env.step(1) for _ in range(40)]
        other = OneTwoAXEnv(generator)
        other.reset(seed=99)
        other.set_state(state)
        assert [other.step(1) for _ in range(40)] == expected
