"""The screen over HTTP: the page, the state, the three channels, the event stream."""

from __future__ import annotations

import contextlib
import json
import logging
import socket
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


def post(url: str, token: str | None = None, **headers: str) -> tuple[int, Any]:
    if token is not None:
        headers["X-Triune-Token"] = token
    request = urllib.request.Request(url, method="POST", data=b"", headers=headers)
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, json.loads(answer.read())
    except urllib.error.HTTPError as error:
        return error.code, json.loads(error.read())


def test_the_page_and_the_state(server: ScreenServer) -> None:
    status, page = get(server.url)
    assert status == 200 and b'<div id="grid"' in page and b'src="/screen.js"' in page
    status, body = get(server.url + "state")
    state = json.loads(body)
    assert status == 200 and state["room"] == "HALL1" and state["menu"] == "main"
    assert len(state["options"]) == 9 and state["box"] == 0 and state["version"] == 0


def test_channels_drive_the_screen_and_unknown_paths_are_named(server: ScreenServer) -> None:
    status, state = post(server.url + "channel/move", server.token)
    assert status == 200 and state["box"] == 1 and state["interactions"] == 1
    status, error = post(server.url + "channel/jump", server.token)
    assert status == 404 and error == {"error": "no channel 'jump'; channels: move, select, cancel"}
    status, body = get(server.url + "nowhere")
    assert status == 404 and json.loads(body) == {"error": "no page '/nowhere'"}


def test_the_event_stream_sends_the_view_and_then_each_change(server: ScreenServer) -> None:
    with urllib.request.urlopen(server.url + "events", timeout=5) as stream:
        assert stream.headers["Content-Type"].startswith("text/event-stream")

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
    assert first.startswith("screen at http://127.0.0.1:") and "(user at ROOM3); token " in first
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


def raw(server: ScreenServer, request: bytes) -> bytes:
    """Send ``request`` as it is (any Host header) and return the whole answer."""
    host, port = server.url.removeprefix("http://").rstrip("/").rsplit(":", 1)
    with socket.create_connection((host, int(port)), timeout=5) as connection:
        connection.sendall(request)
        answer = b""
        while chunk := connection.recv(65536):
            answer += chunk
        return answer


def test_a_command_needs_the_token_and_the_page_s_own_origin(server: ScreenServer) -> None:
    move = server.url + "channel/move"
    assert post(move)[0] == 403
    assert post(move, "wrong" + server.token)[0] == 403
    status, error = post(move, server.token, Origin="http://evil.example")
    assert status == 403 and "another origin (http://evil.example)" in error["error"]
    assert post(move, server.token, **{"Sec-Fetch-Site": "cross-site"})[0] == 403
    assert post(move, server.token, **{"Sec-Fetch-Site": "same-site"})[0] == 403
    assert server.view()["interactions"] == 0
    origin = server.url.rstrip("/")
    assert post(move, server.token, Origin=origin, **{"Sec-Fetch-Site": "same-origin"})[0] == 200
    assert server.view()["interactions"] == 1


def test_the_page_carries_the_token_and_strict_headers(server: ScreenServer) -> None:
    with urllib.request.urlopen(server.url, timeout=5) as answer:
        page = answer.read().decode("utf-8")
        headers = answer.headers
    assert f'<meta name="triune-token" content="{server.token}">' in page
    assert "<script>" not in page and "<style>" not in page  # the policy forbids inline code
    policy = headers["Content-Security-Policy"]
    assert "script-src 'self'" in policy and "frame-ancestors 'none'" in policy
    assert "default-src 'none'" in policy
    assert headers["X-Content-Type-Options"] == "nosniff"
    status, script = get(server.url + "screen.js")
    assert status == 200 and b"X-Triune-Token" in script


@pytest.mark.parametrize(
    "host", [b"evil.example", b"evil.example:80", b"127.0.0.1", b"127.0.0.1:1", b""]
)
def test_a_request_for_another_host_is_refused(server: ScreenServer, host: bytes) -> None:
    answer = raw(server, b"GET /state HTTP/1.1\r\nHost: " + host + b"\r\nConnection: close\r\n\r\n")
    assert answer.startswith(b"HTTP/1.1 421 ")


def test_every_loopback_name_with_the_port_is_accepted(server: ScreenServer) -> None:
    port = server.url.rstrip("/").rsplit(":", 1)[1].encode()
    for name in (b"127.0.0.1", b"localhost", b"[::1]"):
        answer = raw(
            server,
            b"GET /state HTTP/1.1\r\nHost: "
            + name
            + b":"
            + port
            + b"\r\nConnection: close\r\n\r\n",
        )
        assert answer.startswith(b"HTTP/1.1 200 "), name


def test_listening_beyond_loopback_needs_allow_remote() -> None:
    with pytest.raises(ValidationError, match=r"0\.0\.0\.0 is not this machine's loopback"):
        ScreenServer(hall_session(), host="0.0.0.0", rate=0)


def in_time(action: Any, bound: float) -> bool:
    """Whether ``action()`` returns within ten times ``bound`` seconds (a watchdog, not a timer)."""
    worker = threading.Thread(target=action)
    worker.start()
    worker.join(10 * bound)
    return not worker.is_alive()


def test_idle_connections_are_closed_and_stop_is_prompt_even_with_them() -> None:
    running = ScreenServer(hall_session(), rate=0, idle_timeout=0.2, keep_alive=0.2).start()
    host, port = running.url.removeprefix("http://").rstrip("/").rsplit(":", 1)
    silent = socket.create_connection((host, int(port)), timeout=5)
    started = socket.create_connection((host, int(port)), timeout=5)
    started.sendall(b"GET /state HTTP/1.1\r\nHost: ")  # a request never finished

    def closed() -> None:
        assert silent.recv(1) == b""  # the server closed the idle connection

    assert in_time(closed, 0.2)
    kept = socket.create_connection((host, int(port)), timeout=5)
    stream = urllib.request.urlopen(running.url + "events", timeout=5)
    assert in_time(running.stop, 1.0)
    for connection in (silent, started, kept):
        connection.close()
    stream.close()


def test_event_streams_are_bounded() -> None:
    with ScreenServer(hall_session(), rate=0, max_streams=2) as running:
        streams = [urllib.request.urlopen(running.url + "events", timeout=5) for _ in range(2)]
        for stream in streams:
            assert stream.readline().startswith(b"data: ")
        status, body = get(running.url + "events")
        assert status == 503 and b"at most 2 pages" in body
        streams[0].close()

        def a_third_is_served_again() -> None:
            while get(running.url + "state")[0] == 200:
                with (
                    contextlib.suppress(urllib.error.HTTPError),
                    urllib.request.urlopen(running.url + "events", timeout=5) as third,
                ):
                    if third.readline().startswith(b"data: "):
                        return
                time.sleep(0.05)

        assert in_time(a_third_is_served_again, 1.0)
        streams[1].close()


def test_the_cli_writes_the_token_file_and_a_leaving_client_prints_nothing(
    tmp_path: Path,
) -> None:
    token_file = tmp_path / "token"
    process = subprocess.Popen(
        [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "HALL1",
         "--port", "0", "--rate", "50", "--duration", "3", "--token-file", str(token_file)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    assert process.stdout is not None
    first = process.stdout.readline()
    url = first.split()[2]
    token = token_file.read_text().strip()
    assert f"token {token};" in first and token_file.stat().st_mode & 0o777 == 0o600
    stream = urllib.request.urlopen(url + "events", timeout=5)
    stream.readline()
    stream.close()  # the page goes away mid-stream
    assert post(url + "channel/move", token)[0] == 200
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0 and err == ""
    assert out.strip().endswith("1 interactions")


def test_allow_remote_warns_and_answers_only_for_the_given_host(
    caplog: pytest.LogCaptureFixture,
) -> None:
    with caplog.at_level(logging.WARNING, logger="triune.web"):
        running = ScreenServer(hall_session(), host="0.0.0.0", rate=0, allow_remote=True)
    assert "serving on 0.0.0.0, reachable from other machines" in caplog.text
    with running:
        port = running.url.rstrip("/").rsplit(":", 1)[1].encode()
        host, _ = running.url.removeprefix("http://").rstrip("/").rsplit(":", 1)
        assert host == "0.0.0.0"

        def ask(name: bytes) -> bytes:
            with socket.create_connection(("127.0.0.1", int(port)), timeout=5) as connection:
                connection.sendall(
                    b"GET /state HTTP/1.1\r\nHost: " + name + b"\r\nConnection: close\r\n\r\n"
                )
                return connection.recv(65536)

        assert ask(b"0.0.0.0:" + port).startswith(b"HTTP/1.1 200 ")
        assert ask(b"127.0.0.1:" + port).startswith(b"HTTP/1.1 421 ")


def test_the_cli_learns_a_routine_first_and_refuses_a_bad_one(tmp_path: Path) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "HALL1",
         "--port", "0", "--rate", "0", "--duration", "0.2", "--routine", "two-history",
         "--routine-days", "3"],
        capture_output=True, text=True, check=True, timeout=60,
    )  # fmt: skip
    assert result.stdout.startswith("screen at http://127.0.0.1:")
    log = tmp_path / "events.jsonl"
    for bad, said in (
        (["--routine-days", "0"], "--routine-days must be from 1 to 365, got 0"),
        (["--routine", "nobody.json"], "nobody.json: cannot read the file"),
    ):
        refused = subprocess.run(
            [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "HALL1",
             "--port", "0", "--log", str(log), "--routine", "two-history", *bad],
            capture_output=True, text=True, timeout=60,
        )  # fmt: skip
        assert refused.returncode == 2 and said in refused.stderr, refused.stderr
        assert not log.exists()
