"""triune's web server: a Starlette application on uvicorn, in a thread, safe by default.

The screen, the inspector and the replay build their routes and hand them to
:class:`WebServer`, which puts :class:`~triune._web._guard.Guard` in front (the host check,
the sign-in, the origin check and the security headers) and adds the bounds every page needs:

- **Bounds.** Idle connections are closed after ``idle_timeout`` seconds; at most
  ``max_connections`` are served at once (more get 503), of which at most ``max_streams``
  event streams, so that a control request always gets through; :meth:`WebServer.stop`
  ends every stream and returns within about a second, idle connections or not.
- **Streams without threads.** An event stream waits on the server's
  :class:`~triune._web._streams.Broadcast` on the event loop, never in a thread of a pool.

Loopback is the default: binding any other address needs ``allow_remote=True`` and logs
a warning. Needs the extra ``web`` (Starlette and uvicorn).
"""

from __future__ import annotations

import ipaddress
import logging
import secrets
import socket
import threading
from collections.abc import Callable
from typing import Any, Self

from triune._checks import check_origin
from triune._extras import require
from triune._web._endpoint import Endpoint
from triune._web._guard import SIGN_IN_PATH, Guard, cookie_name
from triune._web._streams import Broadcast, Messages, Stream, event_stream_response
from triune.errors import StateError, ValidationError

log = logging.getLogger("triune.web")

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")


def require_web() -> None:
    """Check that the extra ``web`` is installed.

    Raises:
        MissingExtraError: it is not; the message says how to install it.
    """
    require(("web",), "serving pages")


def is_loopback(host: str) -> bool:
    """Whether ``host`` (a name or an address) is this machine's loopback."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _idle_timeout_protocol() -> type:
    """Uvicorn's HTTP/1.1 protocol, with the idle clock running whenever no request is served.

    Uvicorn's clock runs only between requests; this one also runs before the first request
    and between the bytes of an unfinished one.
    """
    from uvicorn.protocols.http.h11_impl import H11Protocol

    class IdleTimeoutProtocol(H11Protocol):
        def connection_made(self, transport: Any) -> None:
            super().connection_made(transport)
            self._restart_idle_clock()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            if self.cycle is None or self.cycle.response_complete:
                self._restart_idle_clock()

        def _restart_idle_clock(self) -> None:
            if self.transport.is_closing():
                return
            self._unset_keepalive_if_required()
            self.timeout_keep_alive_task = self.loop.call_later(
                self.timeout_keep_alive, self.timeout_keep_alive_handler
            )

    return IdleTimeoutProtocol


async def _not_found(request: Any, exc: Exception) -> Any:
    from starlette.responses import JSONResponse

    return JSONResponse({"error": f"no page {request.url.path[:200]!r}"}, status_code=404)


async def _not_allowed(request: Any, exc: Exception) -> Any:
    from starlette.responses import JSONResponse

    return JSONResponse(
        {"error": f"{request.method} is not allowed on {request.url.path[:200]!r}"},
        status_code=405,
    )


class WebServer:
    """Serve a Starlette application with uvicorn in a background thread.

    Every request needs the sign-in cookie or the token (see :class:`Guard`); the server
    prints nothing itself: :attr:`sign_in_url` is the address to give the user.

    Args:
        routes: Starlette routes.
        endpoint: Where to listen and the token that signs in (:class:`Endpoint`: loopback,
            any free port (:attr:`port` says which) and a new random token by default; an
            address other than loopback needs ``allow_remote``, and logs a warning).
        idle_timeout: Seconds an idle connection is kept open.
        max_connections: Connections served at once; more are answered 503.
        max_streams: Event streams served at once (fewer than ``max_connections``, so that
            a control request always gets through); more are answered 503.
        name: Names the server in messages.
        readable: The paths that pages at the endpoint's ``allow_origins`` may read (GET);
            a server without any refuses ``allow_origins``.

    Raises:
        MissingExtraError: the extra ``web`` is not installed.
        ValidationError: a remote address without ``allow_remote``, or a bad bound.
        StateError: the address cannot be bound.
    """

    def __init__(
        self,
        routes: list[Any],
        endpoint: Endpoint | None = None,
        *,
        idle_timeout: float = 5.0,
        max_connections: int = 32,
        max_streams: int = 8,
        name: str = "web server",
        readable: Callable[[str], bool] | None = None,
    ) -> None:
        require_web()
        from starlette.applications import Starlette

        endpoint = endpoint or Endpoint()
        host, port, token = endpoint.host, endpoint.port, endpoint.token
        if not is_loopback(host) and not endpoint.allow_remote:
            raise ValidationError(
                f"{name}: {host} is not this machine's loopback; anyone who can reach it could "
                "drive the page: pass allow_remote (--allow-remote) to serve it anyway"
            )
        if not idle_timeout > 0 or max_connections < 2 or not 1 <= max_streams < max_connections:
            raise ValidationError(
                f"{name}: idle_timeout must be > 0, max_connections >= 2 and max_streams from "
                f"1 to max_connections - 1, got {idle_timeout}, {max_connections} and "
                f"{max_streams}"
            )
        origins = tuple(check_origin(origin) for origin in endpoint.allow_origins)
        if origins and readable is None:
            raise ValidationError(f"{name}: no route of it is for other origins to read")
        if not is_loopback(host):
            log.warning("%s: serving on %s, reachable from other machines", name, host)
        self.name = name
        self.host = host
        self.token = token or secrets.token_urlsafe(24)
        self.idle_timeout = idle_timeout
        self.max_connections = max_connections
        self.max_streams = max_streams
        self.stopping = threading.Event()
        self.broadcast = Broadcast()
        self._streams_lock = threading.Lock()
        self._streams = 0
        self._ended = 0  # how many times end_streams() ended every stream
        try:
            family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
            self._socket = socket.socket(family, socket.SOCK_STREAM)
            self._socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self._socket.bind((host.strip("[]"), port))
        except OSError as exc:
            self._socket.close()
            raise StateError(f"{name}: cannot listen on {host}:{port}: {exc}") from exc
        self.port = int(self._socket.getsockname()[1])
        self.cookie = cookie_name(self.port)
        """The name of the sign-in cookie (it names the port: two servers never share one)."""
        self.app = Guard(
            Starlette(routes=routes, exception_handlers={404: _not_found, 405: _not_allowed}),
            self.hosts(),
            self.token,
            self.cookie,
            name,
            origins=origins,
            readable=readable or (lambda path: False),
        )
        self._server: Any = None
        self._thread: threading.Thread | None = None

    def hosts(self) -> list[str]:
        """The ``Host`` values the server answers for."""
        if is_loopback(self.host):
            return [f"{name}:{self.port}" for name in LOOPBACK_NAMES]
        shown = f"[{self.host}]" if ":" in self.host else self.host
        return [f"{shown}:{self.port}"]

    @property
    def url(self) -> str:
        """The server's address, for example ``http://127.0.0.1:8765/``."""
        return f"http://{self.hosts()[0]}/"

    @property
    def sign_in_url(self) -> str:
        """The address that signs a browser in: it holds the token, so give it only to the user."""
        return f"{self.url.rstrip('/')}{SIGN_IN_PATH}?token={self.token}"

    @property
    def streams(self) -> int:
        """How many event streams are open now."""
        with self._streams_lock:
            return self._streams

    def event_stream(self, messages: Messages) -> Any:
        """A response streaming ``messages``, or 503 when ``max_streams`` are open already.

        ``messages`` gets the stream's :class:`Stream`, which says when to stop (the server
        stopping, :meth:`end_streams`) and waits for the :attr:`broadcast`'s news.
        """
        from starlette.responses import JSONResponse

        with self._streams_lock:
            full = self._streams >= self.max_streams
            if not full:
                self._streams += 1
        if full:
            return JSONResponse(
                {"error": f"at most {self.max_streams} pages may follow this server at once"},
                status_code=503,
                headers={"Retry-After": "1"},
            )
        ended = self._ended
        stream = Stream(self.broadcast, lambda: not self.stopping.is_set() and self._ended == ended)
        return event_stream_response(messages(stream), self._release_stream)

    def _release_stream(self) -> None:
        with self._streams_lock:
            self._streams -= 1

    def end_streams(self) -> None:
        """End every open event stream now (pages following the server reconnect)."""
        with self._streams_lock:
            self._ended += 1
        self.broadcast.notify()

    def start(self) -> None:
        """Start serving; returns once the server accepts connections."""
        # anyio imports its asyncio backend when a streaming answer first needs it: imported
        # here, the first page to follow the server does not wait about 30 ms for it
        import anyio._backends._asyncio  # noqa: F401
        import uvicorn

        config = uvicorn.Config(
            self.app,
            log_config=None,
            log_level="warning",
            access_log=False,
            timeout_keep_alive=self.idle_timeout,  # type: ignore[arg-type]  # a float works
            limit_concurrency=self.max_connections,
            timeout_graceful_shutdown=0.5,  # type: ignore[arg-type]  # a float works; Ctrl-C: 2 s
            lifespan="off",
            ws="none",
            http=_idle_timeout_protocol(),
        )
        self._server = uvicorn.Server(config)
        self._socket.listen(self.max_connections)
        self._thread = threading.Thread(
            target=self._server.run, kwargs={"sockets": [self._socket]}, name=self.name
        )
        self._thread.start()
        while not self._server.started and self._thread.is_alive():
            self.stopping.wait(0.01)
        if not self._server.started:
            raise StateError(f"{self.name}: the server did not start")

    def stop(self) -> None:
        """End every stream, close every connection and join the thread (about a second)."""
        self.stopping.set()
        self.broadcast.notify()
        if self._server is not None:
            self._server.should_exit = True
        if self._thread is not None:
            self._thread.join()
        self._socket.close()


class ServesPages:
    """The part of a page's server that every one has: where it is, its token, start and stop.

    A subclass sets ``_web`` to its :class:`WebServer` and adds its own work to
    :meth:`start` and :meth:`stop` (calling these).
    """

    _web: WebServer

    @property
    def url(self) -> str:
        """Where the page is, for example ``http://127.0.0.1:8765/``."""
        return self._web.url

    @property
    def sign_in_url(self) -> str:
        """The address that signs the user's browser in (it holds the token)."""
        return self._web.sign_in_url

    @property
    def token(self) -> str:
        """The session's token: a program sends it as ``Authorization: Bearer TOKEN``."""
        return self._web.token

    @property
    def web(self) -> WebServer:
        """The web server underneath (its streams, its bounds)."""
        return self._web

    def start(self) -> Self:
        """Start serving; return self."""
        self._web.start()
        return self

    def stop(self) -> None:
        """Stop serving: end every stream, close every connection, join the thread."""
        self._web.stop()

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.stop()
