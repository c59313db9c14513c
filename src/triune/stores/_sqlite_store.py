"""A memory store in an SQLite file: memories that outlive the process, shared by processes."""

from __future__ import annotations

import json
import math
import sqlite3
import threading
from collections.abc import Callable, Collection
from pathlib import Path
from typing import Any

from triune._checks import finite
from triune._closing import Closing
from triune._limits import brief
from triune.core import Clock, InProcessStore, MemoryObject, check_evaluation
from triune.errors import FileFormatError, StoreError
from triune.stores._encoding import encode
from triune.stores._persistent_memory import PersistentMemoryObject

FORMAT = "triune-memory-store"
SCHEMA_VERSION = 1
SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE memories (
    name TEXT PRIMARY KEY,
    version INTEGER NOT NULL,
    info TEXT NOT NULL,
    evaluation REAL NOT NULL
);
"""


class SqliteStore(InProcessStore, Closing):
    """Memory objects kept in an SQLite file: a mind restarted on it goes on where it was.

    A memory object the store keeps is read from the file when it is created (creating is
    not a write: a mind restarted on the file takes up each memory's value, evaluation and
    version), and every write goes to the file before the mind sees it. Several processes
    (or stores) on one file share its memories: a write takes the next version in one
    transaction, and the others see it within ``poll_interval`` seconds (SQLite has no
    notifications: a thread looks at the file's change counter that often), calling their
    observers and waking their run-on-change codelets. Memory containers, and the memory
    objects ``share`` leaves out, stay in process.

    Args:
        path: The file; created (with its folder) if missing.
        share: Which memory objects the file keeps: names, or a test on a name (default:
            all of them).
        poll_interval: Seconds between two looks for other processes' writes.
        timeout: Seconds a write waits while another process holds the file.

    Raises:
        FileFormatError: the file is not a memory store (or is corrupt, or of a newer
            version); nothing is loaded.

    Examples:
        >>> import tempfile, pathlib
        >>> from triune import Mind
        >>> path = pathlib.Path(tempfile.mkdtemp()) / "memory.sqlite"
        >>> with SqliteStore(path) as store:
        ...     Mind(store=store).create_memory_object("visits", 0).set(1)
        >>> with SqliteStore(path) as store:
        ...     visits = Mind(store=store).create_memory_object("visits", 0)
        >>> visits.info, visits.version
        (1, 1)
    """

    def __init__(
        self,
        path: str | Path,
        *,
        share: Collection[str] | Callable[[str], bool] | None = None,
        poll_interval: float = 0.05,
        timeout: float = 5.0,
    ) -> None:
        super().__init__()
        self.path = Path(path)
        self.poll_interval = finite(
            poll_interval, "SqliteStore", "poll_interval", 0.0, 60.0, above=True
        )
        timeout = finite(timeout, "SqliteStore", "timeout", 0.0, 3600.0)
        if share is None or callable(share):
            self._shares: Callable[[str], bool] = share or (lambda _name: True)
        else:
            self._shares = set(share).__contains__
        self._db = _open(self.path, timeout)
        self._db_lock = threading.Lock()
        self._objects: dict[str, PersistentMemoryObject] = {}
        self._stop = threading.Event()
        self._seen = self._data_version()
        self._poller = threading.Thread(target=self._poll, name="triune:sqlite", daemon=True)
        self._poller.start()

    # -- memories --------------------------------------------------------------------------

    def create_object(self, name: str, info: Any, evaluation: float, clock: Clock) -> MemoryObject:
        """Take up the memory object ``name`` from the file, or put it there with ``info``.

        A name the store does not share makes a plain, in-process memory object.

        Raises:
            WiringError: the name is taken in this mind.
            ValidationError: ``info`` is not JSON that comes back the same.
            StoreError: the file could not be written.
        """
        self._check_free(name)
        if not self._shares(name):
            return super().create_object(name, info, evaluation, clock)
        encoded = encode(name, info)
        checked = check_evaluation(evaluation, name)
        with self._db_lock:
            try:
                with self._db:
                    self._db.execute(
                        "INSERT OR IGNORE INTO memories VALUES (?, 0, ?, ?)",
                        (name, encoded, checked),
                    )
                    row = self._db.execute(
                        "SELECT version, info, evaluation FROM memories WHERE name = ?", (name,)
                    ).fetchone()
            except sqlite3.Error as exc:
                raise self._failed(name, exc) from exc
        memory = PersistentMemoryObject(self, name, (int(row[0]), row[1], float(row[2])), clock)
        self._keep(memory)
        self._objects[name] = memory
        return memory

    def remove(self, name: str) -> None:
        """Forget ``name`` in this mind; the file keeps it for the next run and the others."""
        super().remove(name)
        self._objects.pop(name, None)

    def stored_names(self) -> list[str]:
        """The names of every memory object the file holds, sorted."""
        with self._db_lock:
            return [n for (n,) in self._db.execute("SELECT name FROM memories ORDER BY name")]

    # -- what the memory objects call -------------------------------------------------------

    def encode(self, name: str, info: Any) -> str:
        """``info`` as the JSON text the file keeps, or raise naming the memory."""
        return encode(name, info)

    def write(
        self, name: str, info: str | None, evaluation: float | None
    ) -> tuple[int, str, float]:
        """Write the next version of ``name`` (``None`` keeps that part); return what is stored.

        Raises:
            StoreError: the file could not be written.
        """
        with self._db_lock:
            try:
                with self._db:
                    row = self._db.execute(
                        "UPDATE memories SET version = version + 1, info = COALESCE(?, info), "
                        "evaluation = COALESCE(?, evaluation) WHERE name = ? "
                        "RETURNING version, info, evaluation",
                        (info, evaluation, name),
                    ).fetchone()
            except sqlite3.Error as exc:
                raise self._failed(name, exc) from exc
        if row is None:
            raise StoreError(f"{self.path}: memory {name!r} is gone from the file")
        return int(row[0]), row[1], float(row[2])

    def put(self, name: str, version: int, info: str, evaluation: float) -> None:
        """Store ``name`` at exactly this version (a saved state put back).

        Raises:
            StoreError: the file could not be written.
        """
        with self._db_lock:
            try:
                with self._db:
                    self._db.execute(
                        "UPDATE memories SET version = ?, info = ?, evaluation = ? WHERE name = ?",
                        (version, info, evaluation, name),
                    )
            except sqlite3.Error as exc:
                raise self._failed(name, exc) from exc

    # -- following the others --------------------------------------------------------------

    def close(self) -> None:
        """Stop following the file and close it; idempotent."""
        if self._stop.is_set():
            return
        self._stop.set()
        self._poller.join()
        with self._db_lock:
            self._db.close()

    def _data_version(self) -> int:
        with self._db_lock:
            (version,) = self._db.execute("PRAGMA data_version").fetchone()
        return int(version)

    def _poll(self) -> None:
        while not self._stop.wait(self.poll_interval):
            try:
                version = self._data_version()
                if version == self._seen:
                    continue  # nobody else wrote
                self._seen = version
                with self._db_lock:
                    rows = self._db.execute(
                        "SELECT name, version, info, evaluation FROM memories"
                    ).fetchall()
            except sqlite3.Error:
                continue  # the file is busy: look again next time
            for name, stored, info, evaluation in rows:
                memory = self._objects.get(name)
                if memory is not None and stored > memory.version:
                    memory.adopt(int(stored), info, float(evaluation))

    def _failed(self, name: str, exc: sqlite3.Error) -> StoreError:
        return StoreError(f"{self.path}: memory {name!r}: the file could not be written: {exc}")


def _open(path: Path, timeout: float) -> sqlite3.Connection:
    """The store's file, checked whole before anything is taken from it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fresh = not path.exists() or path.stat().st_size == 0
    try:
        db = sqlite3.connect(path, timeout=timeout, check_same_thread=False)
    except sqlite3.Error as exc:
        raise FileFormatError(f"{path}: cannot open the memory store: {exc}") from None
    try:
        if fresh:
            db.execute("PRAGMA journal_mode = WAL")  # readers and one writer at once
            with db:
                db.executescript(SCHEMA)
                db.executemany(
                    "INSERT INTO meta VALUES (?, ?)",
                    [("format", FORMAT), ("schema_version", str(SCHEMA_VERSION))],
                )
        else:
            _check(db, path)
    except sqlite3.DatabaseError as exc:
        db.close()
        raise FileFormatError(f"{path}: not a triune memory store ({exc})") from None
    except FileFormatError:
        db.close()
        raise
    return db


def _check(db: sqlite3.Connection, path: Path) -> None:
    meta = dict(db.execute("SELECT key, value FROM meta").fetchall())
    if meta.get("format") != FORMAT:
        raise FileFormatError(f"{path}: not a triune memory store (no {FORMAT} format mark)")
    version = str(meta.get("schema_version", ""))
    if not version.isdigit() or int(version) > SCHEMA_VERSION:
        raise FileFormatError(
            f"{path}: memory store schema version {brief(version)} is not one this triune "
            f"reads ({SCHEMA_VERSION})"
        )
    for name, stored, info, evaluation in db.execute(
        "SELECT name, version, info, evaluation FROM memories"
    ):
        where = f"{path}: memory {brief(name)}"
        if type(stored) is not int or stored < 0:
            raise FileFormatError(f"{where}: version {brief(stored)} is not a count")
        if type(evaluation) not in (int, float) or not math.isfinite(evaluation):
            raise FileFormatError(f"{where}: evaluation {brief(evaluation)} is not a number")
        try:
            json.loads(info, parse_constant=_refuse)
        except (TypeError, ValueError) as exc:
            raise FileFormatError(f"{where}: info is not JSON: {exc}") from None


def _refuse(constant: str) -> None:
    raise ValueError(f"{constant} is not a finite number")
