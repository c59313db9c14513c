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

from tests.web_client import get, get_json, next_data, open_stream, post, raw
from triune.assistive.agent import MindSuggestionAgent
from triune.assistive.screen import Endpoint, ScreenServer, ScreenSession
from triune.errors import StateError, ValidationError


def hall_session() -> ScreenSession:
    agent = MindSuggestionAgent()
    agent.controller.at("HALL1")
    return ScreenSession(agent)


@pytest.fixture
def server() -> Iterator[ScreenServer]:
    with ScreenServer(hall_session(), rate=0) as running:
        yield running


def command(server: ScreenServer, channel: str, **headers: str) -> tuple[int, Any]:
    """A command on the view as it is now, signed in."""
    version = server.view()["version"]
    return post(server.url + "channel/" + channel, server.token, {"version": version}, **headers)


def test_the_page_and_the_state(server: ScreenServer) -> None:
    status, page = get(server.url, server.token)
    assert status == 200 and b'<div id="grid"' in page and b'src="/screen.js"' in page
    status, body = get(server.url + "state", server.token)
    state = json.loads(body)
    assert status == 200 and state["room"] == "HALL1" and state["menu"] == "main"
    assert len(state["options"]) == 9 and state["box"] == 0 and state["version"] == 0


def test_channels_drive_the_screen_and_unknown_paths_are_named(server: ScreenServer) -> None:
    status, state = command(server, "move")
    assert status == 200 and state["box"] == 1 and state["interactions"] == 1
    assert state["version"] == 1
    status, error = command(server, "jump")
    assert status == 404 and error == {"error": "no channel 'jump'; channels: move, select, cancel"}
    status, body = get(server.url + "nowhere", server.token)
    assert status == 404 and json.loads(body) == {"error": "no page '/nowhere'"}


def test_a_command_for_a_view_that_has_changed_does_nothing(server: ScreenServer) -> None:
    seen = server.view()["version"]
    assert command(server, "move")[0] == 200  # another driver moved the box meanwhile
    status, answer = post(server.url + "channel/select", server.token, {"version": seen})
    assert status == 409 and "nothing was done" in answer["error"]
    assert answer["view"]["box"] == 1 and answer["view"]["version"] == seen + 1
    assert server.view()["menu"] == "main" and server.view()["interactions"] == 1


@pytest.mark.parametrize(
    "body",
    [None, {}, {"version": "1"}, {"version": -1}, {"version": 1.0}, [0], {"version": True}],
)
def test_a_command_must_name_a_version(server: ScreenServer, body: Any) -> None:
    status, answer = post(server.url + "channel/move", server.token, body)
    assert status == 400 and '{"version": N}' in answer["error"]
    assert server.view()["interactions"] == 0


def test_a_command_s_body_is_bounded(server: ScreenServer) -> None:
    padded = {"version": 0, "padding": "x" * 2000}
    status, answer = post(server.url + "channel/move", server.token, padded)
    assert status == 400 and "at most 1024 bytes" in answer["error"]
    assert server.view()["interactions"] == 0


def test_the_event_stream_sends_the_view_and_then_each_change(server: ScreenServer) -> None:
    with open_stream(server.url + "events", server.token) as stream:
        assert stream.headers["Content-Type"].startswith("text/event-stream")
        assert next_data(stream)["box"] == 0
        server.advance(22)  # the agent's first suggestion (see test_session)
        view = next_data(stream)
        assert view["suggestion"] == "WATER" and view["step"] == 22
        server.command("move")
        assert next_data(stream)["box"] == 1


def test_stepping_alone_is_no_news_but_a_suggestion_is(server: ScreenServer) -> None:
    server.advance(5)
    assert server.view()["version"] == 0 and server.view()["step"] == 5
    server.advance(17)
    assert server.view()["version"] == 1


def test_the_ticker_steps_the_session_and_stop_leaves_no_thread() -> None:
    before = set(threading.enumerate())
    with ScreenServer(hall_session(), rate=200) as running:
        stream = open_stream(running.url + "events", running.token)  # left open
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
    first, sign_in, last = result.stdout.splitlines()
    assert first.startswith("screen at http://127.0.0.1:") and first.endswith(
        "(user at ROOM3); Ctrl-C stops"
    )
    url = first.split()[2]
    assert sign_in.startswith(f"sign in at {url}sign-in?token=")
    assert last == "0 steps, 0 interactions"


def test_a_taken_port_is_named_and_a_bad_command_writes_no_log(tmp_path: Path) -> None:
    with ScreenServer(hall_session(), rate=0) as running:
        port = running.url.rsplit(":", 1)[1].rstrip("/")
        with pytest.raises(StateError, match=f"cannot listen on 127.0.0.1:{port}"):
            ScreenServer(hall_session(), endpoint=Endpoint(port=int(port)))
    log = tmp_path / "events.jsonl"
    result = subprocess.run(
        [sys.executable, "-m", "triune.cli", "assistive", "screen", "--at", "HALL1",
         "--port", "0", "--travel-steps", "0", "--log", str(log)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert result.returncode != 0 and "travel_steps must be >= 1, got 0" in result.stderr
    assert not log.exists()


def test_a_command_needs_the_page_s_own_origin(server: ScreenServer) -> None:
    status, error = command(server, "move", Origin="http://evil.example")
    assert status == 403 and "another origin (http://evil.example)" in error["error"]
    assert command(server, "move", **{"Sec-Fetch-Site": "cross-site"})[0] == 403
    assert command(server, "move", **{"Sec-Fetch-Site": "same-site"})[0] == 403
    assert server.view()["interactions"] == 0
    origin = server.url.rstrip("/")
    assert command(server, "move", Origin=origin, **{"Sec-Fetch-Site": "same-origin"})[0] == 200
    assert server.view()["interactions"] == 1


def test_nothing_is_served_without_the_sign_in(server: ScreenServer) -> None:
    token = server.token.encode()
    for path in ("", "state", "screen.js", "screen.css", "nowhere"):
        status, body = get(server.url + path)
        assert status == 401 and token not in body, path
        assert b"sign in first" in body
        status, body = get(server.url + path, "wrong" + server.token)
        assert status == 401 and token not in body
    status, body = get(server.url, Accept="text/html,application/xhtml+xml")
    assert status == 401 and b"<h1>Sign in first</h1>" in body and token not in body
    status, body = get(server.url + "events")
    assert status == 401 and server.web.streams == 0
    for channel in ("move", "select", "cancel"):
        status, answer = post(server.url + "channel/" + channel, None, {"version": 0})
        assert status == 401 and server.token not in json.dumps(answer)
    assert server.view()["interactions"] == 0


def test_the_sign_in_address_sets_a_strict_cookie_named_for_the_port(
    server: ScreenServer,
) -> None:
    status, body = get(server.url + "sign-in?token=nottheone")
    assert status == 401 and server.token.encode() not in body
    request = urllib.request.Request(server.sign_in_url)
    with urllib.request.urlopen(request, timeout=5) as answer:
        cookie = answer.headers["Set-Cookie"]
        page = answer.read().decode("utf-8")
    port = server.url.rstrip("/").rsplit(":", 1)[1]
    assert cookie == f"triune-{port}={server.token}; HttpOnly; SameSite=Strict; Path=/"
    assert '<meta http-equiv="refresh" content="0; url=/">' in page  # same-origin, on to /
    name, value = cookie.split(";")[0].split("=", 1)
    status, _ = get(server.url + "state", Cookie=f"other=1; {name}={value}")
    assert status == 200
    assert get(server.url + "state", Cookie=f"triune-1={value}")[0] == 401  # another port's


def test_the_old_token_header_still_works_and_says_it_goes(
    server: ScreenServer, caplog: pytest.LogCaptureFixture
) -> None:
    with caplog.at_level(logging.WARNING, logger="triune.web"):
        status, _ = get(server.url + "state", **{"X-Triune-Token": server.token})
        assert get(server.url + "state", **{"X-Triune-Token": server.token})[0] == 200
    assert status == 200
    assert caplog.text.count("X-Triune-Token is deprecated") == 1


def test_the_page_carries_no_token_and_strict_headers(server: ScreenServer) -> None:
    request = urllib.request.Request(
        server.url, headers={"Authorization": f"Bearer {server.token}"}
    )
    with urllib.request.urlopen(request, timeout=5) as answer:
        page = answer.read().decode("utf-8")
        headers = answer.headers
    assert server.token not in page
    assert "<script>" not in page and "<style>" not in page  # the policy forbids inline code
    policy = headers["Content-Security-Policy"]
    assert "script-src 'self'" in policy and "frame-ancestors 'none'" in policy
    assert "default-src 'none'" in policy
    assert headers["X-Content-Type-Options"] == "nosniff"
    status, script = get(server.url + "screen.js", server.token)
    assert (
        status == 200
        and b"{ version: view.version }" in script
        and server.token.encode() not in script
    )


@pytest.mark.parametrize(
    "host", [b"evil.example", b"evil.example:80", b"127.0.0.1", b"127.0.0.1:1", b""]
)
def test_a_request_for_another_host_is_refused(server: ScreenServer, host: bytes) -> None:
    answer = raw(
        server.url, b"GET /state HTTP/1.1\r\nHost: " + host + b"\r\nConnection: close\r\n\r\n"
    )
    assert answer.startswith(b"HTTP/1.1 421 ")


def test_every_loopback_name_with_the_port_is_accepted(server: ScreenServer) -> None:
    port = server.url.rstrip("/").rsplit(":", 1)[1].encode()
    for name in (b"127.0.0.1", b"localhost", b"[::1]"):
        answer = raw(
            server.url,
            b"GET /state HTTP/1.1\r\nHost: "
            + name
            + b":"
            + port
            + b"\r\nAuthorization: Bearer "
            + server.token.encode()
            + b"\r\nConnection: close\r\n\r\n",
        )
        assert answer.startswith(b"HTTP/1.1 200 "), name


def test_listening_beyond_loopback_needs_allow_remote() -> None:
    with pytest.raises(ValidationError, match=r"0\.0\.0\.0 is not this machine's loopback"):
        ScreenServer(hall_session(), endpoint=Endpoint(host="0.0.0.0"), rate=0)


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
    stream = open_stream(running.url + "events", running.token)
    assert in_time(running.stop, 1.0)
    for connection in (silent, started, kept):
        connection.close()
    stream.close()


def test_event_streams_are_bounded_and_a_command_always_gets_through() -> None:
    with ScreenServer(hall_session(), rate=0, max_streams=2) as running:
        streams = [open_stream(running.url + "events", running.token) for _ in range(2)]
        for stream in streams:
            assert stream.readline().startswith(b"data: ")
        status, body = get(running.url + "events", running.token)
        assert status == 503 and b"at most 2 pages" in body
        assert command(running, "move")[0] == 200  # the streams leave room for commands
        streams[0].close()

        def a_third_is_served_again() -> None:
            while get(running.url + "state", running.token)[0] == 200:
                with (
                    contextlib.suppress(urllib.error.HTTPError),
                    open_stream(running.url + "events", running.token) as third,
                ):
                    if third.readline().startswith(b"data: "):
                        return
                time.sleep(0.05)

        assert in_time(a_third_is_served_again, 1.0)
        streams[1].close()


def test_streams_must_leave_room_for_commands() -> None:
    with pytest.raises(ValidationError, match="max_streams from 1 to max_connections - 1"):
        ScreenServer(hall_session(), rate=0, max_connections=8, max_streams=8)


def test_ending_every_stream_ends_them_and_they_may_come_back(server: ScreenServer) -> None:
    stream = open_stream(server.url + "events", server.token)
    next_data(stream)
    server.web.end_streams()
    assert stream.read().strip() == b""  # the server ended it
    stream.close()
    with open_stream(server.url + "events", server.token) as again:
        assert next_data(again)["version"] == server.view()["version"]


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
    url = process.stdout.readline().split()[2]
    sign_in = process.stdout.readline()
    token = token_file.read_text().strip()
    assert sign_in.strip().endswith(f"?token={token}")
    assert token_file.stat().st_mode & 0o777 == 0o600
    stream = open_stream(url + "events", token)
    stream.readline()
    stream.close()  # the page goes away mid-stream
    version = get_json(url + "state", token)["version"]
    assert post(url + "channel/move", token, {"version": version})[0] == 200
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0 and err == ""
    assert out.strip().endswith("1 interactions")


def test_allow_remote_warns_and_answers_only_for_the_given_host(
    caplog: pytest.LogCaptureFixture,
) -> None:
    with caplog.at_level(logging.WARNING, logger="triune.web"):
        running = ScreenServer(
            hall_session(), endpoint=Endpoint(host="0.0.0.0", allow_remote=True), rate=0
        )
    assert "serving on 0.0.0.0, reachable from other machines" in caplog.text
    with running:
        port = running.url.rstrip("/").rsplit(":", 1)[1].encode()
        host, _ = running.url.removeprefix("http://").rstrip("/").rsplit(":", 1)
        assert host == "0.0.0.0"

        def ask(name: bytes) -> bytes:
            with socket.create_connection(("127.0.0.1", int(port)), timeout=5) as connection:
                connection.sendall(
                    b"GET /state HTTP/1.1\r\nHost: "
                    + name
                    + b"\r\nAuthorization: Bearer "
                    + running.token.encode()
                    + b"\r\nConnection: close\r\n\r\n"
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


def test_the_old_serving_keywords_warn_and_still_serve() -> None:
    with pytest.warns(DeprecationWarning, match=r"ScreenServer\(token=\.\.\.\) is deprecated"):
        old = ScreenServer(hall_session(), rate=0, token="t0k")
    with old:
        assert old.token == "t0k"
