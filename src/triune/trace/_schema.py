"""The trace store's file: an SQLite database of recorded events, its schema and its version."""

from __future__ import annotations

import sqlite3
from pathlib import Path

from triune.errors import FileFormatError

FORMAT = "triune-trace"
SCHEMA_VERSION = 1
"""The version of the schema this triune writes and reads."""

SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE events (
    id INTEGER PRIMARY KEY,
    source TEXT NOT NULL,
    kind TEXT NOT NULL,
    step INTEGER,
    time REAL NOT NULL,
    subject TEXT,
    data TEXT NOT NULL
);
CREATE TABLE snapshots (
    id INTEGER PRIMARY KEY,
    source TEXT NOT NULL,
    step INTEGER,
    data TEXT NOT NULL
);
"""

LEVELS = "codelet_levels"
"""The kind of the rows a recorder writes of a codelet's activation and threshold (not an
event: the recorder reads them off the mind at the end of a step)."""

INDEXES = """
CREATE INDEX IF NOT EXISTS events_by_subject ON events (kind, subject, step);
CREATE INDEX IF NOT EXISTS events_by_step ON events (step);
"""
"""Made when recording ends: a file cut short by a crash reads the same, only slower."""

TIME_INDEX = "CREATE INDEX IF NOT EXISTS events_by_time ON events (time)"
"""Made when recording ends, only if some event has no step (a mind in real time), which a
replay looks up by time."""


def check_trace(connection: sqlite3.Connection, path: str | Path) -> None:
    """Refuse a file that is not a trace store of a version this triune reads.

    Raises:
        FileFormatError: not an SQLite database, not a triune trace, or of a newer schema
            version; the message names the file.
    """
    try:
        rows = dict(connection.execute("SELECT key, value FROM meta").fetchall())
    except sqlite3.DatabaseError as exc:
        raise FileFormatError(f"{path}: not a triune trace store ({exc})") from None
    if rows.get("format") != FORMAT:
        raise FileFormatError(f"{path}: not a triune trace store (no {FORMAT} format mark)")
    version = rows.get("schema_version", "")
    if not version.isdigit():
        raise FileFormatError(f"{path}: schema_version: {version[:60]!r} is not a version")
    if int(version) > SCHEMA_VERSION:
        raise FileFormatError(
            f"{path}: trace store schema version {version} is newer than this triune reads "
            f"({SCHEMA_VERSION}); upgrade triune to read it"
        )
