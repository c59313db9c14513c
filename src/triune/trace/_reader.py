"""Reading a recorded run back: events by step, kind and subject, and the questions asked most."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from triune._closing import Closing
from triune.errors import FileFormatError, WiringError
from triune.trace._schema import LEVELS, check_trace


@dataclass(frozen=True)
class RecordedEvent:
    """One event as the trace store holds it.

    Attributes:
        id: Its place in the file, from 1 (the order events were published in).
        source: What published it (``"mind"``, ``"network"``, ...).
        kind: The event's kind, such as ``"memory_written"``.
        step: Its step (``None`` in real time).
        time: When, in epoch seconds.
        subject: What it is about (a codelet's or memory's name), or ``None``.
        data: Its own fields, as JSON data.
    """

    id: int
    source: str
    kind: str
    step: int | None
    time: float
    subject: str | None
    data: dict[str, Any]


class TraceReader(Closing):
    """A trace store opened for reading (read-only: the file is never changed).

    Args:
        path: The SQLite file a :class:`TraceRecorder` wrote.

    Raises:
        FileFormatError: no such file, not a trace store, or a newer schema version.
    """

    LEVELS = LEVELS
    """The kind of the rows that hold a codelet's activation and threshold."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise FileFormatError(f"{self.path}: no such trace store")
        self._db = sqlite3.connect(f"file:{self.path}?mode=ro", uri=True)
        self._levels: dict[str, tuple[float, float]] | None = None
        try:
            check_trace(self._db, self.path)
        except FileFormatError:
            self._db.close()
            raise

    def close(self) -> None:
        """Close the file."""
        self._db.close()

    @property
    def last_step(self) -> int | None:
        """The last step recorded (``None`` if no event has a step)."""
        (step,) = self._db.execute("SELECT MAX(step) FROM events").fetchone()
        return None if step is None else int(step)

    def events(
        self,
        *,
        step: int | None = None,
        kind: str | None = None,
        subject: str | None = None,
        source: str | None = None,
    ) -> list[RecordedEvent]:
        """The events that match every filter given, in the order they were published."""
        clauses, args = [], []
        for column, value in (("step", step), ("kind", kind), ("subject", subject)):
            if value is not None:
                clauses.append(f"{column} = ?")
                args.append(value)
        if source is not None:
            clauses.append("source = ?")
            args.append(source)
        where = f" WHERE {' AND '.join(clauses)}" if clauses else ""
        rows = self._db.execute(
            f"SELECT id, source, kind, step, time, subject, data FROM events{where} ORDER BY id",
            args,
        )
        return [_event(row) for row in rows]

    def time_span(self, source: str = "mind") -> tuple[float, float] | None:
        """When the first and the last event of ``source`` happened (``None``: none did)."""
        first, last = self._db.execute(
            "SELECT MIN(time), MAX(time) FROM events WHERE source = ?", (source,)
        ).fetchone()
        return None if first is None else (float(first), float(last))

    def events_between(self, start: float, end: float, source: str = "mind") -> list[RecordedEvent]:
        """The events of ``source`` from time ``start`` up to, not including, ``end``, in order.

        For a mind in real time, which has no steps.
        """
        rows = self._db.execute(
            "SELECT id, source, kind, step, time, subject, data FROM events "
            "WHERE source = ? AND time >= ? AND time < ? ORDER BY id",
            (source, start, end),
        )
        return [_event(row) for row in rows]

    def stepped(self, kinds: Sequence[str], source: str = "mind") -> Iterator[RecordedEvent]:
        """The events of ``kinds`` that have a step, step by step (in each, as published).

        Read as they are wanted, so that a long recording is gone through in little memory.
        """
        marks = ", ".join("?" for _ in kinds)
        rows = self._db.execute(
            "SELECT id, source, kind, step, time, subject, data FROM events "
            f"WHERE source = ? AND step IS NOT NULL AND kind IN ({marks}) ORDER BY step, id",
            (source, *kinds),
        )
        return (_event(row) for row in rows)

    def write_before(self, memory: str, end: float) -> RecordedEvent | None:
        """The last write to ``memory`` before time ``end`` (``None``: none was recorded)."""
        row = self._db.execute(
            "SELECT id, source, kind, step, time, subject, data FROM events "
            "WHERE kind = 'memory_written' AND subject = ? AND time < ? "
            "ORDER BY id DESC LIMIT 1",
            (memory, end),
        ).fetchone()
        return None if row is None else _event(row)

    def snapshots(self, source: str = "mind") -> list[tuple[int | None, dict[str, Any]]]:
        """The snapshots kept (step, data), in the order they were taken."""
        rows = self._db.execute(
            "SELECT step, data FROM snapshots WHERE source = ? ORDER BY id", (source,)
        )
        return [(step, json.loads(data)) for step, data in rows]

    def has_kind(self, kind: str) -> bool:
        """Whether any event of ``kind`` was recorded."""
        row = self._db.execute("SELECT 1 FROM events WHERE kind = ? LIMIT 1", (kind,)).fetchone()
        return row is not None

    def write_at(self, memory: str, step: int) -> RecordedEvent | None:
        """The last write to ``memory`` at or before ``step`` (``None``: none was recorded)."""
        row = self._db.execute(
            "SELECT id, source, kind, step, time, subject, data FROM events "
            "WHERE kind = 'memory_written' AND subject = ? AND step <= ? "
            "ORDER BY step DESC, id DESC LIMIT 1",  # the index's own order: no sort
            (memory, step),
        ).fetchone()
        return None if row is None else _event(row)

    def levels_at(self, codelet: str, step: int) -> tuple[float, float] | None:
        """``codelet``'s activation and threshold at the end of ``step``.

        The last levels recorded by then, else the first snapshot's; ``None`` when the trace
        knows none (a recording without levels, of a mind in real time, or another codelet).
        """
        row = self._db.execute(
            "SELECT data FROM events WHERE kind = ? AND subject = ? AND step <= ? "
            "ORDER BY step DESC, id DESC LIMIT 1",  # the index's own order: no sort
            (LEVELS, codelet, step),
        ).fetchone()
        if row is not None:
            data = json.loads(row[0])
            return float(data["activation"]), float(data["threshold"])
        return self._first_levels().get(codelet)

    def _first_levels(self) -> dict[str, tuple[float, float]]:
        """Each codelet's levels in the first snapshot (read once: it can be large)."""
        if self._levels is None:
            self._levels = {}
            for entry in next(iter(self.snapshots()), (None, {}))[1].get("codelets", []):
                if "name" in entry and "activation" in entry and "threshold" in entry:
                    levels = float(entry["activation"]), float(entry["threshold"])
                    self._levels.setdefault(entry["name"], levels)
        return self._levels

    def value_at(self, memory: str, step: int) -> Any:
        """The value ``memory`` held at the end of ``step`` (as JSON data).

        Before its first recorded write, the value of the first snapshot.

        Raises:
            WiringError: the trace knows nothing of ``memory`` by then.
        """
        write = self.write_at(memory, step)
        if write is not None:
            return write.data["value"]
        for taken_at, snapshot in self.snapshots():
            if taken_at is None or taken_at <= step:
                for entry in snapshot.get("memories", []):
                    if entry.get("name") == memory:
                        return entry.get("info")
        raise WiringError(f"{self.path}: no value of memory {memory!r} is recorded by step {step}")

    def writer_at(self, memory: str, step: int) -> str | None:
        """The codelet whose turn wrote the value ``memory`` held at the end of ``step``."""
        write = self.write_at(memory, step)
        return None if write is None else write.data["writer"]

    def selections(self, behavior: str) -> list[int]:
        """Every step at which a behavior network selected ``behavior`` (or, extended, ran it)."""
        rows = self._db.execute(  # json_each reads a name and a list of names alike
            "SELECT step FROM events WHERE kind = 'network_stepped' AND EXISTS "
            "(SELECT 1 FROM json_each(data, '$.selected') WHERE json_each.value = ?) ORDER BY id",
            (behavior,),
        )
        return [int(step) for (step,) in rows]

    def first_above_theta(self, behavior: str) -> int | None:
        """The first step at which ``behavior``'s activation reached θ_now (``None``: never).

        The activation compared is the one the selection saw (scaled, before the winner's
        reset), against the θ_now of that selection.
        """
        rows = self._db.execute(
            "SELECT step, data FROM events WHERE kind = 'network_stepped' ORDER BY id"
        )
        for step, data in rows:
            result = json.loads(data)
            names = result["names"]
            if behavior not in names:
                raise WiringError(f"{self.path}: the network has no behavior {behavior!r}")
            if result["terms"]["scaled"][names.index(behavior)] >= result["theta_before"]:
                return int(step)
        return None


def _event(row: tuple[Any, ...]) -> RecordedEvent:
    event_id, source, kind, step, when, subject, data = row
    return RecordedEvent(event_id, source, kind, step, when, subject, json.loads(data))
