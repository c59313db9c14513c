"""The middleware in front of every page triune serves: host, sign-in, origin, headers.

A request goes through these checks, in order:

1. **Host.** A ``Host`` that is not one of the bound address's names with its port is
   refused with 421, so a page that rebinds its domain name to 127.0.0.1 reaches nothing.
2. **Sign-in** (as Jupyter's server does it). ``GET /sign-in?token=TOKEN`` with the server's
   token sets an HttpOnly, SameSite=Strict cookie named for the port and answers with a page
   that goes on to ``/`` from the server's own origin. Every other request needs that cookie
   or the header ``Authorization: Bearer TOKEN`` (a program's way in); ``X-Triune-Token:
   TOKEN`` still works for one release and logs a warning once. Without any of them: 401,
   a page (or a JSON error) saying how to sign in, and never the token.
3. **Origin.** A state change (any method but GET, HEAD and OPTIONS) that carries ``Origin``
   or ``Sec-Fetch-Site`` must come from the page's own origin; otherwise 403.
4. **Headers.** Every answer gets a strict Content-Security-Policy, ``nosniff``, no framing,
   no referrer and no caching.

**Other origins** (off unless the server names them): a page at an origin in ``origins`` may
read the routes ``readable`` accepts (read-only JSON) with GET, as CORS lets it: a preflight
(``OPTIONS`` with ``Access-Control-Request-Method: GET``) from such an origin is answered 204
before any sign-in, since browsers send it without credentials, and the answers to that
origin carry ``Access-Control-Allow-Origin`` naming it (never ``*``). Such a request may also
sign in with ``?token=TOKEN`` in its address, for viewers that send no header of their own
(the token then shows in that viewer's address bar, history and logs: give it only to a
viewer on this machine). A preflight from any other origin gets 403.
"""

from __future__ import annotations

import hmac
import json
import logging
from collections.abc import Awaitable, Callable, Collection, Iterable, MutableMapping
from typing import Any
from urllib.parse import parse_qs

log = logging.getLogger("triune.web")

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

SIGN_IN_PATH = "/sign-in"
DEPRECATED_TOKEN_HEADER = "x-triune-token"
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

_PAGE = """<!doctype html>
<html lang="en">
<head><meta charset="utf-8">{head}<title>{title}</title></head>
<body><h1>{title}</h1>{body}</body>
</html>
"""
_SIGNED_IN = _PAGE.format(
    head='<meta http-equiv="refresh" content="0; url=/">',
    title="Signed in",
    body='<p>You are signed in. <a href="/">Go on to the page</a>.</p>',
)


def cookie_name(port: int) -> str:
    """The sign-in cookie of the server on ``port``: cookies ignore ports, so its name does not."""
    return f"triune-{port}"


class Guard:
    """ASGI middleware: the host check, the sign-in, the origin check and the headers.

    Args:
        app: The application behind it.
        hosts: The ``Host`` values it answers for.
        token: The server's token.
        cookie: The name of the sign-in cookie.
        name: The server's name, for the log.
        origins: Other origins that may read the ``readable`` routes (none by default).
        readable: Which paths other origins may read (GET only).
    """

    def __init__(
        self,
        app: ASGIApp,
        hosts: Iterable[str],
        token: str,
        cookie: str,
        name: str,
        *,
        origins: Collection[str] = (),
        readable: Callable[[str], bool] = lambda path: False,
    ) -> None:
        self.app = app
        self.hosts = frozenset(hosts)
        self._token = token.encode("utf-8")
        self.cookie = cookie
        self.name = name
        self.origins = frozenset(origins)
        self.readable = readable
        self._warned = False

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope["headers"]}
        host = headers.get("host", "")
        if host not in self.hosts:
            await refuse(send, 421, f"this server does not answer for the host {host[:80]!r}")
            return
        if scope["path"] == SIGN_IN_PATH:
            await self._sign_in(scope, send)
            return
        foreign = self._foreign_reader(scope, headers)
        if scope["method"] == "OPTIONS" and "access-control-request-method" in headers:
            await self._preflight(send, headers, foreign)
            return
        if not (self._signed_in(headers) or (foreign and self._token_in_query(scope))):
            await self._ask_to_sign_in(send, headers)
            return
        if scope["method"] not in SAFE_METHODS:
            problem = _foreign_problem(headers, host)
            if problem:
                await refuse(send, 403, problem)
                return

        extra = _security_headers() + (_cors_headers(headers["origin"]) if foreign else [])

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                message["headers"] = [*message.get("headers", []), *extra]
            await send(message)

        await self.app(scope, receive, send_with_headers)

    def _foreign_reader(self, scope: Scope, headers: dict[str, str]) -> bool:
        """Whether the request is a read of a readable route from an allowed other origin."""
        method = headers.get("access-control-request-method", scope["method"])
        return (
            headers.get("origin") in self.origins
            and method in ("GET", "HEAD")
            and self.readable(scope["path"])
        )

    async def _preflight(self, send: Send, headers: dict[str, str], allowed: bool) -> None:
        if not allowed:
            await refuse(send, 403, "this server lets no page of that origin read that route")
            return
        cors = [
            *_cors_headers(headers["origin"]),
            (b"access-control-allow-methods", b"GET, HEAD"),
            (b"access-control-allow-headers", b"Authorization"),
            (b"access-control-max-age", b"600"),
        ]
        await send(
            {"type": "http.response.start", "status": 204, "headers": cors + _security_headers()}
        )
        await send({"type": "http.response.body", "body": b""})

    def _token_in_query(self, scope: Scope) -> bool:
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"), max_num_fields=4)
        given = query.get("token", [""])[0]
        return bool(given) and self._matches(given)

    def _matches(self, given: str) -> bool:
        return hmac.compare_digest(given.encode("utf-8", "replace"), self._token)

    def _signed_in(self, headers: dict[str, str]) -> bool:
        cookie = _cookies(headers.get("cookie", "")).get(self.cookie)
        if cookie is not None and self._matches(cookie):
            return True
        scheme, _, credentials = headers.get("authorization", "").partition(" ")
        if scheme.lower() == "bearer" and self._matches(credentials.strip()):
            return True
        deprecated = headers.get(DEPRECATED_TOKEN_HEADER)
        if deprecated is not None and self._matches(deprecated):
            if not self._warned:
                self._warned = True
                log.warning(
                    "%s: the header X-Triune-Token is deprecated and goes in the next release; "
                    "send Authorization: Bearer TOKEN instead",
                    self.name,
                )
            return True
        return False

    async def _sign_in(self, scope: Scope, send: Send) -> None:
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"), max_num_fields=4)
        given = query.get("token", [""])[0]
        if scope["method"] != "GET" or not self._matches(given):
            await _page(
                send,
                401,
                "This sign-in address is not valid",
                "<p>The server prints a new sign-in address each time it starts; open the one "
                "it printed last.</p>",
            )
            return
        cookie = f"{self.cookie}={given}; HttpOnly; SameSite=Strict; Path=/"
        body = _SIGNED_IN.encode("utf-8")
        await send(
            {
                "type": "http.response.start",
                "status": 200,
                "headers": [
                    (b"content-type", b"text/html; charset=utf-8"),
                    (b"content-length", str(len(body)).encode()),
                    (b"set-cookie", cookie.encode("latin-1")),
                    *_security_headers(),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    async def _ask_to_sign_in(self, send: Send, headers: dict[str, str]) -> None:
        how = (
            "open the sign-in address the server printed when it started (it ends in "
            f"{SIGN_IN_PATH}?token=...), or send the header Authorization: Bearer with the "
            "token of its --token-file"
        )
        if "text/html" in headers.get("accept", ""):
            await _page(send, 401, "Sign in first", f"<p>To see this page, {how}.</p>")
        else:
            await refuse(send, 401, f"sign in first: {how}")


def _cookies(header: str) -> dict[str, str]:
    """The cookies of a ``Cookie`` header by name (a malformed pair is ignored)."""
    out: dict[str, str] = {}
    for pair in header.split(";")[:64]:
        name, equals, value = pair.strip().partition("=")
        if equals:
            out.setdefault(name, value.strip('"'))
    return out


def _foreign_problem(headers: dict[str, str], host: str) -> str | None:
    origin = headers.get("origin")
    if origin is not None and origin != f"http://{host}":
        return f"a state change from another origin ({origin[:80]}) is refused"
    site = headers.get("sec-fetch-site")
    if site is not None and site not in ("same-origin", "none"):
        return f"a state change from a {site[:40]} page is refused"
    return None


def _cors_headers(origin: str) -> list[tuple[bytes, bytes]]:
    return [(b"access-control-allow-origin", origin.encode("latin-1")), (b"vary", b"Origin")]


def _security_headers() -> list[tuple[bytes, bytes]]:
    return [(k.encode(), v.encode()) for k, v in SECURITY_HEADERS.items()]


async def refuse(send: Send, status: int, error: str) -> None:
    """Answer ``status`` with the JSON ``{"error": error}`` and the security headers."""
    body = json.dumps({"error": error}).encode("utf-8")
    await _answer(send, status, body, b"application/json")


async def _page(send: Send, status: int, title: str, body: str) -> None:
    html = _PAGE.format(head="", title=title, body=body).encode("utf-8")
    await _answer(send, status, html, b"text/html; charset=utf-8")


async def _answer(send: Send, status: int, body: bytes, media_type: bytes) -> None:
    headers = [
        (b"content-type", media_type),
        (b"content-length", str(len(body)).encode()),
        *_security_headers(),
    ]
    if status == 401:
        headers.append((b"www-authenticate", b'Bearer realm="triune"'))
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body})
