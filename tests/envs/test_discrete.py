"""Numbering the observations of other suites' discrete tasks for GLAS and the LSTMs."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env

from triune.envs.discrete import DiscreteObservations, radices
from triune.errors import ValidationError


class Fixed(gym.Env[Any, np.int64]):
    """A task that shows the given observations in turn, one episode of them."""

    def __init__(self, space: spaces.Space[Any], shown: list[Any]) -> None:
        self.observation_space = space
        self.action_space = spaces.Discrete(2)
        self.shown = shown
        self.at = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> Any:
        super().reset(seed=seed)
        self.at = 0
        return self.shown[0], {}

    def step(self, action: np.int64) -> Any:
        self.at += 1
        return self.shown[self.at], 0.0, self.at == len(self.shown) - 1, False, {}


def test_codes_are_mixed_radix_from_1_and_an_episode_start_has_its_own() -> None:
    space = spaces.Tuple((spaces.Discrete(2), spaces.Discrete(4)))
    env = DiscreteObservations(Fixed(space, [(1, 3), (0, 2), (1, 0)]))
    assert env.observation_space == spaces.Discrete(1 + 8 * 2) and radices(space) == [2, 4]
    first, _ = env.reset(seed=0)
    assert first == 1 + (1 * 4 + 3) + 8  # the start of an episode: 8 codes on
    assert [int(env.step(0)[0]) for _ in range(2)] == [1 + 2, 1 + 4]
    assert env.reset()[0] == first
    plain = DiscreteObservations(Fixed(spaces.MultiDiscrete([2, 2]), [np.array([1, 1])]), False)
    assert plain.observation_space == spaces.Discrete(5) and plain.reset()[0] == 1 + 3


def test_popgym_tasks_pass_check_env_wrapped() -> None:
    pytest.importorskip("popgym")
    from triune.baselines import make_task

    for name in ("RepeatPrevious", "RepeatFirst", "CountRecall", "Autoencode"):
        env = make_task(f"popgym-{name}Easy-v0")
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # the wrapper copies each info: none is shared
            warnings.filterwarnings("ignore", "(?s).*different from the unwrapped version")
            check_env(env)
        codes = {"RepeatPrevious": 9, "RepeatFirst": 9, "CountRecall": 9, "Autoencode": 17}
        assert env.observation_space == spaces.Discrete(codes[name])


def test_what_cannot_be_numbered_is_refused() -> None:
    with pytest.raises(ValidationError, match="must be Discrete, MultiDiscrete or a Tuple"):
        DiscreteObservations(Fixed(spaces.Box(0, 1, (2,)), [np.zeros(2)]))
    with pytest.raises(ValidationError, match="more than 1,000,000"):
        DiscreteObservations(Fixed(spaces.MultiDiscrete([1000, 1000]), [np.zeros(2)]))
