"""The inspector's HTTP routes: the page and its files, and the JSON API of what it inspects.

Both the live inspector (:class:`InspectorServer`) and a replay (:class:`ReplayServer`) serve
these routes; each is an :class:`Inspected`: what the routes ask of it.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncGenerator, Callable, Mapping
from importlib import resources
from typing import Any, Protocol

from triune._web import Stream, WebServer
from triune.errors import ValidationError
from triune.inspector._explainer import NotExplainedError
from triune.inspector._graph_layout import Layouts

_FILES = {
    "inspector.js": "text/javascript; charset=utf-8",
    "table.js": "text/javascript; charset=utf-8",
    "graph.js": "text/javascript; charset=utf-8",
    "changes.js": "text/javascript; charset=utf-8",
    "inspector.css": "text/css; charset=utf-8",
}


READABLE = frozenset({"/", "/mind", "/graph", "/status", "/compare"})
READABLE_UNDER = ("/steps/", "/history/", "/explain/", "/other/history/")


def readable_route(path: str) -> bool:
    """Whether ``path`` is a read-only JSON route (one other origins may be let read)."""
    return path in READABLE or path.startswith(READABLE_UNDER)


def wants_page(headers: Mapping[str, str]) -> bool:
    """Whether a request for ``/`` is a browser's navigation (the page) rather than a read.

    ``Sec-Fetch-Dest: document`` says so. Without it (a browser too old to send it), an
    ``Accept`` that names ``application/xhtml+xml`` and ranks ``text/html`` above
    ``application/json`` does, as every browser's navigation does. Anything else reads the
    mind: a bare request (``*/*``), a script's ``fetch``, and Java's ``HttpURLConnection``,
    whose default ``Accept`` ranks ``text/html`` first but names no XHTML (CST's tools are Java).
    """
    destination = headers.get("sec-fetch-dest")
    if destination is not None:
        return destination in ("document", "iframe")
    ranks = _accepted(headers.get("accept", "*/*"))
    browser = "application/xhtml+xml" in ranks
    return browser and _rank(ranks, "text/html") > _rank(ranks, "application/json")


def _accepted(header: str) -> dict[str, float]:
    """The media ranges of an ``Accept`` header and their weights (a bad weight counts 0)."""
    ranks: dict[str, float] = {}
    for part in header.split(",")[:32]:
        media, *parameters = (p.strip() for p in part.split(";"))
        weight = 1.0
        for parameter in parameters:
            key, _, value = parameter.partition("=")
            if key.strip().lower() == "q":
                try:
                    weight = min(max(float(value), 0.0), 1.0)
                except ValueError:
                    weight = 0.0
        if media:
            ranks[media.lower()] = max(weight, ranks.get(media.lower(), 0.0))
    return ranks


def _rank(ranks: dict[str, float], media: str) -> float:
    """The weight ``ranks`` give ``media``: its own range, else its type's, else ``*/*``."""
    for key in (media, media.split("/")[0] + "/*", "*/*"):
        if key in ranks:
            return ranks[key]
    return 0.0


def page_routes(mind_view: Callable[[], dict[str, Any]]) -> list[Any]:
    """The routes of the page itself: ``/`` (the page, or the mind for a program) and its files.

    ``/`` answers a browser's navigation with the page and any other request with
    ``mind_view()`` (CST's ``MindJson``, as CST's REST server answers at ``/``).
    """
    from starlette.requests import Request
    from starlette.responses import HTMLResponse, JSONResponse, Response
    from starlette.routing import Route

    files = resources.files("triune.inspector").joinpath("page")
    html = files.joinpath("inspector.html").read_text("utf-8")
    contents = {name: files.joinpath(name).read_bytes() for name in _FILES}
    varies = {"vary": "Accept, Sec-Fetch-Dest"}

    async def page(request: Request) -> Response:
        if wants_page(request.headers):
            return HTMLResponse(html, headers=varies)
        return JSONResponse(await asyncio.to_thread(mind_view), headers=varies)

    def static(name: str) -> Any:
        async def serve(request: Request) -> Response:
            return Response(contents[name], media_type=_FILES[name])

        return serve

    return [Route("/", page), *(Route(f"/{name}", static(name)) for name in _FILES)]


MAX_FOLDED = 1000
"""At most this many groups are folded in one ``/graph`` request (more are not looked at)."""
MAX_STEP_DIGITS = 15
"""A step in a path has at most this many digits (more is no step of any run)."""


def step_number(text: str) -> int | None:
    """The step a path names, or ``None`` when it names none (not digits, or too many)."""
    if not (text.isascii() and text.isdigit() and len(text) <= MAX_STEP_DIGITS):
        return None
    return int(text)


class Inspected(Protocol):
    """What the read-only routes ask of a live inspector or a replay."""

    @property
    def web(self) -> WebServer:
        """The web server, for the event stream."""
        ...

    def mind_view(self) -> dict[str, Any]:
        """The mind as CST's ``MindJson``."""
        ...

    def status(self) -> dict[str, Any]:
        """The step, whether it runs, and the steps that can be shown."""
        ...

    def step_view(self, step: int) -> dict[str, Any] | None:
        """A step with every memory's value at its end; ``None``: unknown."""
        ...

    def history(self, what: str, name: str) -> dict[str, list[Any]] | None:
        """A codelet's (``"codelet"``) or memory's history by name; ``None``: unknown."""
        ...

    def explain(self, behavior: str, step: int) -> dict[str, Any]:
        """A behavior at a step, as ``bn explain --json`` (``ValidationError``: none)."""
        ...

    def messages(self, stream: Stream) -> AsyncGenerator[bytes, None]:
        """The event stream's messages."""
        ...


def api_routes(target: Inspected) -> list[Any]:
    """The read-only API, live or replayed.

    ``/mind``, ``/graph`` (its layout; ``?fold=G``, repeatable, folds group ``G``),
    ``/status``, ``/steps/{t}``, ``/history/{codelet|memory}/{name}``,
    ``/explain/{behavior}/{t}`` and ``/events``.
    """
    from starlette.requests import Request
    from starlette.responses import JSONResponse, Response
    from starlette.routing import Route

    async def get_mind(request: Request) -> Response:
        return JSONResponse(await asyncio.to_thread(target.mind_view))

    layouts = Layouts()

    async def get_graph(request: Request) -> Response:
        folded = frozenset(request.query_params.getlist("fold")[:MAX_FOLDED])
        view = await asyncio.to_thread(target.mind_view)
        return JSONResponse(await asyncio.to_thread(layouts, view, folded))

    async def get_status(request: Request) -> Response:
        return JSONResponse(target.status())

    async def get_step(request: Request) -> Response:
        text = request.path_params["step"]
        step = step_number(text)
        view = None if step is None else await asyncio.to_thread(target.step_view, step)
        if view is None:
            return JSONResponse(
                {"error": f"step {text[:20]!r} is not kept or recorded (see /status)"},
                status_code=404,
            )
        return JSONResponse(view)

    async def get_history(request: Request) -> Response:
        what, name = request.path_params["what"], request.path_params["name"]
        answer = None
        if what in ("codelet", "memory"):
            answer = await asyncio.to_thread(target.history, what, name)
        if answer is None:
            return JSONResponse(
                {"error": f"no {what[:20]} {name[:60]!r} in this mind"}, status_code=404
            )
        return JSONResponse(answer)

    async def get_explanation(request: Request) -> Response:
        behavior, text = request.path_params["behavior"], request.path_params["step"]
        step = step_number(text)
        if step is None or step < 1:
            return JSONResponse({"error": f"step {text[:20]!r}: give a step >= 1"}, 404)
        try:
            answer = await asyncio.to_thread(target.explain, behavior, step)
        except NotExplainedError as exc:
            headers = {} if exc.gone else {"Retry-After": "1"}
            return JSONResponse({"error": str(exc)}, status_code=404, headers=headers)
        except ValidationError as exc:
            return JSONResponse({"error": str(exc)}, status_code=404)
        return JSONResponse(answer)

    async def get_events(request: Request) -> Response:
        return target.web.event_stream(target.messages)  # type: ignore[no-any-return]

    return [
        Route("/mind", get_mind),
        Route("/graph", get_graph),
        Route("/status", get_status),
        Route("/steps/{step}", get_step),
        Route("/history/{what}/{name:path}", get_history),  # a name may hold "/"
        Route("/explain/{behavior:path}/{step}", get_explanation),
        Route("/events", get_events),
    ]
