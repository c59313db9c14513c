"""Every command that serves pages stops on Ctrl-C within two seconds, whatever it serves."""

from __future__ import annotations

import asyncio
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest

from tests import web_client
from tests.inspector.test_inspector import EXAMPLE, counting_mind
from triune.trace import TraceRecorder

pytest.importorskip("starlette")


def recording(folder: Path) -> Path:
    trace = folder / "run.sqlite"
    mind = counting_mind()
    with TraceRecorder.of_mind(trace, mind):
        mind.run(6)
    return trace


COMMANDS = {
    "inspect": lambda folder: ["inspect", str(EXAMPLE), "--run", "--speed", "0"],
    "replay": lambda folder: ["replay", str(recording(folder))],
    "screen": lambda folder: (
        ["assistive", "screen", "--at", "HALL1", "--rate", "50", "--sweep", "0.05"]
    ),
}


AS_IN_A_TERMINAL = (
    "import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
    "from triune.cli import main; sys.exit(main(sys.argv[1:]))"
)
"""``triune`` as a terminal starts it: a suite run in the background (``make test &``, a CI
runner) hands its children SIGINT ignored, and a command started so rightly ignores Ctrl-C."""


@pytest.mark.parametrize("command", list(COMMANDS))
def test_ctrl_c_stops_a_busy_server_within_two_seconds(tmp_path: Path, command: str) -> None:
    token_file = tmp_path / "token"
    serving = ["--port", "0", "--token-file", str(token_file)]
    process = subprocess.Popen(
        [sys.executable, "-c", AS_IN_A_TERMINAL, *COMMANDS[command](tmp_path), *serving],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    streams: list[Any] = []
    try:
        assert process.stdout is not None
        first = process.stdout.readline()
        url = first.split("http://", 1)[1].split("/", 1)[0]
        url = f"http://{url}/"
        assert process.stdout.readline().startswith(f"sign in at {url}sign-in?token=")
        token = token_file.read_text().strip()
        streams = [web_client.open_stream(url + "events", token) for _ in range(8)]
        asked = threading.Thread(target=lambda: web_client.get(url + "explain/EAT/1000000", token))
        asked.start()  # refused at once, but asked while every stream is busy
        process.send_signal(signal.SIGINT)
        process.wait(timeout=2)
        asked.join(timeout=2)
    finally:
        for stream in streams:
            stream.close()
        process.kill()
        process.wait()
    assert process.returncode == 0, process.stderr.read() if process.stderr else ""


def test_a_stream_waiting_on_an_idle_server_leaves_no_waiter_behind() -> None:
    from triune._web import Broadcast

    broadcast = Broadcast()

    async def idle() -> list[bool]:
        return [await broadcast.wait(broadcast.generation, 0.001) for _ in range(50)]

    assert asyncio.run(idle()) == [False] * 50
    assert broadcast.waiting == 0
    broadcast.notify()

    async def woken() -> bool:
        return await broadcast.wait(0, 1.0)

    assert asyncio.run(woken()) and broadcast.waiting == 0


def test_waiting_to_serve_ends_when_a_signal_handler_raises_and_after_its_duration() -> None:
    from triune._cli_tools import wait_interruptibly

    class StopWaitingError(Exception):
        pass

    def stop(signum: int, frame: object) -> None:
        raise StopWaitingError

    previous = signal.signal(signal.SIGALRM, stop)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.05)
        with pytest.raises(StopWaitingError):
            wait_interruptibly(None)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    started = time.monotonic()
    wait_interruptibly(0.25, slice_seconds=0.1)
    assert 0.25 <= time.monotonic() - started < 5
