"""The screen over HTTP: the page, the state, the three channels, the event stream."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from triune.assistive import ScreenServer, ScreenSession, SuggestionAgent
from triune.errors import StateError, ValidationError


def hall_session() -> ScreenSession:
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    return ScreenSession(agent)


@pytest.fixture
def server() -> Iterator[ScreenServer]:
    with ScreenServer(hall_session(), rate=0) as running:
        yield running


def get(url: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(url, timeout=5) as answer:
            return answer.status, answer.read()
    except urllib.error.HTTPError as error:
        return error.code, error.read()


def post(url: str) -> tuple[int, Any]:
    request = urllib.request.Request(url, method="POST", data=b"")
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, json.loads(answer.read())
    except urllib.error.HTTPError as error:
        return error.code, json.loads(error.read())


def test_the_page_and_the_state(server: ScreenServer) -> None:
    status, page = get(server.url)
    assert status == 200 and b'<div id="grid"' in page and b"EventSource" in page
    status, body = get(server.url + "state")
    state = json.loads(body)
    assert status == 200 and state["room"] == "HALL1" and state["menu"] == "main"
    assert len(state["options"]) == 9 and state["box"] == 0 and state["version"] == 0


def test_channels_drive_the_screen_and_unknown_paths_are_named(server: ScreenServer) -> None:
    status, state = post(server.url + "channel/move")
    assert status == 200 and state["box"] == 1 and state["interactions"] == 1
    status, error = post(server.url + "channel/jump")
    assert status == 404 and error == {"error": "no channel 'jump'; channels: move, select, cancel"}
    status, body = get(server.url + "nowhere")
    assert status == 404 and json.loads(body) == {"error": "no page '/nowhere'"}


def test_the_event_stream_sends_the_view_and_then_each_change(server: ScreenServer) -> None:
    with urllib.request.urlopen(server.url + "events", timeout=5) as stream:
        assert stream.headers["Content-Type"] == "text/event-stream"

        def next_view() -> dict[str, Any]:
            while True:
                line = stream.readline().decode("utf-8")
                if line.startswith("data: "):
                    return dict(json.loads(line[len("data: ") :]))

        assert next_view()["box"] == 0
        server.command("move")
        assert next_view()["box"] == 1
        server.advance(22)  # the agent's first suggestion (see test_session)
        view = next_view()
        assert view["suggestion"] == "WATER" and view["step"] == 22


def test_stepping_alone_is_no_news_but_a_suggestion_is(server: ScreenServer) -> None:
    server.advance(5)
    assert server.view()["version"] == 0 and server.view()["step"] == 5
    server.advance(17)
    assert server.view()["version"] == 1


def test_the_ticker_steps_the_session_and_stop_leaves_no_thread() -> None:
    before = set(threading.enumerate())
    with ScreenServer(hall_session(), rate=200) as running:
        stream = urllib.request.urlopen(running.url + "events", timeout=5)  # left open
        deadline = time.monotonic() + 10
        while running.view()["step"] < 10 and time.monotonic() < deadline:
            time.sleep(0.01)
        assert running.view()["step"] >= 10
    stream.close()
    assert set(threading.enumerate()) <= before


def test_a_negative_rate_is_refused() -> None:
    with pytest.raises(ValidationError, match="rate must be >= 0 steps a second, got -1"):
        ScreenServer(hall_session(), rate=-1)


def test_the_cli_serves_for_a_while_and_says_where() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "ROOM3",
         "--port", "0", "--rate", "0", "--duration", "0.2"],
        capture_output=True, text=True, check=True, timeout=60,
    )  # fmt: skip
    first, last = result.stdout.splitlines()
    assert first.startswith("screen at http://127.0.0.1:") and "(user at ROOM3)" in first
    assert last == "0 steps, 0 interactions"


def test_a_taken_port_is_named_and_a_bad_command_writes_no_log(tmp_path: Path) -> None:
    with ScreenServer(hall_session(), rate=0) as running:
        port = running.url.rsplit(":", 1)[1].rstrip("/")
        with pytest.raises(StateError, match=f"cannot listen on 127.0.0.1:{port}"):
            ScreenServer(hall_session(), port=int(port))
    log = tmp_path / "events.jsonl"
    result = subprocess.run(
        [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "HALL1",
         "--port", "0", "--travel-steps", "0", "--log", str(log)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert result.returncode != 0 and "travel_steps must be >= 1, got 0" in result.stderr
    assert not log.exists()
