"""Recording a run: every event of a mind (and of whatever else publishes) into SQLite.

The subscriber turns each event into a row at once (its value as it is then), in the thread
that published it. Rows are written in one transaction per batch: by a background thread once
per flush interval, or, when a mind publishes fast, by the publishing thread itself each
:data:`BATCH` rows (so memory stays bounded, and no thread waits on another for the
interpreter's lock). The file is in write-ahead-log mode: a process killed outright loses at
most the rows not yet written; what was committed before stays whole.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from collections import deque
from pathlib import Path
from typing import TYPE_CHECKING, Any

from triune._checks import finite, whole
from triune._closing import Closing
from triune._files import check_output
from triune.core import Codelet, CodeletFailed, Event, EventBus, StepEnded
from triune.errors import StateError
from triune.trace._schema import (
    FORMAT,
    INDEXES,
    LEVELS,
    SCHEMA,
    SCHEMA_VERSION,
    TIME_INDEX,
    check_trace,
)

if TYPE_CHECKING:
    from triune.core import Mind

Row = tuple[str, str, int | None, float, str | None, str]

BATCH = 20_000
"""Rows the publishing thread writes itself, without waiting for the flush interval."""


class TraceRecorder(Closing):
    """Writes the events of one or more event buses to a trace store file.

    Args:
        path: The SQLite file; an older trace there is replaced, any other file is refused.
        flush_interval: Seconds between two writes of a slow mind's rows (at most this much
            is lost when the process is killed).
        every: Record only the events of every ``every``-th step (and every failure, and
            every event of a real-time mind, which has no step): for minds that publish
            faster than the store writes.

    Raises:
        FileFormatError: ``path`` holds a file that is not a trace store.
        ValidationError: a bad interval or sampling.

    Examples:
        >>> import tempfile, pathlib
        >>> from triune import Mind
        >>> mind = Mind()
        >>> path = pathlib.Path(tempfile.mkdtemp()) / "run.sqlite"
        >>> with TraceRecorder(path) as recorder:
        ...     recorder.follow(mind.events)
        ...     mind.run(3)
        >>> from triune.trace import TraceReader
        >>> TraceReader(path).last_step
        3
    """

    def __init__(self, path: str | Path, *, flush_interval: float = 1.0, every: int = 1) -> None:
        self.path = Path(path)
        self.flush_interval = finite(
            flush_interval, "trace recorder", "flush_interval", 0.0, 3600.0, above=True
        )
        self.every = whole(every, "trace recorder", "every", 1)
        check_output(str(self.path))
        _replace_trace(self.path)
        self._rows: deque[Row] = deque()
        self._snapshots: deque[tuple[str, int | None, str]] = deque()
        self._write_lock = threading.Lock()
        self._stop = threading.Event()
        self._unsubscribe: list[Any] = []
        self._error: sqlite3.Error | None = None
        self.recorded = 0
        """How many events were written to the file so far."""
        self._db = _create(self.path)
        self._thread = threading.Thread(target=self._write_loop, name="triune:trace", daemon=True)
        self._thread.start()

    @classmethod
    def of_mind(cls, path: str | Path, mind: Mind, **options: Any) -> TraceRecorder:
        """A recorder of ``mind``: its snapshot now (the values before any write), then its events.

        Args:
            path: The trace store file.
            mind: The mind.
            **options: ``flush_interval``, ``every``.
        """
        recorder = cls(path, **options)
        recorder.snapshot(mind.snapshot(), mind.step_count)
        recorder.follow(mind.events)
        recorder.follow_levels(mind)
        return recorder

    def follow_levels(self, mind: Mind, source: str = "mind") -> None:
        """Record every codelet's activation and threshold at the end of each step they changed in.

        A row of kind ``codelet_levels`` per codelet whose levels differ from the last ones
        recorded (the mind's snapshot holds them before), with ``activation`` and
        ``threshold``: a replay shows them at any step. Steps left out by ``every`` are left
        out here too; a mind in real time has no steps, and no such rows.
        """
        every = self.every
        rows = self._rows
        shown = {c.name: (c.activation, c.threshold) for c in mind.codelets}
        last: list[Any] = [None]  # the codelets and their levels at the last step recorded

        def ended(event: Event) -> None:
            step = event.step
            if step is None or (every > 1 and step % every):
                return
            codelets = mind.codelets
            activations, thresholds = Codelet.levels_of(codelets)
            now = (codelets, activations, thresholds)
            if now == last[0]:  # the commonest: nothing changed, seen at C speed
                return
            last[0] = now
            for c, a, t in zip(codelets, activations, thresholds, strict=True):
                name = c.name
                if shown.get(name) != (a, t):
                    shown[name] = (a, t)
                    data = json.dumps({"activation": a, "threshold": t})
                    rows.append((source, LEVELS, step, event.time, name, data))

        self._unsubscribe.append(mind.events.subscribe(ended, [StepEnded]))

    def follow(self, bus: EventBus, source: str = "mind") -> None:
        """Record every event ``bus`` publishes from now on, under ``source``."""
        every = self.every
        rows = self._rows
        flush = self._flush

        def heard(event: Event) -> None:
            step = event.step
            if every > 1 and step is not None and step % every and type(event) is not CodeletFailed:
                return
            rows.append((source, event.kind, step, event.time, event.subject, event.record_json()))
            if len(rows) >= BATCH:
                flush()

        self._unsubscribe.append(bus.subscribe(heard))

    def snapshot(self, data: dict[str, Any], step: int | None, source: str = "mind") -> None:
        """Keep a snapshot (such as ``Mind.snapshot()``): the values before any write."""
        self._snapshots.append((source, step, json.dumps(data)))

    def close(self) -> None:
        """Stop recording, write what is left, index the file and close it; idempotent.

        Raises:
            StateError: the file could not be written (the run itself went on).
        """
        for unsubscribe in self._unsubscribe:
            unsubscribe()
        self._unsubscribe = []
        if self._stop.is_set():
            return
        self._stop.set()
        self._thread.join()
        self._flush()
        try:
            with self._write_lock:
                if self._error is None:
                    self._db.executescript(INDEXES)
                    if self._db.execute(
                        "SELECT 1 FROM events WHERE step IS NULL LIMIT 1"
                    ).fetchone():
                        self._db.execute(TIME_INDEX)
                    self._db.execute("PRAGMA journal_mode = DELETE")  # one file to hand on
        except sqlite3.Error as exc:
            self._error = exc
        finally:
            self._db.close()
        if self._error is not None:
            error, self._error = self._error, None
            raise StateError(f"{self.path}: the trace could not be written: {error}") from error

    def _write_loop(self) -> None:
        while not self._stop.wait(self.flush_interval):
            self._flush()

    def _flush(self) -> None:
        with self._write_lock:
            queue = self._rows
            rows = [queue.popleft() for _ in range(len(queue))]  # each pop atomic: none lost
            waiting = self._snapshots
            snapshots = [waiting.popleft() for _ in range(len(waiting))]
            if self._error is not None or not (rows or snapshots):
                return
            try:
                with self._db:
                    self._db.executemany(
                        "INSERT INTO snapshots (source, step, data) VALUES (?, ?, ?)", snapshots
                    )
                    self._db.executemany(
                        "INSERT INTO events (source, kind, step, time, subject, data) "
                        "VALUES (?, ?, ?, ?, ?, ?)",
                        rows,
                    )
            except sqlite3.Error as exc:
                self._error = exc  # said by close(); the run goes on
                return
            self.recorded += len(rows)


def _create(path: Path) -> sqlite3.Connection:
    """A new trace store file, in write-ahead-log mode, with its schema and format mark."""
    db = sqlite3.connect(path, check_same_thread=False)
    try:
        db.execute("PRAGMA journal_mode = WAL")  # a killed writer loses no commit
        db.execute("PRAGMA synchronous = NORMAL")
        db.executescript(SCHEMA)
        db.executemany(
            "INSERT INTO meta VALUES (?, ?)",
            [
                ("format", FORMAT),
                ("schema_version", str(SCHEMA_VERSION)),
                ("created", str(time.time())),
            ],
        )
        db.commit()
    except sqlite3.Error:
        db.close()
        raise
    return db


def _replace_trace(path: Path) -> None:
    """Remove an older trace at ``path``; refuse to touch any other file."""
    if not path.exists():
        return
    connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        check_trace(connection, path)
    finally:
        connection.close()
    path.unlink()
