"""The menu screen in a web browser: a :class:`ScreenSession` served by triune's web server.

``GET /`` is the page (with ``/screen.js`` and ``/screen.css``); ``GET /state`` the
session's view as JSON, with its ``version``; ``POST /channel/NAME`` (``move``, ``select``,
``cancel``) a command on one of the three channels, with the JSON body ``{"version": n}``
naming the view it was decided on, answered with the new view (409 and nothing done when
the screen has changed since); ``GET /events`` a stream of server-sent events, one view each
time what the user sees changes. A ticker thread steps the session ``rate`` times a second
(0: only when asked, through :meth:`ScreenServer.advance`).

The user drives a wheelchair with this screen, so nothing but the user may act: every
request needs the sign-in cookie (set by :attr:`ScreenServer.sign_in_url`) or the header
``Authorization: Bearer TOKEN`` (a driver's way in, such as a BCI decoder's), and a
command must come from the page's own origin. The web server checks the ``Host``, sets a
strict Content-Security-Policy, bounds connections and streams, and listens on 127.0.0.1
unless told otherwise.
"""

from __future__ import annotations

import json
import threading
from collections.abc import AsyncGenerator
from importlib import resources
from typing import Any, Self

from triune._web import Endpoint, ServesPages, Stream, WebServer, require_web
from triune.assistive.screen._menu import CHANNELS
from triune.assistive.screen._session import ScreenSession
from triune.errors import StaleViewError, ValidationError

_FILES = {
    "screen.js": "text/javascript; charset=utf-8",
    "screen.css": "text/css; charset=utf-8",
}
MAX_COMMAND_BYTES = 1024
"""The largest body a command may have (``{"version": n}`` takes a few bytes)."""


class ScreenServer(ServesPages):
    """Serve a session's screen over HTTP, and step the session in the background.

    Args:
        session: The screen session to show and drive.
        endpoint: Where the screen is served and the token that signs in (loopback, any free
            port, :attr:`url`, and a new random token, :attr:`token`, by default). The
            keywords ``host``, ``port``, ``allow_remote`` and ``token`` still work for this
            release, with a warning.
        rate: Session steps a second; 0 steps only through :meth:`advance`.
        idle_timeout: Seconds an idle connection stays open.
        max_connections: Connections served at once.
        max_streams: Event streams (pages) served at once, fewer than ``max_connections``;
            more are answered 503 (the page retries).
        keep_alive: Seconds between keep-alive comments on a quiet event stream.
        sweep_period: Seconds between the moves of the box, when the session sweeps (0:
            only when asked, through :meth:`sweep`).

    Use as a context manager, or :meth:`start` and :meth:`stop`; stopping ends every
    stream and joins every thread it started, within about a second.
    """

    def __init__(
        self,
        session: ScreenSession,
        *,
        endpoint: Endpoint | None = None,
        rate: float = 10.0,
        idle_timeout: float = 5.0,
        max_connections: int = 32,
        max_streams: int = 8,
        keep_alive: float = 15.0,
        sweep_period: float = 1.5,
        **old: Any,
    ) -> None:
        endpoint = Endpoint.given(endpoint, old, "ScreenServer")
        if rate < 0:
            raise ValidationError(f"screen server: rate must be >= 0 steps a second, got {rate}")
        if sweep_period < 0:
            raise ValidationError(
                f"screen server: sweep_period must be >= 0 seconds, got {sweep_period}"
            )
        if not keep_alive > 0:
            raise ValidationError(f"screen server: keep_alive must be > 0, got {keep_alive}")
        require_web()
        self.session = session
        self.rate = rate
        self.sweep_period = sweep_period
        self.keep_alive = keep_alive
        self.lock = threading.Lock()
        self._published = session.version
        files = resources.files("triune.assistive.screen")
        self._page = files.joinpath("screen.html").read_bytes()
        self._files = {name: files.joinpath(name).read_bytes() for name in _FILES}
        self._web = WebServer(
            self._routes(),
            endpoint,
            idle_timeout=idle_timeout,
            max_connections=max_connections,
            max_streams=max_streams,
            name="screen server",
        )
        self._ticker: threading.Thread | None = None
        self._sweeper: threading.Thread | None = None

    def start(self) -> Self:
        """Start serving (and ticking, if ``rate`` > 0); return self."""
        super().start()
        if self.rate > 0:
            self._ticker = threading.Thread(target=self._tick, name="screen-ticker")
            self._ticker.start()
        if self.session.screen.sweep and self.sweep_period > 0:
            self._sweeper = threading.Thread(target=self._sweep, name="screen-sweeper")
            self._sweeper.start()
        return self

    def stop(self) -> None:
        """Stop ticking and serving; end every stream and join every thread."""
        self._web.stopping.set()
        for thread in (self._ticker, self._sweeper):
            if thread is not None:
                thread.join()
        super().stop()

    def advance(self, steps: int = 1) -> None:
        """Step the session ``steps`` times now, and publish what changed."""
        with self.lock:
            self.session.run(steps)
            self._publish()

    def sweep(self, periods: int = 1) -> None:
        """Let ``periods`` periods of the automatic sweep pass now, and publish what changed."""
        with self.lock:
            for _ in range(periods):
                self.session.sweep_tick()
            self._publish()

    def command(self, channel: str, version: int | None = None) -> dict[str, Any]:
        """A channel command, as ``POST /channel/NAME`` does; returns the new view.

        Raises:
            StaleViewError: ``version`` is not the screen's version now; nothing was done.
        """
        with self.lock:
            try:
                self.session.command(channel, version)
            finally:
                self._publish()
            return self.session.view()

    def view(self) -> dict[str, Any]:
        """The session's view, with ``version``: it grows each time what the user sees changes."""
        with self.lock:
            return self.session.view()

    def _publish(self) -> None:
        if self.session.version != self._published:
            self._published = self.session.version
            self._web.broadcast.notify()

    def _tick(self) -> None:
        while not self._web.stopping.wait(1.0 / self.rate):
            self.advance()

    def _sweep(self) -> None:
        while not self._web.stopping.wait(self.sweep_period):
            self.sweep()

    def _routes(self) -> list[Any]:
        from starlette.requests import Request
        from starlette.responses import JSONResponse, Response
        from starlette.routing import Route

        async def page(request: Request) -> Response:
            return Response(self._page, media_type="text/html; charset=utf-8")

        def static(name: str) -> Any:
            async def serve(request: Request) -> Response:
                return Response(self._files[name], media_type=_FILES[name])

            return serve

        async def state(request: Request) -> Response:
            return JSONResponse(self.view())

        async def channel(request: Request) -> Response:
            name = request.path_params["name"]
            if name not in CHANNELS:
                return JSONResponse(
                    {"error": f"no channel {name!r}; channels: {', '.join(CHANNELS)}"},
                    status_code=404,
                )
            version, problem = await _version_of(request)
            if problem is not None:
                return JSONResponse({"error": problem}, status_code=400)
            try:
                return JSONResponse(self.command(name, version))
            except StaleViewError as exc:
                return JSONResponse({"error": str(exc), "view": self.view()}, status_code=409)

        async def events(request: Request) -> Response:
            return self._web.event_stream(self._messages)  # type: ignore[no-any-return]

        return [
            Route("/", page),
            *(Route(f"/{name}", static(name)) for name in _FILES),
            Route("/state", state),
            Route("/channel/{name}", channel, methods=["POST"]),
            Route("/events", events),
        ]

    async def _messages(self, stream: Stream) -> AsyncGenerator[bytes, None]:
        sent = -1
        while stream.open:
            generation = stream.broadcast.generation
            view = self.view()
            if view["version"] > sent:
                sent = view["version"]
                yield b"data: " + json.dumps(view).encode("utf-8") + b"\n\n"
            elif not await stream.wait(generation, self.keep_alive) and stream.open:
                yield b": keep-alive\n\n"


async def _version_of(request: Any) -> tuple[int | None, str | None]:
    """The ``version`` a command's JSON body names, or the problem with the body."""
    body = b""
    async for chunk in request.stream():
        body += chunk
        if len(body) > MAX_COMMAND_BYTES:
            return None, f"a command's body is at most {MAX_COMMAND_BYTES} bytes"
    try:
        data = json.loads(body)
    except (UnicodeDecodeError, json.JSONDecodeError):
        data = None
    version = data.get("version") if isinstance(data, dict) else None
    if type(version) is not int or version < 0:
        return None, (
            'a command names the version of the view it acts on: send the JSON body {"version": '
            "N}, N the version of the last view read (GET /state or the event stream)"
        )
    return version, None
