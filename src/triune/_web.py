"""triune's web server: a Starlette application on uvicorn, in a thread, safe by default.

The screen (and any other page triune serves) builds its routes and hands them to
:class:`WebServer`, which adds what every page needs:

- **Host check.** A request whose ``Host`` is not one of the bound address's names with
  its port (``127.0.0.1:P``, ``localhost:P``, ``[::1]:P`` on loopback; the given host
  with ``allow_remote``) is refused with 421, so a DNS-rebinding page cannot reach it.
- **Same origin and a token for every state change.** A request other than GET, HEAD
  and OPTIONS needs the header ``X-Triune-Token`` with the server's token, and, when it
  carries ``Origin`` or ``Sec-Fetch-Site``, must come from the page's own origin;
  otherwise 403. A cross-site form or ``fetch`` can send neither the header nor the origin.
- **Headers.** A Content-Security-Policy allowing only the server's own scripts, styles
  and connections, no framing (``frame-ancestors 'none'``), ``nosniff``, no referrer.
- **Bounds.** Idle connections are closed after ``idle_timeout`` seconds; at most
  ``max_connections`` are served at once (more get 503); :meth:`WebServer.stop` ends
  every stream and returns within about a second, idle connections or not.

Loopback is the default: binding any other address needs ``allow_remote=True`` and logs
a warning. Needs the extra ``web`` (Starlette and uvicorn).
"""

from __future__ import annotations

import asyncio
import hmac
import ipaddress
import logging
import secrets
import socket
import threading
from collections.abc import Awaitable, Callable, Iterable, MutableMapping
from typing import Any, Self

from triune._extras import require
from triune.errors import StateError, ValidationError

log = logging.getLogger("triune.web")

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

TOKEN_HEADER = "x-triune-token"
SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
SECURITY_HEADERS = {
    "content-security-policy": (
        "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; "
        "img-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'"
    ),
    "x-content-type-options": "nosniff",
    "x-frame-options": "DENY",
    "referrer-policy": "no-referrer",
    "cache-control": "no-store",
}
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


class Guard:
    """ASGI middleware: the host check, the same-origin and token check, the headers."""

    def __init__(self, app: ASGIApp, hosts: Iterable[str], token: str) -> None:
        self.app = app
        self.hosts = frozenset(hosts)
        self.token = token

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope["headers"]}
        host = headers.get("host", "")
        if host not in self.hosts:
            await _refuse(send, 421, f"this server does not answer for the host {host[:80]!r}")
            return
        if scope["method"] not in SAFE_METHODS:
            problem = self._unsafe_problem(headers, host)
            if problem:
                await _refuse(send, 403, problem)
                return

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                message["headers"] = [
                    *message.get("headers", []),
                    *((k.encode(), v.encode()) for k, v in SECURITY_HEADERS.items()),
                ]
            await send(message)

        await self.app(scope, receive, send_with_headers)

    def _unsafe_problem(self, headers: dict[str, str], host: str) -> str | None:
        origin = headers.get("origin")
        if origin is not None and origin != f"http://{host}":
            return f"a state change from another origin ({origin[:80]}) is refused"
        site = headers.get("sec-fetch-site")
        if site is not None and site not in ("same-origin", "none"):
            return f"a state change from a {site[:40]} page is refused"
        given = headers.get(TOKEN_HEADER, "")
        if not hmac.compare_digest(given.encode("latin-1"), self.token.encode("latin-1")):
            return "a state change needs the header X-Triune-Token with the session's token"
        return None


async def _refuse(send: Send, status: int, error: str) -> None:
    import json

    body = json.dumps({"error": error}).encode("utf-8")
    headers = [
        (b"content-type", b"application/json"),
        (b"content-length", str(len(body)).encode()),
        *((k.encode(), v.encode()) for k, v in SECURITY_HEADERS.items()),
    ]
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body})


class Broadcast:
    """Wakes the event streams on the server's loop when a thread publishes something new.

    :attr:`generation` counts the notifications; a stream reads it, looks at the state,
    then waits for a generation beyond the one it read, so no notification is missed.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._waiters: set[tuple[asyncio.AbstractEventLoop, asyncio.Event]] = set()
        self.generation = 0

    def notify(self) -> None:
        """Wake every stream (callable from any thread)."""
        with self._lock:
            self.generation += 1
            waiters = list(self._waiters)
        for loop, event in waiters:
            loop.call_soon_threadsafe(event.set)

    async def wait(self, after: int, timeout: float) -> bool:
        """Wait until the generation passes ``after``; False after ``timeout`` seconds."""
        event = asyncio.Event()
        waiter = (asyncio.get_running_loop(), event)
        with self._lock:
            if self.generation > after:
                return True
            self._waiters.add(waiter)
        try:
            await asyncio.wait_for(event.wait(), timeout)
            return True
        except TimeoutError:
            return False
        finally:
            with self._lock:
                self._waiters.discard(waiter)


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

    Args:
        routes: Starlette routes.
        host: The address to listen on (loopback unless ``allow_remote``).
        port: The port (0: any free one; :attr:`port` says which).
        allow_remote: Allow binding an address other than loopback (logs a warning).
        token: The token state-changing requests must carry (default: a new random one).
        idle_timeout: Seconds an idle connection is kept open.
        max_connections: Connections served at once; more are answered 503.
        name: Names the server in messages.

    Raises:
        MissingExtraError: the extra ``web`` is not installed.
        ValidationError: a remote address without ``allow_remote``, or a bad bound.
        StateError: the address cannot be bound.
    """

    def __init__(
        self,
        routes: list[Any],
        *,
        host: str = "127.0.0.1",
        port: int = 0,
        allow_remote: bool = False,
        token: str | None = None,
        idle_timeout: float = 5.0,
        max_connections: int = 32,
        name: str = "web server",
    ) -> None:
        require_web()
        from starlette.applications import Starlette

        if not is_loopback(host) and not allow_remote:
            raise ValidationError(
                f"{name}: {host} is not this machine's loopback; anyone who can reach it could "
                "drive the page: pass allow_remote (--allow-remote) to serve it anyway"
            )
        if idle_timeout <= 0 or max_connections < 1:
            raise ValidationError(
                f"{name}: idle_timeout must be > 0 and max_connections >= 1, got "
                f"{idle_timeout} and {max_connections}"
            )
        if not is_loopback(host):
            log.warning("%s: serving on %s, reachable from other machines", name, host)
        self.name = name
        self.host = host
        self.token = token or secrets.token_urlsafe(24)
        self.idle_timeout = idle_timeout
        self.max_connections = max_connections
        self.stopping = threading.Event()
        self.broadcast = Broadcast()
        try:
            family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
            self._socket = socket.socket(family, socket.SOCK_STREAM)
            self._socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self._socket.bind((host.strip("[]"), port))
        except OSError as exc:
            self._socket.close()
            raise StateError(f"{name}: cannot listen on {host}:{port}: {exc}") from exc
        self.port = int(self._socket.getsockname()[1])
        self.app = Guard(
            Starlette(routes=routes, exception_handlers={404: _not_found, 405: _not_allowed}),
            self.hosts(),
            self.token,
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

    def start(self) -> None:
        """Start serving; returns once the server accepts connections."""
        import uvicorn

        config = uvicorn.Config(
            self.app,
            log_config=None,
            log_level="warning",
            access_log=False,
            timeout_keep_alive=self.idle_timeout,  # type: ignore[arg-type]  # a float works
            limit_concurrency=self.max_connections,
            timeout_graceful_shutdown=1,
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
    def token(self) -> str:
        """The token a state-changing request must carry in the header ``X-Triune-Token``."""
        return self._web.token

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
