"""The trace store: a run recorded in SQLite, read back, and kept whole through a crash."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from triune import Mind, codelet
from triune.assistive.agent import EngineSuggestionAgent
from triune.errors import FileFormatError, ValidationError, WiringError
from triune.trace import TraceReader, TraceRecorder

EVENTS_PER_STEP = 4  # step begun, memory written, codelet ran, step ended


def counter(seed: int = 0) -> Mind:
    mind = Mind(seed=seed)
    mind.create_memory_object("x", 10)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
    return mind


def test_a_recorded_run_answers_what_each_memory_held_and_who_wrote_it(tmp_path: Path) -> None:
    mind = counter()
    path = tmp_path / "run.sqlite"
    with TraceRecorder.of_mind(path, mind):
        mind.run(6)
    with TraceReader(path) as trace:
        assert trace.last_step == 6
        assert [trace.value_at("x", t) for t in range(7)] == [10, 11, 12, 13, 14, 15, 16]
        assert trace.writer_at("x", 3) == "inc" and trace.writer_at("x", 0) is None
        kinds = [(e.kind, e.subject) for e in trace.events(step=2)]
        assert kinds == [
            ("step_begun", None),
            ("memory_written", "x"),
            ("codelet_ran", "inc"),
            ("step_ended", None),
        ]
        write = trace.write_at("x", 4)
        assert write is not None and write.data["version"] == 4 and write.source == "mind"
        with pytest.raises(WiringError, match="no value of memory 'y'"):
            trace.value_at("y", 3)


def test_a_recorded_run_answers_a_codelets_levels_at_any_step(tmp_path: Path) -> None:
    from triune import Codelet

    class Rising(Codelet):
        """Its activation is a tenth of its turns, up to 0.3; it never changes its threshold."""

        def calculate_activation(self) -> float:
            return min(0.3, round(0.1 * (self.proc_count + 1), 1))

        def proc(self) -> None:
            pass

    mind = Mind(seed=0)
    mind.insert_codelet(Rising("rising", threshold=0.05))
    trace = tmp_path / "run.sqlite"
    with TraceRecorder.of_mind(trace, mind):
        mind.run(5)
    with TraceReader(trace) as reader:
        rows = reader.events(kind="codelet_levels", subject="rising")
        # levels 0.1, 0.2, 0.3 at steps 1, 2, 3; steps 4 and 5 change nothing: no row
        assert [(r.step, r.data["activation"]) for r in rows] == [(1, 0.1), (2, 0.2), (3, 0.3)]
        assert reader.levels_at("rising", 0) == (0.0, 0.05)  # the snapshot's, before
        assert reader.levels_at("rising", 2) == (0.2, 0.05)
        assert reader.levels_at("rising", 5) == (0.3, 0.05)
        assert reader.levels_at("nobody", 3) is None
    with sqlite3.connect(trace) as db:  # every event has a step: no index by time is made
        indexes = {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
    assert "events_by_step" in indexes and "events_by_time" not in indexes


def test_a_network_run_answers_when_a_behavior_was_selected(tmp_path: Path) -> None:
    # At HALL1 with nothing else the three DO behaviors there gain 1/180 a step and first
    # reach θ_now = 0.9^t at t = 21 (tests/assistive/test_dynamics.py derives it); they are
    # tied and WATER, declared first, wins.
    agent = EngineSuggestionAgent()
    agent.controller.at("HALL1")
    path = tmp_path / "net.sqlite"
    with TraceRecorder(path) as recorder:
        recorder.follow(agent.network.events, source="network")
        agent.run(30)
    made = [s["step"] for s in agent.suggestions if s["behavior"] == "DO_WATER_AT_HALL1"]
    with TraceReader(path) as trace:
        assert trace.selections("DO_WATER_AT_HALL1") == made and made[0] == 21
        assert trace.first_above_theta("DO_WATER_AT_HALL1") == 21
        assert trace.first_above_theta("DO_TV_AT_ROOM2") is None
        step = trace.events(kind="network_stepped", step=21)[0].data
        assert step["selected"] == "DO_WATER_AT_HALL1" and step["theta_before"] == pytest.approx(
            0.9**21
        )
        with pytest.raises(WiringError, match="no behavior 'FLY'"):
            trace.first_above_theta("FLY")


def test_sampling_keeps_every_kth_step_and_every_failure(tmp_path: Path) -> None:
    mind = counter()

    @codelet(name="boom")
    def boom() -> None:
        raise ValueError("boom")

    mind.insert_codelet(boom)
    path = tmp_path / "sampled.sqlite"
    with TraceRecorder(path, every=3) as recorder:
        recorder.follow(mind.events)
        mind.run(7)
    with TraceReader(path) as trace:
        steps = {e.step for e in trace.events() if e.kind != "codelet_failed"}
        assert steps == {3, 6}
        assert [e.step for e in trace.events(kind="codelet_failed")] == list(range(1, 8))
    with pytest.raises(ValidationError, match="every must be a whole number >= 1"):
        TraceRecorder(tmp_path / "x.sqlite", every=0)


def test_foreign_and_newer_files_are_refused_and_left_alone(tmp_path: Path) -> None:
    text = tmp_path / "notes.sqlite"
    text.write_text("my notes\n")
    with pytest.raises(FileFormatError, match=r"notes\.sqlite: not a triune trace store"):
        TraceReader(text)
    with pytest.raises(FileFormatError, match="not a triune trace store"):
        TraceRecorder(text)
    assert text.read_text() == "my notes\n"
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE meta (key TEXT, value TEXT)")
    db.close()
    with pytest.raises(FileFormatError, match="no triune-trace format mark"):
        TraceReader(other)
    newer = tmp_path / "newer.sqlite"
    mind = counter()
    with TraceRecorder.of_mind(newer, mind):
        mind.run(1)
    with sqlite3.connect(newer) as db:
        db.execute("UPDATE meta SET value = '2' WHERE key = 'schema_version'")
    db.close()
    with pytest.raises(FileFormatError, match="schema version 2 is newer than this triune reads"):
        TraceReader(newer)
    with pytest.raises(FileFormatError, match="no such trace store"):
        TraceReader(tmp_path / "missing.sqlite")


def test_recording_again_replaces_an_older_trace(tmp_path: Path) -> None:
    path = tmp_path / "run.sqlite"
    for steps in (5, 2):
        mind = counter()
        with TraceRecorder.of_mind(path, mind):
            mind.run(steps)
    with TraceReader(path) as trace:
        assert trace.last_step == 2


CHILD = """
import sys
from triune import Mind, codelet
from triune.trace import TraceRecorder

mind = Mind()
mind.create_memory_object("x", 0)
mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
TraceRecorder.of_mind(sys.argv[1], mind, flush_interval=0.02)
while True:
    mind.run(50)
"""


def test_a_run_killed_outright_leaves_a_file_with_every_flushed_step(tmp_path: Path) -> None:
    path = tmp_path / "killed.sqlite"
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    child = subprocess.Popen([sys.executable, str(script), str(path)])
    try:
        deadline = time.monotonic() + 60  # a watchdog, not a timing: the wait ends far sooner
        while time.monotonic() < deadline:
            if path.exists():
                try:
                    with TraceReader(path) as trace:
                        if (trace.last_step or 0) >= 500:
                            break
                except (FileFormatError, sqlite3.Error):
                    pass  # not written far enough yet
            time.sleep(0.02)
        else:
            pytest.fail("the recording child wrote nothing within a minute")
    finally:
        os.kill(child.pid, signal.SIGKILL)
        child.wait()
    assert child.returncode == -signal.SIGKILL
    with TraceReader(path) as trace:
        last = trace.last_step
        assert last is not None and last >= 500
        per_step: dict[int, int] = {}
        for event in trace.events():
            assert event.step is not None
            per_step[event.step] = per_step.get(event.step, 0) + 1
        assert sorted(per_step) == list(range(1, last + 1))  # no step missing before the end
        assert all(per_step[t] == EVENTS_PER_STEP for t in range(1, last))  # each one whole
        assert [trace.value_at("x", t) for t in (1, 250, last - 1)] == [1, 250, last - 1]
