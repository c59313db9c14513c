"""SqliteStore: memories that outlive the process, and processes that share a file."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from triune import Mind, codelet
from triune.core import MemoryObject
from triune.errors import FileFormatError, ValidationError
from triune.stores import PersistentMemoryObject, SqliteStore


def test_a_mind_restarted_on_the_file_goes_on_with_the_same_values_and_versions(
    tmp_path: Path,
) -> None:
    path = tmp_path / "memory.sqlite"
    for expected in (3, 6):
        with SqliteStore(path) as store:
            mind = Mind(store=store)
            x = mind.create_memory_object("x", 0, evaluation=0.5)
            mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda v: v + 1))
            mind.run(3)
            assert (x.info, x.version) == (expected, expected)
    with SqliteStore(path) as store:
        assert store.stored_names() == ["x"]
        again = Mind(store=store).create_memory_object("x", "ignored")
        assert (again.info, again.version, again.evaluation) == (6, 6, 0.5)


def test_share_keeps_only_the_named_memories_in_the_file(tmp_path: Path) -> None:
    path = tmp_path / "memory.sqlite"
    with SqliteStore(path, share=["kept"]) as store:
        mind = Mind(store=store)
        kept = mind.create_memory_object("kept", 1)
        scratch = mind.create_memory_object("scratch", np.zeros(2))  # not JSON: fine in process
        assert isinstance(kept, PersistentMemoryObject)
        assert type(scratch) is MemoryObject
        assert store.stored_names() == ["kept"]
        with pytest.raises(ValidationError, match="memory 'kept': a shared memory's info must"):
            kept.set(float("nan"))
        assert kept.info == 1 and kept.version == 0  # nothing written


def test_a_restored_state_is_written_to_the_file(tmp_path: Path) -> None:
    path = tmp_path / "memory.sqlite"
    with SqliteStore(path) as store:
        mind = Mind(store=store)
        x = mind.create_memory_object("x", 0)
        saved = mind.state()
        x.set(41)
        mind.restore(saved)
        assert (x.info, x.version) == (0, 0)
    with SqliteStore(path) as store:
        assert Mind(store=store).create_memory_object("x", None).version == 0


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"not a database at all, just text\n" * 40, "not a triune memory store"),
        (None, "no triune-memory-store format mark"),
        ("newer", "schema version '2' is not one this triune reads"),
        ("bad info", "memory 'x': info is not JSON"),
        ("bad version", "memory 'x': version -4 is not a count"),
        ("nan", "memory 'x': info is not JSON: NaN is not a finite number"),
    ],
)
def test_a_foreign_or_corrupt_file_is_refused_and_left_as_it_was(
    tmp_path: Path, content: bytes | str | None, message: str
) -> None:
    path = tmp_path / "memory.sqlite"
    if isinstance(content, bytes):
        path.write_bytes(content)
    elif content is None:
        with sqlite3.connect(path) as db:
            db.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT)")
        db.close()
    else:
        with SqliteStore(path) as store:
            Mind(store=store).create_memory_object("x", 1)
        change = {
            "newer": "UPDATE meta SET value = '2' WHERE key = 'schema_version'",
            "bad info": "UPDATE memories SET info = '{oops'",
            "bad version": "UPDATE memories SET version = -4",
            "nan": "UPDATE memories SET info = 'NaN'",
        }[content]
        with sqlite3.connect(path) as db:
            db.execute(change)
        db.close()
    before = path.read_bytes()
    with pytest.raises(FileFormatError, match=message):
        SqliteStore(path)
    assert path.read_bytes() == before


PROCESS = """
import sys, time
from triune import Mind
from triune.stores import SqliteStore

with SqliteStore(sys.argv[1], poll_interval=0.01) as store:
    mind = Mind(store=store)
    ping = mind.create_memory_object("ping", 0)
    pong = mind.create_memory_object("pong", 0)
    deadline = time.monotonic() + 30
    while ping.info < 3 and time.monotonic() < deadline:
        if ping.info > pong.info:
            pong.set(ping.info)  # answer each ping the other process writes
        time.sleep(0.005)
    pong.set(ping.info)
"""


def test_two_processes_on_one_file_see_each_others_writes(tmp_path: Path) -> None:
    path = tmp_path / "shared.sqlite"
    with SqliteStore(path, poll_interval=0.01) as store:
        mind = Mind(store=store)
        ping = mind.create_memory_object("ping", 0)
        pong = mind.create_memory_object("pong", 0)
        other = subprocess.Popen([sys.executable, "-c", textwrap.dedent(PROCESS), str(path)])
        try:
            for n in (1, 2, 3):
                ping.set(n)
                deadline = time.monotonic() + 30  # a watchdog, not a timing
                while pong.info != n and time.monotonic() < deadline:
                    time.sleep(0.005)
                assert pong.info == n
            assert other.wait(30) == 0
        finally:
            other.kill()
        assert ping.version == 3 and pong.version >= 3
