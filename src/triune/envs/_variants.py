"""Variants of the 1-2-AX task: longer inner loops, AX-CPT, and a third context (1-2-3-AX).

Each variant is a :class:`Task`: the context digits and the pair each one makes a target,
the cues and probes, how many inner pairs an outer loop holds, and how often a pair is
target-like. The correct action is R for a probe that completes the current context's target
pair, L otherwise; the reward is 1 for a right answer and −1 for a wrong one, 10 and −10
when the stimulus is a target probe and either the correct or the chosen action is R (for
the standard task, the rule that reproduces the thesis' Table 5.3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from triune.envs._onetwoax_rules import (
    LEFT,
    ONE,
    RIGHT,
    THREE,
    TWO,
    A,
    B,
    C,
    Stimulus,
    Stream,
    X,
    Y,
    Z,
)
from triune.errors import ValidationError

MAX_INNER_LOOPS = 8
"""The most inner pairs an outer loop of a variant may hold."""


@dataclass(frozen=True)
class Task:
    """A 1-2-AX-like task.

    Attributes:
        name: How the task is called.
        targets: For each context digit, the (cue, probe) pair answered R under it; a task
            without digits (AX-CPT) has one entry under the key 0 and no digit is shown.
        cues: The cues a pair may begin with.
        probes: The probes a pair may end with.
        inner_loops: An outer loop holds 1 to this many pairs, uniformly.
        target_like: The probability that a pair is one of the target pairs (uniformly which).
        other_pairs: The pairs drawn otherwise, uniformly; empty: any cue with any probe.
    """

    name: str
    targets: dict[int, tuple[int, int]]
    cues: tuple[int, ...]
    probes: tuple[int, ...]
    inner_loops: int = 4
    target_like: float = 0.5
    other_pairs: tuple[tuple[int, int], ...] = ()

    def __post_init__(self) -> None:
        if not 1 <= self.inner_loops <= MAX_INNER_LOOPS:
            raise ValidationError(
                f"{self.name}: inner_loops must be from 1 to {MAX_INNER_LOOPS}, "
                f"got {self.inner_loops!r}"
            )

    @property
    def digits(self) -> tuple[int, ...]:
        """The context digits shown at each outer loop's start (none for AX-CPT)."""
        return tuple(d for d in self.targets if d != 0)

    @property
    def target_probes(self) -> frozenset[int]:
        """The probes some target pair ends with."""
        return frozenset(probe for _, probe in self.targets.values())

    def correct(self, stimulus: int, previous_cue: int | None, digit: int) -> int:
        """R when ``stimulus`` completes the target pair of context ``digit``, else L."""
        if stimulus in self.probes and self.targets.get(digit) == (previous_cue, stimulus):
            return RIGHT
        return LEFT

    def reward(self, stimulus: int, chosen: int, correct: int) -> float:
        """±10 on a target probe when R is the correct or the chosen action, else ±1."""
        large = stimulus in self.target_probes and RIGHT in (correct, chosen)
        magnitude = 10.0 if large else 1.0
        return magnitude if chosen == correct else -magnitude


def one_two_ax(inner_loops: int = 4) -> Task:
    """The standard 1-2-AX task with 1 to ``inner_loops`` inner pairs an outer loop."""
    return Task(
        f"1-2-AX, 1-{inner_loops} inner loops",
        {ONE: (A, X), TWO: (B, Y)},
        (A, B, C),
        (X, Y, Z),
        inner_loops,
    )


def one_two_three_ax(inner_loops: int = 4) -> Task:
    """1-2-3-AX: a third digit, 3, under which C then Z is the target."""
    return Task(
        "1-2-3-AX",
        {ONE: (A, X), TWO: (B, Y), THREE: (C, Z)},
        (A, B, C),
        (X, Y, Z),
        inner_loops,
    )


def ax_cpt() -> Task:
    """AX-CPT: one cue-probe pair a trial, AX (the target) 70%, AY, BX and BY 10% each."""
    return Task(
        "AX-CPT",
        {0: (A, X)},
        (A, B),
        (X, Y),
        inner_loops=1,
        target_like=0.7,
        other_pairs=((A, Y), (B, X), (B, Y)),
    )


class TaskStream(Stream):
    """A task's stream: each outer loop a digit (unless the task has none), then its pairs."""

    FIELDS: tuple[str, ...] = ("loop", "digit", "queue", "previous_cue")

    def __init__(self, rng: np.random.Generator, task: Task) -> None:
        super().__init__(rng)
        self.task = task
        self.loop = -1
        self.digit = 0
        self.queue: list[int] = []
        self.previous_cue: int | None = None

    def state(self) -> dict[str, object]:
        """The stream's state as JSON data (the task is the environment's)."""
        data = super().state()
        del data["task"]
        return data

    def next(self) -> Stimulus:
        """The next stimulus of the current outer loop, drawing a new loop when it is over."""
        task = self.task
        if not self.queue:
            self.loop += 1
            digits = task.digits
            if digits:  # drawn as the standard stream draws: 1 when below 0.5, with two
                self.digit = digits[int(self.rng.random() * len(digits))]
                self.queue = [self.digit]
            for _ in range(int(self.rng.integers(1, task.inner_loops + 1))):
                self.queue += self._pair()
        code = self.queue.pop(0)
        correct = task.correct(code, self.previous_cue, self.digit)
        self.previous_cue = code
        return Stimulus(code, correct, self.loop)

    def _pair(self) -> list[int]:
        task, rng = self.task, self.rng
        if rng.random() < task.target_like:
            pairs = list(task.targets.values())
            return list(pairs[int(rng.random() * len(pairs))])
        if task.other_pairs:
            return list(task.other_pairs[int(rng.integers(0, len(task.other_pairs)))])
        cue = task.cues[int(rng.integers(0, len(task.cues)))]
        return [cue, task.probes[int(rng.integers(0, len(task.probes)))]]
