"""The rules of the 1-2-AX task (thesis 5.3, SPEC section 5), without any environment API.

Codes: stimuli U, 1, 2, A, B, X, Y are 0..6 (Table 5.2), and the standard
generator's extra cue C and probe Z are 7 and 8; actions I, L, R are 0..2.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

STIMULI = ("U", "1", "2", "A", "B", "X", "Y", "C", "Z")
"""Stimulus names by code (the thesis stream uses 1..6 only)."""
ACTIONS = ("I", "L", "R")
"""Action names by code."""
U, ONE, TWO, A, B, X, Y, C, Z = range(9)
IGNORE, LEFT, RIGHT = range(3)


def correct_action(stimulus: int, previous: int | None, digit: int | None) -> int:
    """R for X right after A when the last digit was 1, and for Y right after B when it was 2;
    L otherwise (digits, C and Z included)."""
    if stimulus == X and previous == A and digit == ONE:
        return RIGHT
    if stimulus == Y and previous == B and digit == TWO:
        return RIGHT
    return LEFT


def reward(stimulus: int, chosen: int, correct: int) -> float:
    """The reward of SPEC section 5, which reproduces every row of the thesis' Table 5.3.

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


def thesis_stream(rng: np.random.Generator) -> Iterator[Stimulus]:
    """The thesis' stream: stimuli drawn uniformly and independently from {1, 2, A, B, X, Y}."""
    previous: int | None = None
    digit: int | None = None
    loops = 0
    while True:
        code = int(rng.integers(ONE, Y + 1))
        if code in (ONE, TWO):
            digit = code
            loops += 1
        yield Stimulus(code, correct_action(code, previous, digit), max(0, loops - 1))
        previous = code


def standard_stream(rng: np.random.Generator) -> Iterator[Stimulus]:
    """The PBWM literature's stream (Hazy et al. 2007; O'Reilly & Frank 2006).

    Each outer loop draws the digit 1 or 2 (probability 0.5 each) and then 1–4
    inner pairs (uniformly); a pair is target-like (AX or BY, equally likely)
    with probability 0.5, otherwise a cue uniform over {A, B, C} followed by a
    probe uniform over {X, Y, Z}.
    """
    loop = 0
    while True:
        digit = ONE if rng.random() < 0.5 else TWO
        yield Stimulus(digit, LEFT, loop)
        for _ in range(int(rng.integers(1, 5))):
            if rng.random() < 0.5:
                cue, probe = (A, X) if rng.random() < 0.5 else (B, Y)
            else:
                cue = (A, B, C)[int(rng.integers(0, 3))]
                probe = (X, Y, Z)[int(rng.integers(0, 3))]
            yield Stimulus(cue, LEFT, loop)
            yield Stimulus(probe, correct_action(probe, cue, digit), loop)
        loop += 1


def replay_stream(stimuli: list[int]) -> Iterator[Stimulus]:
    """A given sequence of stimuli, with the task's correct actions."""
    previous: int | None = None
    digit: int | None = None
    loops = 0
    for code in stimuli:
        if code in (ONE, TWO):
            digit = code
            loops += 1
        yield Stimulus(code, correct_action(code, previous, digit), max(0, loops - 1))
        previous = code
