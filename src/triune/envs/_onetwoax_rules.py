"""The rules of the 1-2-AX task (thesis section 5.3), without any environment API.

Codes: stimuli U, 1, 2, A, B, X, Y are 0..6 (Table 5.2), the standard
generator's extra cue C and probe Z are 7 and 8, and the third digit of the 1-2-3-AX
variant is 9; actions I, L, R are 0..2.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from triune.errors import ValidationError

STIMULI = ("U", "1", "2", "A", "B", "X", "Y", "C", "Z", "3")
"""Stimulus names by code (the thesis stream uses 1..6 only; 3 is 1-2-3-AX's third digit)."""
ACTIONS = ("I", "L", "R")
"""Action names by code."""
U, ONE, TWO, A, B, X, Y, C, Z, THREE = range(10)
IGNORE, LEFT, RIGHT = range(3)


def correct_action(stimulus: int, previous: int | None, digit: int | None) -> int:
    """The correct action: R for the targets, L otherwise.

    R for X right after A when the last digit was 1, and for Y right after B when it was 2;
    L otherwise (digits, C and Z included).
    """
    if stimulus == X and previous == A and digit == ONE:
        return RIGHT
    if stimulus == Y and previous == B and digit == TWO:
        return RIGHT
    return LEFT


def reward(stimulus: int, chosen: int, correct: int) -> float:
    """The task's reward, which reproduces every row of the thesis' Table 5.3.

    Magnitude 10 when the stimulus is X or Y and either the correct or the chosen
    action is R, else 1; positive when the chosen action is the correct one.
    """
    large = stimulus in (X, Y) and RIGHT in (correct, chosen)
    magnitude = 10.0 if large else 1.0
    return magnitude if chosen == correct else -magnitude


@dataclass(frozen=True)
class Stimulus:
    """One stimulus of a stream and where it sits.

    Attributes:
        code: The stimulus.
        correct: The correct action for it.
        outer_loop: Index of its outer loop (for the thesis stream: digits seen so far).
    """

    code: int
    correct: int
    outer_loop: int


class Stream:
    """A stimulus stream with an explicit state, so that it can be saved and restored.

    Subclasses implement :meth:`next`; all their state is plain data returned by
    :meth:`state` (with the generator's state) and taken back by :meth:`restore`.
    """

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def next(self) -> Stimulus | None:
        """The next stimulus, or ``None`` when the stream is over."""
        raise TypeError(f"{type(self).__name__} does not define next()")

    def __iter__(self) -> Iterator[Stimulus]:
        while (item := self.next()) is not None:
            yield item

    def state(self) -> dict[str, Any]:
        """The stream's state as JSON data."""
        data = {k: copy.deepcopy(v) for k, v in vars(self).items() if k != "rng"}
        data["rng"] = copy.deepcopy(self.rng.bit_generator.state)
        return data

    FIELDS: tuple[str, ...] = ()
    """The names of the stream's state, besides its generator's."""

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`.

        Raises:
            ValidationError: not a state of this kind of stream (a missing or unknown
                field, or a value that is not a code or a count).
        """
        if not isinstance(state, dict) or set(state) != {*self.FIELDS, "rng"}:
            raise ValidationError(
                f"{type(self).__name__}: a state has the fields {', '.join(self.FIELDS)}, rng"
            )
        for key in self.FIELDS:
            value = state[key]
            if not _state_value_ok(key, value):
                raise ValidationError(f"{type(self).__name__}: field {key!r} is {value!r}")
        try:
            self.rng.bit_generator.state = copy.deepcopy(state["rng"])
        except (TypeError, ValueError, KeyError) as exc:
            raise ValidationError(f"{type(self).__name__}: field 'rng': {exc}") from None
        for key in self.FIELDS:
            setattr(self, key, copy.deepcopy(state[key]))
        position = getattr(self, "position", 0)
        if position > len(getattr(self, "stimuli", ())):
            raise ValidationError(f"{type(self).__name__}: position {position} is past the end")


def _is_code(value: Any) -> bool:
    return type(value) is int and 0 <= value < len(STIMULI)


def _state_value_ok(key: str, value: Any) -> bool:
    if key in ("previous", "digit", "previous_cue"):
        return value is None or _is_code(value)
    if key in ("queue", "stimuli"):
        return isinstance(value, list) and all(_is_code(v) for v in value)
    return type(value) is int and value >= (-1 if key == "loop" else 0)


class _LabelledStream(Stream):
    """A stream of codes in any order, labelled as they come.

    The current digit, the previous stimulus, and the outer loop (counted from the first digit).
    """

    FIELDS: tuple[str, ...] = ("previous", "digit", "loops")

    def __init__(self, rng: np.random.Generator) -> None:
        super().__init__(rng)
        self.previous: int | None = None
        self.digit: int | None = None
        self.loops = 0

    def _label(self, code: int) -> Stimulus:
        if code in (ONE, TWO):
            self.digit = code
            self.loops += 1
        item = Stimulus(
            code, correct_action(code, self.previous, self.digit), max(0, self.loops - 1)
        )
        self.previous = code
        return item


class ThesisStream(_LabelledStream):
    """The thesis' stream: stimuli drawn uniformly and independently from {1, 2, A, B, X, Y}."""

    def next(self) -> Stimulus:
        """Draw the next stimulus."""
        return self._label(int(self.rng.integers(ONE, Y + 1)))


class StandardStream(Stream):
    """The PBWM literature's stream (Hazy et al. 2007; O'Reilly & Frank 2006).

    Each outer loop draws the digit 1 or 2 (probability 0.5 each) and then 1–4
    inner pairs (uniformly); a pair is target-like (AX or BY, equally likely)
    with probability 0.5, otherwise a cue uniform over {A, B, C} followed by a
    probe uniform over {X, Y, Z}.
    """

    FIELDS: tuple[str, ...] = ("loop", "digit", "queue", "previous_cue")

    def __init__(self, rng: np.random.Generator) -> None:
        super().__init__(rng)
        self.loop = -1
        self.digit = ONE
        self.queue: list[int] = []
        self.previous_cue: int | None = None

    def next(self) -> Stimulus:
        """The next stimulus of the current outer loop, drawing a new loop when it is over."""
        if not self.queue:
            self.loop += 1
            self.digit = ONE if self.rng.random() < 0.5 else TWO
            self.queue = [self.digit]
            for _ in range(int(self.rng.integers(1, 5))):
                if self.rng.random() < 0.5:
                    cue, probe = (A, X) if self.rng.random() < 0.5 else (B, Y)
                else:
                    cue = (A, B, C)[int(self.rng.integers(0, 3))]
                    probe = (X, Y, Z)[int(self.rng.integers(0, 3))]
                self.queue += [cue, probe]
        code = self.queue.pop(0)
        probe = code in (X, Y, Z)
        correct = correct_action(code, self.previous_cue, self.digit) if probe else LEFT
        self.previous_cue = code
        return Stimulus(code, correct, self.loop)


class ReplayStream(_LabelledStream):
    """A given sequence of stimuli, with the task's correct actions."""

    FIELDS: tuple[str, ...] = ("previous", "digit", "loops", "stimuli", "position")

    def __init__(self, rng: np.random.Generator, stimuli: list[int]) -> None:
        super().__init__(rng)
        self.stimuli = list(stimuli)
        self.position = 0

    def next(self) -> Stimulus | None:
        """The next given stimulus, or ``None`` at the end."""
        if self.position >= len(self.stimuli):
            return None
        self.position += 1
        return self._label(self.stimuli[self.position - 1])
