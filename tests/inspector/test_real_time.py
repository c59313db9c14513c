"""The inspector on a mind in real time: its events grouped into ticks, run and pause."""

from __future__ import annotations

import sqlite3
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from tests.inspector.test_inspector import MIND_FILE, get, post, triune
from triune import Mind, codelet
from triune.inspector import InspectorServer, Running, TickLog

pytest.importorskip("starlette")

NEVER = 3600.0  # a tick so long that only end_tick() ends one


def ticking_mind() -> Mind:
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["x"], name="inc", period=0.01)(lambda v: v + 1)
    )
    return mind


def end_tick(server: InspectorServer) -> int | None:
    assert isinstance(server.log, TickLog)
    return server.log.end_tick()


def wait_for(condition: Callable[[], bool], seconds: float = 10.0) -> None:
    """A watchdog, not a timing: wait until ``condition`` holds, failing after ``seconds``."""
    deadline = time.monotonic() + seconds
    while not condition():
        assert time.monotonic() < deadline, "the condition never held"
        time.sleep(0.01)


def test_a_tick_holds_each_codelets_last_turn_and_each_memorys_last_write() -> None:
    mind = ticking_mind()
    log = TickLog(mind, period=NEVER)
    try:
        with mind.running():
            wait_for(lambda: mind.memory("x").info >= 3)
        x = mind.memory("x")
        assert log.end_tick() == 1
        tick = log.at(1)
        assert tick is not None and tick["step"] == 1
        assert tick["outcomes"] == {"inc": "ran"} and tick["seconds"]["inc"] >= 0.0
        assert tick["writes"]["x"] == {"value": x.info, "version": x.version, "writer": "inc"}
        assert tick["activations"] == {"inc": [0.0, 0.0]}
        assert log.end_tick() is None  # nothing happened since: no tick is kept
        assert log.kept() == (1, 1)
    finally:
        log.close()


def test_ticks_end_by_themselves_while_the_mind_runs() -> None:
    mind = ticking_mind()
    log = TickLog(mind, period=0.05)
    try:
        with mind.running():
            wait_for(lambda: (log.last_step() or 0) >= 3)
        values = [log.at(t)["writes"]["x"]["value"] for t in (1, 2, 3)]  # type: ignore[index]
        assert values == sorted(values) and len(set(values)) == 3
        times = [log.at(t)["time"] for t in (1, 2, 3)]  # type: ignore[index]
        assert times == sorted(times)
    finally:
        log.close()


def test_the_server_runs_and_pauses_a_real_time_mind_and_refuses_steps() -> None:
    mind = ticking_mind()
    with InspectorServer(mind, running=Running(real_time=True, tick=NEVER)) as server:
        code, status = get(server.url + "status", server.token)
        assert code == 200 and status["mode"] == "real_time" and not status["running"]
        code, status = post(server.url + "control/run", server.token)
        assert code == 200 and status["running"] and mind.mode == "real_time"
        wait_for(lambda: mind.memory("x").info >= 2)
        code, status = post(server.url + "control/pause", server.token)
        assert code == 200 and not status["running"] and mind.mode == "stepped"
        code, refusal = post(server.url + "control/step", server.token)
        assert code == 409 and "no single steps" in refusal["error"]
        code, refusal = post(server.url + "speed/5", server.token)
        assert code == 409 and "own periods" in refusal["error"]
        assert end_tick(server) == 1
        code, tick = get(server.url + "steps/1", server.token)
        assert code == 200 and tick["values"]["x"]["value"] == mind.memory("x").info
        assert get(server.url + "status", server.token)[1]["step"] == 1


def test_the_command_inspects_in_real_time(tmp_path: Path) -> None:
    target = tmp_path / "my_mind.py"
    target.write_text(MIND_FILE)
    command = ["inspect", f"{target}:build", "--port", "0"]
    done = triune(*command, "--real-time", "--run", "--duration", "1", "--tick", "0.05")
    assert done.returncode == 0, done.stderr
    ticks = int(done.stdout.strip().splitlines()[-1].split()[0])
    assert ticks >= 1 and done.stdout.strip().endswith("ticks of 0.05 s")
    for extra, said in (
        (["--steps", "3"], "--steps counts steps"),
        (["--tick", "0"], "--tick must be from 0.001 to 3600 seconds"),
    ):
        refused = triune(*command, "--real-time", *extra)
        assert refused.returncode == 2 and said in refused.stderr
        assert len(refused.stderr.strip().splitlines()) == 1


def test_a_recording_in_real_time_is_replayed_tick_by_tick(tmp_path: Path) -> None:
    from triune.inspector import ReplayServer
    from triune.trace import TraceRecorder

    mind = ticking_mind()
    trace = tmp_path / "run.sqlite"
    with TraceRecorder.of_mind(trace, mind), mind.running():
        wait_for(lambda: mind.memory("x").info >= 5)
    final = mind.memory("x")
    with sqlite3.connect(trace) as db:  # looked up by time: indexed so when recording ends
        indexes = {row[0] for row in db.execute("SELECT name FROM sqlite_master")}
    assert "events_by_time" in indexes
    with ReplayServer(trace, tick=NEVER) as replay:  # one tick holds the whole run
        code, status = get(replay.url + "status", replay.token)
        assert code == 200 and status["mode"] == "real_time" and status["last_kept"] == 1
        code, tick = get(replay.url + "steps/1", replay.token)
        assert code == 200 and tick["outcomes"] == {"inc": "ran"}
        assert tick["values"]["x"] == {
            "value": final.info,
            "version": final.version,
            "writer": "inc",
        }
        assert get(replay.url + "steps/2", replay.token)[0] == 404
    with ReplayServer(trace, tick=0.005) as replay:
        last = get(replay.url + "status", replay.token)[1]["last_kept"]
        shown = [
            get(replay.url + f"steps/{t}", replay.token)[1]["values"].get("x", {}).get("value", 0)
            for t in range(1, last + 1)
        ]
        assert shown == sorted(shown) and shown[-1] == final.info
    done = triune("replay", str(trace), "--port", "0", "--duration", "0.2")
    assert done.returncode == 0, done.stderr
    assert "ticks of 0.1 s) at http://127.0.0.1:" in done.stdout
