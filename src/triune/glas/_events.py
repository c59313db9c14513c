"""Sequences of events (stimulus, action, reward) that GLAS learns from."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from triune._files import ASCII_INTEGER, ASCII_NUMBER, read_text
from triune._limits import brief, clip
from triune.errors import FileFormatError, ValidationError
from triune.glas._tree import MAX_CODES

COLUMNS = ("stimulus", "action", "reward")
MAX_REWARD = 1e9
"""The largest reward, in absolute value, an event may have."""


@dataclass(frozen=True, eq=False)
class Events:
    """A sequence of events: the stimulus seen, the action taken, the reward received.

    Attributes:
        stimuli: Stimulus codes, one per event.
        actions: Action codes, one per event.
        rewards: Rewards, one per event.
    """

    stimuli: NDArray[np.intp]
    actions: NDArray[np.intp]
    rewards: NDArray[np.float64]

    def __post_init__(self) -> None:
        if not len(self.stimuli) == len(self.actions) == len(self.rewards):
            raise ValidationError(
                f"events: stimuli, actions and rewards have different lengths "
                f"({len(self.stimuli)}, {len(self.actions)}, {len(self.rewards)})"
            )
        for name in ("stimuli", "actions"):
            values = getattr(self, name)
            if values.size and values.min() < 0:
                raise ValidationError(f"events: {name} must be codes >= 0, got {values.min()}")
            if values.size and values.max() >= MAX_CODES:
                raise ValidationError(
                    f"events: {name} must be codes < {MAX_CODES}, got {values.max()}"
                )
        if self.rewards.size and not (np.abs(self.rewards) <= MAX_REWARD).all():
            raise ValidationError(
                f"events: rewards must be finite numbers from {-MAX_REWARD:g} to {MAX_REWARD:g}"
            )
        for name in ("stimuli", "actions", "rewards"):
            getattr(self, name).flags.writeable = False

    @classmethod
    def from_rows(cls, rows: Iterable[tuple[int, int, float]]) -> Events:
        """Events from (stimulus, action, reward) triples."""
        items = list(rows)
        return cls(
            np.asarray([r[0] for r in items], dtype=np.intp),
            np.asarray([r[1] for r in items], dtype=np.intp),
            np.asarray([r[2] for r in items], dtype=np.float64),
        )

    def __len__(self) -> int:
        return int(self.stimuli.size)

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Events)
            and np.array_equal(self.stimuli, other.stimuli)
            and np.array_equal(self.actions, other.actions)
            and np.array_equal(self.rewards, other.rewards)
        )

    def __getitem__(self, index: slice) -> Events:
        return Events(
            self.stimuli[index].copy(), self.actions[index].copy(), self.rewards[index].copy()
        )

    def __add__(self, other: Events) -> Events:
        return Events(
            np.concatenate([self.stimuli, other.stimuli]),
            np.concatenate([self.actions, other.actions]),
            np.concatenate([self.rewards, other.rewards]),
        )

    def absolute_reward(self) -> float:
        """S_i of Expression 6.2: the sum of the absolute rewards."""
        return float(np.abs(self.rewards).sum())

    def rows(self) -> list[tuple[int, int, float]]:
        """The events as (stimulus, action, reward) triples."""
        return list(
            zip(self.stimuli.tolist(), self.actions.tolist(), self.rewards.tolist(), strict=True)
        )

    def to_csv(self) -> str:
        """The events as CSV text with the header ``stimulus,action,reward``."""
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(COLUMNS)
        for s, a, r in self.rows():
            writer.writerow([s, a, int(r) if float(r).is_integer() else r])
        return out.getvalue()


def load_events(path: str | Path) -> Events:
    """Read events from a CSV file.

    The header names the columns ``stimulus``, ``action`` and ``reward`` (in any
    order; other columns are ignored). Lines starting with ``#`` and blank lines
    are skipped. Stimuli and actions are codes (integers >= 0), rewards numbers.

    Raises:
        FileFormatError: unreadable file, missing column, or a bad row (the
            message names the line number and the field).
    """
    text = read_text(path)
    return parse_events(text, str(path))


def parse_events(text: str, source: str = "<events>") -> Events:
    """Events from CSV text (see :func:`load_events`).

    Raises:
        FileFormatError: no header, a missing column, no events, or a bad row.
    """
    lines = [
        (number, line)
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not lines:
        raise FileFormatError(f"{source}: no header line (stimulus,action,reward)")
    header_number, header_line = lines[0]
    header = [h.strip() for h in _cells(header_line, source, header_number)]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise FileFormatError(
            f"{source}: line {header_number}: the header has no column {missing[0]!r} "
            f"(it has {clip(', '.join(header))})"
        )
    if len(lines) == 1:
        raise FileFormatError(f"{source}: no events after the header (line {header_number})")
    where = {c: header.index(c) for c in COLUMNS}
    rows = []
    for number, line in lines[1:]:
        cells = _cells(line, source, number)
        if len(cells) < len(header):
            raise FileFormatError(
                f"{source}: line {number}: {len(cells)} fields, the header has {len(header)}"
            )
        values = [_code(cells[where[c]].strip(), c, source, number) for c in ("stimulus", "action")]
        rows.append((values[0], values[1], _reward(cells[where["reward"]].strip(), source, number)))
    return Events.from_rows(rows)


def _cells(line: str, source: str, number: int) -> list[str]:
    try:
        return next(csv.reader([line]))
    except csv.Error as exc:
        raise FileFormatError(f"{source}: line {number}: not a CSV row: {exc}") from None


def _code(cell: str, column: str, source: str, number: int) -> int:
    if not ASCII_INTEGER.fullmatch(cell) or len(cell) > len(str(MAX_CODES)):
        raise FileFormatError(
            f"{source}: line {number}: {column} must be a code (a whole number from 0 to "
            f"{MAX_CODES - 1}, digits 0-9), got {brief(cell)}"
        )
    code = int(cell)
    if code >= MAX_CODES:
        raise FileFormatError(
            f"{source}: line {number}: {column} code {code} is beyond the largest, {MAX_CODES - 1}"
        )
    return code


def _reward(cell: str, source: str, number: int) -> float:
    reward = float(cell) if ASCII_NUMBER.fullmatch(cell) else math.nan
    if not abs(reward) <= MAX_REWARD:
        raise FileFormatError(
            f"{source}: line {number}: reward must be a number from {-MAX_REWARD:g} to "
            f"{MAX_REWARD:g}, got {brief(cell)}"
        )
    return reward
