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

from triune._files import read_text
from triune.errors import FileFormatError, ValidationError

COLUMNS = ("stimulus", "action", "reward")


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
        if self.rewards.size and not np.isfinite(self.rewards).all():
            raise ValidationError("events: rewards must be finite numbers")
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
    """Events from CSV text (see :func:`load_events`)."""
    lines = [
        (number, line)
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not lines:
        raise FileFormatError(f"{source}: no header line (stimulus,action,reward)")
    header_number, header_line = lines[0]
    header = [h.strip() for h in next(csv.reader([header_line]))]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise FileFormatError(
            f"{source}: line {header_number}: the header has no column {missing[0]!r} "
            f"(it has {', '.join(header)})"
        )
    where = {c: header.index(c) for c in COLUMNS}
    rows = []
    for number, line in lines[1:]:
        cells = next(csv.reader([line]))
        if len(cells) < len(header):
            raise FileFormatError(
                f"{source}: line {number}: {len(cells)} fields, the header has {len(header)}"
            )
        values = []
        for column in ("stimulus", "action"):
            cell = cells[where[column]].strip()
            try:
                code = int(cell)
            except ValueError:
                raise FileFormatError(
                    f"{source}: line {number}: {column} must be a code (an integer >= 0), "
                    f"got {cell!r}"
                ) from None
            if code < 0:
                raise FileFormatError(
                    f"{source}: line {number}: {column} must be a code >= 0, got {code}"
                )
            values.append(code)
        cell = cells[where["reward"]].strip()
        try:
            reward = float(cell)
        except ValueError:
            reward = math.nan
        if not math.isfinite(reward):
            raise FileFormatError(
                f"{source}: line {number}: reward must be a finite number, got {cell!r}"
            )
        rows.append((values[0], values[1], reward))
    return Events.from_rows(rows)
