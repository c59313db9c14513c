"""One code per observation, for learners that take a stimulus code (on-line GLAS, the LSTMs).

Tasks of other suites (popgym's card games, for example) observe a ``Discrete``, a
``MultiDiscrete`` or a ``Tuple`` of ``Discrete`` spaces. :class:`DiscreteObservations` numbers
each observation in mixed radix, keeps code 0 free (the stimulus of a GLAS tree's root, as U
in 1-2-AX) and, with ``mark_start``, gives the first observation of each episode codes of its
own, so that a learner that does not see ``reset()`` (GLAS walks one stream of events) knows
an episode began. Rewards, actions and episode ends are the task's own; each ``info`` is a
copy (popgym's CountRecall hands out one object step after step). Needs ``gym``.
"""

from __future__ import annotations

import copy
import math
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from triune.errors import ValidationError

MAX_CODES = 1_000_000
"""The most observation codes the wrapper makes (GLAS's tables grow with them)."""


def radices(space: spaces.Space[Any]) -> list[int]:
    """The number of values of each part of a discrete observation space.

    Raises:
        ValidationError: the space is not Discrete, MultiDiscrete or a Tuple of those.
    """
    if isinstance(space, spaces.Discrete):
        return [int(space.n)]
    if isinstance(space, spaces.MultiDiscrete) and space.nvec.ndim == 1:
        return [int(n) for n in space.nvec]
    if isinstance(space, spaces.Tuple):
        return [n for part in space.spaces for n in radices(part)]
    raise ValidationError(
        f"DiscreteObservations: observations must be Discrete, MultiDiscrete or a Tuple of "
        f"those, got {space}"
    )


class DiscreteObservations(
    gym.ObservationWrapper[np.int64, Any, Any], gym.utils.RecordConstructorArgs
):
    """The wrapped task's observations as codes 1..n (0 is kept free).

    Args:
        env: A task with discrete observations (see :func:`radices`).
        mark_start: Give the first observation of each episode codes of its own.

    Raises:
        ValidationError: observations that are not discrete, or more than
            :data:`MAX_CODES` codes.
    """

    def __init__(self, env: gym.Env[Any, Any], mark_start: bool = True) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, mark_start=mark_start)
        gym.ObservationWrapper.__init__(self, env)
        self._radices = radices(env.observation_space)
        if any(n < 1 for n in self._radices):
            raise ValidationError(f"DiscreteObservations: empty parts in {env.observation_space}")
        self._values = math.prod(self._radices)
        self.mark_start = mark_start
        codes = 1 + self._values * (2 if mark_start else 1)
        if codes > MAX_CODES:
            raise ValidationError(
                f"DiscreteObservations: {env.observation_space} makes {codes:,} codes, more "
                f"than {MAX_CODES:,}"
            )
        self.observation_space = spaces.Discrete(codes)
        self._first = False

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.int64, dict[str, Any]]:
        """Reset the task; its first observation gets the episode's start codes."""
        self._first = True
        observation, info = super().reset(seed=seed, options=options)
        return observation, copy.deepcopy(info)

    def step(self, action: Any) -> tuple[np.int64, SupportsFloat, bool, bool, dict[str, Any]]:
        """Step the task; ``info`` is a copy of its own (some tasks hand out one object)."""
        observation, reward, terminated, truncated, info = super().step(action)
        return observation, reward, terminated, truncated, copy.deepcopy(info)

    def observation(self, observation: Any) -> np.int64:
        """The code of ``observation``: 1 + its mixed-radix number (+ n at an episode's start)."""
        code = 0
        for value, radix in zip(_flat(observation), self._radices, strict=True):
            code = code * radix + int(value)
        if self.mark_start and self._first:
            code += self._values
        self._first = False
        return np.int64(1 + code)


def _flat(observation: Any) -> list[int]:
    if isinstance(observation, tuple):
        return [value for part in observation for value in _flat(part)]
    return [int(v) for v in np.asarray(observation).reshape(-1).tolist()]
