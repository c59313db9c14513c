"""The menu screen in a web browser: a small HTTP server around a :class:`ScreenSession`.

``GET /`` is the page; ``GET /state`` the session's view as JSON; ``POST /channel/NAME``
(``move``, ``select``, ``cancel``) a command on one of the three channels, answered with the
new view; ``GET /events`` a stream of server-sent events, one view each time what the user
sees changes. A ticker thread steps the session ``rate`` times a second (0: only when asked,
through :meth:`ScreenServer.advance`). It listens on 127.0.0.1 unless told otherwise.
"""

from __future__ import annotations

import json
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from typing import Any

from triune.assistive._menu import CHANNELS
from triune.assistive._session import ScreenSession
from triune.errors import StateError, ValidationError

_PAGE = "screen.html"


class ScreenServer:
    """Serve a session's screen over HTTP, and step the session in the background.

    Args:
        session: The screen session to show and drive.
        host: The address to listen on.
        port: The port (0: any free one; :attr:`url` says which).
        rate: Session steps a second; 0 steps only through :meth:`advance`.

    Use as a context manager, or :meth:`start` and :meth:`stop`; stopping joins every
    thread it started.
    """

    def __init__(
        self, session: ScreenSession, *, host: str = "127.0.0.1", port: int = 0, rate: float = 10.0
    ) -> None:
        if rate < 0:
            raise ValidationError(f"screen server: rate must be >= 0 steps a second, got {rate}")
        self.session = session
        self.rate = rate
        self.lock = threading.Lock()
        self._changed = threading.Condition(self.lock)
        self._version = 0
        self._seen = self._visible()
        self._stopping = threading.Event()
        self._page = resources.files("triune.assistive").joinpath(_PAGE).read_bytes()
        try:
            self._http = ThreadingHTTPServer((host, port), self._handler_class())
        except OSError as exc:
            raise StateError(f"screen server: cannot listen on {host}:{port}: {exc}") from exc
        self._http.daemon_threads = False
        self._http.block_on_close = True
        self._threads: list[threading.Thread] = []

    @property
    def url(self) -> str:
        """Where the page is, for example ``http://127.0.0.1:8765/``."""
        host, port = self._http.server_address[:2]
        return f"http://{host!s}:{port}/"

    def start(self) -> ScreenServer:
        """Start serving (and ticking, if ``rate`` > 0); return self."""
        self._threads = [threading.Thread(target=self._http.serve_forever, name="screen-http")]
        if self.rate > 0:
            self._threads.append(threading.Thread(target=self._tick, name="screen-ticker"))
        for thread in self._threads:
            thread.start()
        return self

    def stop(self) -> None:
        """Stop ticking and serving; join every thread, the event streams' included."""
        self._stopping.set()
        with self._changed:
            self._changed.notify_all()
        self._http.shutdown()
        for thread in self._threads:
            thread.join()
        self._http.server_close()

    def __enter__(self) -> ScreenServer:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.stop()

    def advance(self, steps: int = 1) -> None:
        """Step the session ``steps`` times now, and publish what changed."""
        with self._changed:
            self.session.run(steps)
            self._publish()

    def command(self, channel: str) -> dict[str, Any]:
        """A channel command, as ``POST /channel/NAME`` does; returns the new view."""
        with self._changed:
            self.session.command(channel)
            self._publish()
            return self._versioned()

    def view(self) -> dict[str, Any]:
        """The session's view, with ``version``: it grows each time what the user sees changes."""
        with self._changed:
            return self._versioned()

    def next_view(self, after: int, timeout: float) -> tuple[int, dict[str, Any]] | None:
        """Wait for a view newer than version ``after``; None on timeout or when stopping."""
        with self._changed:
            self._changed.wait_for(
                lambda: self._version > after or self._stopping.is_set(), timeout=timeout
            )
            if self._version <= after:
                return None
            return self._version, self._versioned()

    def _versioned(self) -> dict[str, Any]:
        return {**self.session.view(), "version": self._version}

    def _visible(self) -> str:
        view = self.session.view()
        del view["step"]  # the step count alone is no news to the user
        return json.dumps(view, sort_keys=True)

    def _publish(self) -> None:
        visible = self._visible()
        if visible != self._seen:
            self._seen = visible
            self._version += 1
            self._changed.notify_all()

    def _tick(self) -> None:
        while not self._stopping.wait(1.0 / self.rate):
            self.advance()

    def _handler_class(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, format: str, *args: Any) -> None:
                """Quiet: the screen's events are the log that matters."""

            def do_GET(self) -> None:
                if self.path == "/":
                    self._send(HTTPStatus.OK, server._page, "text/html; charset=utf-8")
                elif self.path == "/state":
                    self._json(HTTPStatus.OK, server.view())
                elif self.path == "/events":
                    self._stream()
                else:
                    self._json(HTTPStatus.NOT_FOUND, {"error": f"no page {self.path!r}"})

            def do_POST(self) -> None:
                prefix = "/channel/"
                channel = self.path.removeprefix(prefix)
                if not self.path.startswith(prefix) or channel not in CHANNELS:
                    self._json(
                        HTTPStatus.NOT_FOUND,
                        {"error": f"no channel {channel!r}; channels: {', '.join(CHANNELS)}"},
                    )
                    return
                self._json(HTTPStatus.OK, server.command(channel))

            def _stream(self) -> None:
                self.send_response(HTTPStatus.OK)
                self.send_header("Content-Type", "text/event-stream")
                self.send_header("Cache-Control", "no-cache")
                self.end_headers()
                view = server.view()
                version = view["version"]
                try:
                    self._event(view)
                    while not server._stopping.is_set():
                        news = server.next_view(version, timeout=1.0)
                        if news is None:
                            self.wfile.write(b": keep-alive\n\n")
                        else:
                            version, view = news
                            self._event(view)
                        self.wfile.flush()
                except (BrokenPipeError, ConnectionResetError):
                    return  # the page went away

            def _event(self, view: dict[str, Any]) -> None:
                self.wfile.write(b"data: " + json.dumps(view).encode("utf-8") + b"\n\n")
                self.wfile.flush()

            def _json(self, status: HTTPStatus, body: dict[str, Any]) -> None:
                self._send(status, json.dumps(body).encode("utf-8"), "application/json")

            def _send(self, status: HTTPStatus, body: bytes, content_type: str) -> None:
                self.send_response(status)
                self.send_header("Content-Type", content_type)
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)

        return Handler
