"""Recording a run: every event of a mind (and of whatever else publishes) into SQLite.

The subscriber turns each event into a row at once (its value as it is then), in the thread
that published it; a background thread writes the rows in one transaction per flush interval.
A process killed outright loses at most the rows of the last interval: what was committed
before stays whole (SQLite's journal sees to it).
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from collections import deque
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any

from triune._checks import finite, whole
from triune._files import check_output
from triune.core._events import CodeletFailed, Event, EventBus
from triune.core._trace_schema import FORMAT, INDEXES, SCHEMA, SCHEMA_VERSION, check_trace
from triune.errors import StateError

if TYPE_CHECKING:
    from triune.core._mind import Mind

Row = tuple[str, str, int | None, float, str | None, str]

_ENCODER = json.JSONEncoder(separators=(",", ":"), check_circular=False)
"""One encoder for every row: ``json.dumps`` with options builds a new one at each call."""


class TraceRecorder:
    """Writes the events of one or more event buses to a trace store file.

    Args:
        path: The SQLite file; an older trace there is replaced, any other file is refused.
        flush_interval: Seconds between two writes to the file (at most this much is lost
            when the process is killed).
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
        >>> from triune.core import TraceReader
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
        self._snapshots: list[tuple[str, int | None, str]] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._unsubscribe: list[Any] = []
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self.recorded = 0
        """How many events were written to the file so far."""
        self._thread = threading.Thread(target=self._write_loop, name="triune:trace", daemon=True)
        self._thread.start()
        self._ready.wait()
        if self._error is not None:
            raise self._error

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
        return recorder

    def follow(self, bus: EventBus, source: str = "mind") -> None:
        """Record every event ``bus`` publishes from now on, under ``source``."""
        every = self.every
        rows = self._rows

        encode = _ENCODER.encode

        def heard(event: Event) -> None:
            step = event.step
            if every > 1 and step is not None and step % every and type(event) is not CodeletFailed:
                return
            record = event.record()
            data = encode(record) if record else "{}"
            rows.append((source, event.kind, step, event.time, event.subject, data))

        self._unsubscribe.append(bus.subscribe(heard))

    def snapshot(self, data: dict[str, Any], step: int | None, source: str = "mind") -> None:
        """Keep a snapshot (such as ``Mind.snapshot()``): the values before any write."""
        with self._lock:
            self._snapshots.append((source, step, json.dumps(data)))

    def close(self) -> None:
        """Stop recording, write what is left, and close the file; idempotent."""
        for unsubscribe in self._unsubscribe:
            unsubscribe()
        self._unsubscribe = []
        self._stop.set()
        self._thread.join()
        if self._error is not None:
            error, self._error = self._error, None
            raise StateError(f"{self.path}: the trace could not be written: {error}") from error

    def __enter__(self) -> TraceRecorder:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        value: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def _write_loop(self) -> None:
        try:
            connection = sqlite3.connect(self.path)
            connection.execute("PRAGMA journal_mode = WAL")  # a killed writer loses no commit
            connection.execute("PRAGMA synchronous = NORMAL")
            connection.executescript(SCHEMA)
            connection.executemany(
                "INSERT INTO meta VALUES (?, ?)",
                [
                    ("format", FORMAT),
                    ("schema_version", str(SCHEMA_VERSION)),
                    ("created", str(time.time())),
                ],
            )
            connection.commit()
        except (sqlite3.Error, OSError) as exc:
            self._error = exc
            self._ready.set()
            return
        self._ready.set()
        try:
            while not self._stop.wait(self.flush_interval):
                self._flush(connection)
            self._flush(connection)
            connection.executescript(INDEXES)
            connection.execute("PRAGMA journal_mode = DELETE")  # one file to hand on
        except (sqlite3.Error, OSError) as exc:
            self._error = exc
        finally:
            connection.close()

    def _flush(self, connection: sqlite3.Connection) -> None:
        queue = self._rows
        rows = [queue.popleft() for _ in range(len(queue))]  # each pop atomic: none is lost
        with self._lock:
            snapshots, self._snapshots = self._snapshots, []
        if not rows and not snapshots:
            return
        with connection:
            connection.executemany(
                "INSERT INTO snapshots (source, step, data) VALUES (?, ?, ?)", snapshots
            )
            connection.executemany(
                "INSERT INTO events (source, kind, step, time, subject, data) "
                "VALUES (?, ?, ?, ?, ?, ?)",
                rows,
            )
        self.recorded += len(rows)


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
