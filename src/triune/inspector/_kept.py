"""What the inspector keeps of a step (its writes as :class:`Written`), and what it showed.

:class:`Kept` is one step; :class:`Shown` is what of the steps the page has been sent.
"""

from __future__ import annotations

import time
from array import array
from collections.abc import Sequence
from typing import Any, NamedTuple

from triune._jsonable import to_jsonable
from triune.core import CodeletFailure

PLAIN = (int, float, str, bool, type(None))
"""The types of a value that is JSON as it is (kept as it is, not copied)."""
PLAIN_TYPES = frozenset(PLAIN)


def outcome_text(outcome: str | CodeletFailure | None) -> str:
    """A turn's outcome as the page shows it: ``"ran"``, the reason, or ``"failed: ..."``."""
    if outcome is None:
        return "ran"
    if isinstance(outcome, CodeletFailure):
        return f"failed: {outcome.type}: {outcome.message}"
    return outcome


def plain(value: Any) -> Any:
    """A memory's value as JSON data, taken now (a mutable value may change later)."""
    return value if type(value) in PLAIN else to_jsonable(value)


class Written(NamedTuple):
    """The memories written in a step, as columns.

    At the end of the step: each one's value, version, and the codelet whose turn wrote it
    last (``None``: outside any turn).
    """

    names: tuple[str, ...]
    values: tuple[Any, ...]
    packed_versions: bytes
    """The versions as 64-bit integers (bytes, which the garbage collector need not walk)."""
    writers: tuple[str | None, ...]

    @classmethod
    def of(
        cls,
        names: tuple[str, ...],
        values: tuple[Any, ...],
        versions: Sequence[int],
        writers: tuple[str | None, ...],
    ) -> Written:
        """The columns, the versions packed."""
        return cls(names, values, array("q", versions).tobytes(), writers)

    @property
    def versions(self) -> Sequence[int]:
        """Each memory's version."""
        return memoryview(self.packed_versions).cast("q")

    def by_name(self) -> dict[str, tuple[Any, int, str | None]]:
        """Each memory's value, version and writer, by name."""
        rows = zip(self.values, self.versions, self.writers, strict=True)
        return dict(zip(self.names, rows, strict=True))


class Kept:
    """One step (or tick) as kept: what each codelet's turn did and what was written.

    Attributes:
        step: The step's number (a tick's, in real time).
        time: When it ended, in epoch seconds.
        codelets: The codelets that had a turn, in order; the next four are in that order.
        outcomes: How each turn went: ``None`` when ``proc()`` ran, the reason it was
            skipped, or the failure.
        seconds: How long each turn took.
        activations: Each codelet's activation at the end.
        thresholds: Each codelet's threshold at the end.
        written: The memories written.
        spotlights: The global workspaces' decisions, in order, as JSON data.
    """

    __slots__ = (
        "_written",
        "activations",
        "codelets",
        "outcomes",
        "packed_seconds",
        "spotlights",
        "step",
        "thresholds",
        "time",
    )

    def __init__(
        self,
        step: int,
        turns: tuple[tuple[str, ...], tuple[str | CodeletFailure | None, ...], Sequence[float]],
        levels: tuple[tuple[float, ...], tuple[float, ...]],
        written: Written,
        spotlights: Sequence[Any],
    ) -> None:
        self.step = step
        self.time = time.time()
        self.codelets, self.outcomes, seconds = turns
        self.packed_seconds = array("d", seconds).tobytes()  # bytes: nothing for the collector
        self.activations, self.thresholds = levels
        # a plain tuple of plain data, which the collector skips (a named tuple it walks)
        self._written = (written.names, written.values, written.packed_versions, written.writers)
        self.spotlights = tuple(spotlights)

    @property
    def written(self) -> Written:
        """The memories written."""
        return Written._make(self._written)

    def columns(self) -> tuple[tuple[str, ...], tuple[Any, ...], bytes, tuple[str | None, ...]]:
        """The memories written as they are kept: names, values, packed versions, writers."""
        return self._written

    @property
    def seconds(self) -> Sequence[float]:
        """How long each turn took."""
        return memoryview(self.packed_seconds).cast("d")

    def summary(self) -> dict[str, Any]:
        """The step as JSON data, in the shape :class:`StepLog` documents."""
        return {
            "step": self.step,
            "time": self.time,
            "outcomes": {
                c: outcome_text(o) for c, o in zip(self.codelets, self.outcomes, strict=True)
            },
            "spotlights": list(self.spotlights),
            "activations": {
                c: [a, t]
                for c, a, t in zip(self.codelets, self.activations, self.thresholds, strict=True)
            },
            "writes": {n: write_json(w) for n, w in self.written.by_name().items()},
            "seconds": {
                c: s
                for c, o, s in zip(self.codelets, self.outcomes, self.seconds, strict=True)
                if o is None
            },
        }


class Shown:
    """What a live page was last sent of each codelet: the next message says only what changed."""

    def __init__(self) -> None:
        self._outcomes: dict[str, Any] = {}
        self._levels: dict[str, tuple[float, float]] = {}
        self._counts: dict[str, int] = {}

    def news(self, kept: Kept, counts: dict[str, int] | None = None) -> dict[str, Any]:
        """``kept`` as the live stream sends it, with each codelet's ``proc()`` count now.

        The turns, levels and counts that changed since the last message (all of them the
        first time); how long each turn that ran took, in whole microseconds; and the step's
        last spotlight. Without ``counts``, neither counts nor times (they change at every
        step, and the page shows them only so often).
        """
        shown_outcomes, shown_levels = self._outcomes, self._levels
        outcomes, activations = {}, {}
        turns = zip(kept.codelets, kept.outcomes, kept.activations, kept.thresholds, strict=True)
        for c, o, a, t in turns:
            if c not in shown_outcomes or shown_outcomes[c] is not o:
                shown_outcomes[c] = o
                outcomes[c] = outcome_text(o)
            if shown_levels.get(c) != (a, t):
                shown_levels[c] = (a, t)
                activations[c] = [a, t]
        changed_counts: dict[str, int] = {}
        micros: dict[str, int] = {}
        if counts is not None:
            shown_counts = self._counts
            changed_counts = {c: n for c, n in counts.items() if shown_counts.get(c) != n}
            shown_counts.update(changed_counts)
            micros = {
                c: round(s * 1e6)
                for c, o, s in zip(kept.codelets, kept.outcomes, kept.seconds, strict=True)
                if o is None
            }
        return {
            "step": kept.step,
            "time": kept.time,
            "outcomes": outcomes,
            "activations": activations,
            "counts": changed_counts,
            "micros": micros,
            "spotlights": kept.spotlights[-1:],
        }


def write_json(write: tuple[Any, int, str | None]) -> dict[str, Any]:
    """A kept write as the page reads it."""
    value, version, writer = write
    return {"value": value, "version": version, "writer": writer}
