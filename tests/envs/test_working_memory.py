"""The 1-2-AX variants: longer inner loops, AX-CPT and 1-2-3-AX, as Gymnasium environments."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from triune.envs import ENV_IDS, AXCPTEnv, OneTwoAXEnv, OneTwoAXLoopsEnv, OneTwoThreeAXEnv
from triune.envs._onetwoax_rules import LEFT, ONE, RIGHT, THREE, TWO, A, B, C, X, Y, Z
from triune.envs._variants import TaskStream, ax_cpt, one_two_ax, one_two_three_ax
from triune.errors import ValidationError


@pytest.mark.parametrize(
    ("env_id", "options", "stimuli"),
    [
        ("triune/OneTwoAXLoops-v0", {"inner_loops": 8}, 9),
        ("triune/OneTwoAXLoops-v0", {"inner_loops": 1}, 9),
        ("triune/AXCPT-v0", {}, 7),
        ("triune/OneTwoThreeAX-v0", {}, 10),
    ],
)
def test_each_variant_is_registered_and_passes_check_env(
    env_id: str, options: dict[str, Any], stimuli: int
) -> None:
    assert env_id in ENV_IDS
    env = gym.make(env_id, **options)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    assert env.observation_space.n == stimuli  # type: ignore[attr-defined]


def _draw(env: OneTwoAXEnv, seed: int, steps: int) -> list[tuple[Any, ...]]:
    out: list[tuple[Any, ...]] = []
    observation, _ = env.reset(seed=seed)
    for _ in range(steps):
        following, value, terminated, _, info = env.step(LEFT)
        out.append((int(observation), info["correct_action"], info["outer_loop"], value))
        observation = following
        if terminated:
            break
    return out


def test_four_inner_loops_is_the_standard_task_draw_for_draw() -> None:
    standard = OneTwoAXEnv("standard", outer_loops=25, epochs=40)
    variant = OneTwoAXLoopsEnv(4, outer_loops=25, epochs=40)
    assert _draw(variant, 7, 3000) == _draw(standard, 7, 3000)


@pytest.mark.parametrize("inner_loops", [1, 2, 8])
def test_inner_loops_bound_the_pairs_of_an_outer_loop(inner_loops: int) -> None:
    stream = TaskStream(np.random.default_rng(0), one_two_ax(inner_loops))
    lengths: dict[int, int] = {}
    for _ in range(20_000):
        item = stream.next()
        lengths[item.outer_loop] = lengths.get(item.outer_loop, 0) + 1
    del lengths[max(lengths)]  # the last loop may be cut short
    pairs = {(n - 1) // 2 for n in lengths.values()}  # a digit, then its pairs
    assert pairs == set(range(1, inner_loops + 1))


def test_ax_cpt_trials_and_their_proportions() -> None:
    """No digit; each trial a cue and a probe: AX 0.7 and AY, BX, BY 0.1 each."""
    stream = TaskStream(np.random.default_rng(1), ax_cpt())
    trials: dict[tuple[int, int], int] = {}
    for _ in range(10_000):
        cue, probe = stream.next(), stream.next()
        assert cue.outer_loop == probe.outer_loop and cue.correct == LEFT
        trials[(cue.code, probe.code)] = trials.get((cue.code, probe.code), 0) + 1
        assert probe.correct == (RIGHT if (cue.code, probe.code) == (A, X) else LEFT)
    assert set(trials) == {(A, X), (A, Y), (B, X), (B, Y)}
    assert trials[(A, X)] / 10_000 == pytest.approx(0.7, abs=0.015)
    for pair in ((A, Y), (B, X), (B, Y)):
        assert trials[pair] / 10_000 == pytest.approx(0.1, abs=0.01)


def test_the_third_digit_makes_c_then_z_the_target() -> None:
    task = one_two_three_ax()
    assert task.correct(Z, C, THREE) == RIGHT and task.correct(X, A, THREE) == LEFT
    assert task.correct(X, A, ONE) == RIGHT and task.correct(Y, B, TWO) == RIGHT
    assert task.correct(Z, C, ONE) == LEFT and task.correct(C, C, THREE) == LEFT
    # a wrong answer to a target probe costs 10, as X and Y do in the standard task
    assert task.reward(Z, LEFT, RIGHT) == -10.0 and task.reward(Z, RIGHT, LEFT) == -10.0
    assert task.reward(Z, LEFT, LEFT) == 1.0 and task.reward(C, LEFT, LEFT) == 1.0
    digits = {TaskStream(np.random.default_rng(s), task).next().code for s in range(60)}
    assert digits == {ONE, TWO, THREE}


def test_a_saved_state_continues_a_variant_exactly() -> None:
    for make in (lambda: OneTwoThreeAXEnv(), lambda: AXCPTEnv(), lambda: OneTwoAXLoopsEnv(8)):
        env = make()
        env.reset(seed=3)
        for _ in range(11):
            env.step(RIGHT)
        state = env.get_state()
        expected = [env.step(LEFT) for _ in range(30)]
        other = make()
        other.reset(seed=50)
        other.set_state(state)
        assert [other.step(LEFT) for _ in range(30)] == expected


def test_bad_variants_are_named() -> None:
    with pytest.raises(ValidationError, match="inner_loops must be from 1 to 8, got 9"):
        OneTwoAXLoopsEnv(9)
    with pytest.raises(ValidationError, match="inner_loops must be from 1 to 8, got 0"):
        gym.make("triune/OneTwoAXLoops-v0", inner_loops=0)
