"""Variants of the 1-2-AX task as Gymnasium environments (needs the ``gym`` extra).

- ``triune/OneTwoAXLoops-v0``: the standard 1-2-AX task (digits 1 and 2, cues A, B, C,
  probes X, Y, Z) with 1 to ``inner_loops`` inner pairs an outer loop (4 is the standard
  task, drawn exactly as ``OneTwoAXEnv("standard")`` draws it; up to 8);
- ``triune/AXCPT-v0``: AX-CPT, no digit, one cue-probe pair a trial: AX, the target,
  70% of the trials, AY, BX and BY 10% each;
- ``triune/OneTwoThreeAX-v0``: 1-2-3-AX, a third digit 3 (code 9) under which C then Z
  is the target.

Observations are stimulus codes (the names in ``stimulus_names``), actions I, L and R; each
``step`` returns ``info`` as :class:`~triune.envs.OneTwoAXEnv` does (``stimulus``,
``correct_action``, ``target``, ``outer_loop``, ``epoch``); an epoch is ``outer_loops`` outer
loops (a trial of AX-CPT is one), an episode ``epochs`` epochs.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
from gymnasium import spaces

from triune.envs._ids import ENV_IDS
from triune.envs._onetwoax_rules import ACTIONS, STIMULI, Stream
from triune.envs._variants import Task, TaskStream, ax_cpt, one_two_ax, one_two_three_ax
from triune.envs.onetwoax import OneTwoAXEnv


class TaskEnv(OneTwoAXEnv):
    """A :class:`~triune.envs.Task` as an environment (see the module's documentation).

    Args:
        task: The task.
        outer_loops: Outer loops per epoch.
        epochs: Epochs per episode.
        render_mode: ``"ansi"`` or ``None``.
    """

    def __init__(
        self,
        task: Task,
        outer_loops: int = 25,
        epochs: int = 1,
        render_mode: str | None = None,
    ) -> None:
        super().__init__(
            "standard", outer_loops=outer_loops, epochs=epochs, render_mode=render_mode
        )
        self.task = task
        codes = [*task.targets, *task.cues, *task.probes]
        self.n_stimuli = max(codes) + 1
        self.observation_space = spaces.Discrete(self.n_stimuli)
        self.stimulus_names = STIMULI[: self.n_stimuli]
        self.action_names = ACTIONS

    def new_stream(self) -> Stream:
        """The task's stream, drawn from the environment's generator."""
        return TaskStream(self.np_random, self.task)

    def reward_of(self, stimulus: int, chosen: int, correct: int) -> float:
        """The task's reward."""
        return self.task.reward(stimulus, chosen, correct)

    def restored_stream(self, kind: str) -> Stream | None:
        """A stream of the kind a saved state names, before it takes its state back."""
        if kind != "TaskStream":
            return super().restored_stream(kind)
        stream = TaskStream.__new__(TaskStream)
        Stream.__init__(stream, self.np_random)
        stream.task = self.task
        return stream


class OneTwoAXLoopsEnv(TaskEnv):
    """The standard 1-2-AX task with 1 to ``inner_loops`` (1–8) inner pairs an outer loop."""

    def __init__(self, inner_loops: int = 4, **options: Any) -> None:
        super().__init__(one_two_ax(inner_loops), **options)


class AXCPTEnv(TaskEnv):
    """AX-CPT: a trial is a cue and a probe; R answers X after A."""

    def __init__(self, **options: Any) -> None:
        super().__init__(ax_cpt(), **options)


class OneTwoThreeAXEnv(TaskEnv):
    """1-2-3-AX: digits 1, 2 and 3 make AX, BY and CZ the targets."""

    def __init__(self, inner_loops: int = 4, **options: Any) -> None:
        super().__init__(one_two_three_ax(inner_loops), **options)


def register() -> None:
    """Register the variants' ids with Gymnasium (done when :mod:`triune.envs` is imported)."""
    for env_id, entry_point in ENV_IDS.items():
        if env_id not in gym.envs.registry:
            gym.register(id=env_id, entry_point=entry_point)
