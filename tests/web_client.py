"""A small HTTP client for the tests of triune's pages: signed in with a bearer token, or not."""

from __future__ import annotations

import json
import socket
import time
import urllib.error
import urllib.request
from typing import Any

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def bearer(token: str | None) -> dict[str, str]:
    """The header that signs a program in (none without a token)."""
    return {} if token is None else {"Authorization": f"Bearer {token}"}


def get(url: str, token: str | None = None, **headers: str) -> tuple[int, bytes]:
    """GET ``url``: the status and the body."""
    request = urllib.request.Request(url, headers={**bearer(token), **headers})
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, answer.read()
    except urllib.error.HTTPError as error:
        return error.code, error.read()


def get_json(url: str, token: str | None = None) -> Any:
    """GET ``url`` signed in and read its JSON (the status must be 200)."""
    status, body = get(url, token)
    assert status == 200, (status, body[:200])
    return json.loads(body)


def post(url: str, token: str | None = None, body: Any = None, **headers: str) -> tuple[int, Any]:
    """POST ``body`` as JSON (nothing when ``None``) to ``url``: the status and the JSON answer."""
    data = b"" if body is None else json.dumps(body).encode("utf-8")
    request = urllib.request.Request(
        url,
        method="POST",
        data=data,
        headers={**bearer(token), "Content-Type": "application/json", **headers},
    )
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, json.loads(answer.read())
    except urllib.error.HTTPError as error:
        return error.code, json.loads(error.read())


def open_stream(url: str, token: str | None) -> Any:
    """Open ``url``'s event stream, signed in; the caller closes it."""
    return urllib.request.urlopen(urllib.request.Request(url, headers=bearer(token)), timeout=5)


def next_data(stream: Any, within: float = 5.0) -> dict[str, Any]:
    """The next ``data:`` message of an event stream, as JSON, if it comes ``within`` seconds."""
    deadline = time.monotonic() + within
    while time.monotonic() < deadline:
        line = stream.readline().decode("utf-8")
        assert line, "the stream ended"
        if line.startswith("data: "):
            return dict(json.loads(line[len("data: ") :]))
    raise AssertionError(f"no message came within {within} s (keep-alives only)")


def raw(url: str, request: bytes) -> bytes:
    """Send ``request`` as it is (any Host header) to the server of ``url``; the whole answer."""
    host, port = url.removeprefix("http://").rstrip("/").rsplit(":", 1)
    with socket.create_connection((host, int(port)), timeout=5) as connection:
        connection.sendall(request)
        answer = b""
        while chunk := connection.recv(65536):
            answer += chunk
        return answer
