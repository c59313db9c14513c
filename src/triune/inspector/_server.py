"""The inspector's web server: a live mind's page, its JSON API and its stream of steps.

``GET /`` is the page (``/inspector.js``, ``/inspector.css``); ``GET /mind`` the mind in the
shape of CST's ``MindJson``; ``GET /status`` the step, whether it runs, its speed and the
steps kept; ``GET /steps/{t}`` a recorded step with every memory's value as it was then;
``GET /events`` server-sent events, at most eleven a second, each the status, what changed in
the latest step since the last message, and every memory written since the last message
(its value, version and writer).
``POST /control/run``, ``/control/pause``, ``/control/step`` and ``/speed/{s}`` drive
the mind: they need the session's token and the page's own origin, as every state change
on triune's web server does. Read-only otherwise; loopback unless ``allow_remote``.
"""

from __future__ import annotations

import asyncio
import json
import secrets
from collections.abc import AsyncIterator, Callable
from importlib import resources
from pathlib import Path
from typing import Any

from triune._web import ServesPages, WebServer, require_web
from triune.bn import Scenario
from triune.core import Mind, TraceReader
from triune.errors import StateError, ValidationError
from triune.inspector._explainer import Explainer
from triune.inspector._glas_view import GlasView
from triune.inspector._mind_json import mind_json
from triune.inspector._replay import step_from_trace
from triune.inspector._runner import RealTimeRunner, Runner
from triune.inspector._step_log import Shown, StepLog, write_json
from triune.inspector._tick_log import TICK, TickLog

_FILES = {
    "inspector.js": "text/javascript; charset=utf-8",
    "inspector.css": "text/css; charset=utf-8",
}
UPDATES_PER_SECOND = 11
"""How often the event stream sends the latest step while the mind runs (at most)."""


class InspectorServer(ServesPages):
    """Serve a live view of a mind, stepped or in real time, and let the page drive it.

    Args:
        mind: The mind to inspect.
        host: The address to listen on (loopback unless ``allow_remote``).
        port: The port (0: any free one; :attr:`url` says which).
        speed: Steps a second when the page says run (0: as fast as it goes).
        limit: Stop running after this many steps in all.
        trace: A trace store file of this run, for steps older than the page keeps.
        allow_remote: Allow listening on an address other than loopback.
        token: The token controls need (default: a new random one, :attr:`token`).
        keep: How many recent steps the server keeps in memory.
        scenario: For a network file run in the mind (``triune.bn.scenario_mind``), what makes
            a fresh copy of its scenario: ``GET /explain/{behavior}/{t}`` then explains a
            behavior at the mind's step t as ``triune bn explain`` does.
        real_time: Run the mind in real time (run starts it, pause stops it; no single steps
            and no speed): what happens is grouped into ticks of ``tick`` seconds, and the
            page goes back by tick and time.
        tick: The length of a tick in real time, in seconds (default 0.1).

    A mind running on-line GLAS (an action selection codelet among its codelets) also gets
    ``GET /glas``: each learning iteration, and the tree in use with the node the walk is at.

    Use as a context manager, or :meth:`start` and :meth:`stop`.
    """

    def __init__(
        self,
        mind: Mind,
        *,
        host: str = "127.0.0.1",
        port: int = 0,
        speed: float = 10.0,
        limit: int | None = None,
        trace: str | Path | None = None,
        allow_remote: bool = False,
        token: str | None = None,
        keep: int = 10_000,
        scenario: Callable[[], Scenario] | None = None,
        real_time: bool = False,
        tick: float = TICK,
    ) -> None:
        require_web()
        self.mind = mind
        self.trace = None if trace is None else Path(trace)
        self.real_time = real_time
        self.log: StepLog = TickLog(mind, keep, tick) if real_time else StepLog(mind, keep)
        self.runner: Runner | RealTimeRunner = (
            RealTimeRunner(mind) if real_time else Runner(mind, speed, limit)
        )
        self.explainer = None if scenario is None else Explainer(scenario)
        self.glas = GlasView(mind) if GlasView.applies(mind) else None
        self._token = token or secrets.token_urlsafe(24)
        self._web = WebServer(
            self._routes(),
            host=host,
            port=port,
            allow_remote=allow_remote,
            token=self._token,
            name="inspector",
        )

    def stop(self) -> None:
        """Stop stepping and serving; end every stream and join every thread."""
        self.runner.close()
        self._web.stopping.set()
        with self.log.changed:
            self.log.changed.notify_all()
        super().stop()
        self.log.close()
        if self.glas is not None:
            self.glas.close()

    # -- what the routes answer -------------------------------------------------------------

    def status(self) -> dict[str, Any]:
        """The step, whether it runs, the speed, and the first and last steps kept."""
        first, last = self.log.kept()
        return {
            # an int read: no lock (the runner holds it per step); in real time, the last tick
            "step": (last or 0) if self.real_time else self.mind.step_count,
            "mode": "real_time" if self.real_time else "stepped",
            "running": self.runner.running,
            "speed": self.runner.speed,
            "first_kept": first,
            "last_kept": last,
            "recorded": self.trace is not None,
            "network": self.explainer is not None,
            "glas": self.glas is not None,
        }

    def mind_view(self) -> dict[str, Any]:
        """The mind as CST's ``MindJson``."""
        with self.runner.lock:
            return mind_json(self.mind)

    def step_view(self, step: int) -> dict[str, Any] | None:
        """Step ``step``'s summary and every memory's value at its end; ``None``: unknown."""
        summary = self.log.at(step)
        if summary is None and self.trace is not None and self.trace.exists():
            with TraceReader(self.trace) as reader:
                memories = [m.name for m in self.mind.memories]
                return step_from_trace(reader, step, memories, [c.name for c in self.mind.codelets])
        if summary is None:
            return None
        values = self.log.writes_between(-1, step)  # every kept write
        return {**summary, "values": {name: write_json(w) for name, w in values.items()}}

    def history(self, what: str, name: str) -> dict[str, list[Any]] | None:
        """A codelet's or memory's history over the kept steps; ``None``: no such one."""
        if what == "codelet":
            known = name in {c.name for c in self.mind.codelets}
            return self.log.codelet_history(name) if known else None
        known = name in {m.name for m in self.mind.memories}
        return self.log.memory_history(name) if known else None

    # -- routes -------------------------------------------------------------------------------

    def _routes(self) -> list[Any]:
        from starlette.requests import Request
        from starlette.responses import JSONResponse, Response
        from starlette.routing import Route

        async def control(request: Request) -> Response:
            action = request.path_params["action"]
            if action == "run":
                await asyncio.to_thread(self.runner.run)
            elif action == "pause":  # in real time, joins every codelet's thread: not here
                await asyncio.to_thread(self.runner.pause)
            elif action == "step":
                try:
                    await asyncio.to_thread(self.runner.step)
                except StateError as exc:
                    return JSONResponse({"error": str(exc)}, status_code=409)
            else:
                return JSONResponse(
                    {"error": f"no control {action[:20]!r}; controls: run, pause, step"},
                    status_code=404,
                )
            return JSONResponse(self.status())

        async def speed(request: Request) -> Response:
            try:
                self.runner.set_speed(float(request.path_params["speed"]))
            except StateError as exc:
                return JSONResponse({"error": str(exc)}, status_code=409)
            except (ValueError, ValidationError) as exc:
                return JSONResponse({"error": str(exc)}, status_code=400)
            return JSONResponse(self.status())

        async def glas(request: Request) -> Response:
            if self.glas is None:
                return JSONResponse({"error": "this mind runs no GLAS agent"}, status_code=404)
            view = self.glas

            def read() -> dict[str, Any]:
                with self.runner.lock:
                    return view.view()

            return JSONResponse(await asyncio.to_thread(read))

        return [
            *page_routes(self._token),
            *api_routes(self.mind_view, self.status, self.step_view, self._stream, self.history),
            explain_route(self.explainer),
            Route("/glas", glas),
            Route("/control/{action}", control, methods=["POST"]),
            Route("/speed/{speed}", speed, methods=["POST"]),
        ]

    async def _stream(self) -> AsyncIterator[bytes]:
        stopping = self._web.stopping
        clock = asyncio.get_running_loop().time
        period = 1.0 / UPDATES_PER_SECOND
        shown = Shown()
        sent = -1
        uncounted = False  # the last message left the counts and times out
        due = counted = clock() - 1.0
        while not stopping.is_set():
            latest = self.log.latest_kept()
            fresh = latest is not None and latest.step > sent
            if latest is not None and (fresh or uncounted):
                # Counts and times change at every step: while the mind runs, once a second;
                # else at once, and once more after a run, so that they end up right.
                counting = not fresh or not self.runner.running or clock() >= counted + 1.0
                writes = self.log.writes_between(sent, latest.step) if fresh else {}
                sent = latest.step
                counts = None
                if counting:
                    counted = clock()
                    counts = {c.name: c.proc_count for c in self.mind.codelets}
                uncounted = not counting
                news = shown.news(latest, counts)
                message = {"status": self.status(), "step": news, "writes": writes}
                yield b"data: " + json.dumps(message).encode("utf-8") + b"\n\n"
                # A schedule, not a pause after the work (a late message is made up for once).
                due = max(due + period, clock() - period)
                await asyncio.sleep(max(0.0, due - clock()))
            elif not await asyncio.to_thread(self.log.wait, sent, 1.0):
                yield b": keep-alive\n\n"


def page_routes(token: str) -> list[Any]:
    """The routes of the page itself: ``/`` (with the session's token) and its script and style."""
    from starlette.requests import Request
    from starlette.responses import HTMLResponse, Response
    from starlette.routing import Route

    files = resources.files("triune.inspector").joinpath("page")
    html = files.joinpath("inspector.html").read_text("utf-8").replace("{{TOKEN}}", token)
    contents = {name: files.joinpath(name).read_bytes() for name in _FILES}

    async def page(request: Request) -> Response:
        return HTMLResponse(html)

    def static(name: str) -> Any:
        async def serve(request: Request) -> Response:
            return Response(contents[name], media_type=_FILES[name])

        return serve

    return [Route("/", page), *(Route(f"/{name}", static(name)) for name in _FILES)]


def explain_route(explainer: Explainer | None) -> Any:
    """``GET /explain/{behavior}/{t}``: a behavior at the mind's step t, as ``bn explain``."""
    from starlette.requests import Request
    from starlette.responses import JSONResponse, Response
    from starlette.routing import Route

    async def explain(request: Request) -> Response:
        behavior, text = request.path_params["behavior"], request.path_params["step"]
        if explainer is None:
            return JSONResponse({"error": "this mind runs no network file"}, status_code=404)
        if not text.isdigit() or int(text) < 1:
            return JSONResponse({"error": f"step {text[:20]!r}: give a step >= 1"}, 404)
        try:  # the mind's step t is the engine's step t - 1
            answer = await asyncio.to_thread(explainer.explain, behavior, int(text) - 1)
        except ValidationError as exc:
            return JSONResponse({"error": str(exc)}, status_code=404)
        return JSONResponse(answer)

    return Route("/explain/{behavior}/{step}", explain)


History = Callable[[str, str], dict[str, list[Any]] | None]
"""A codelet's (``"codelet"``) or memory's (``"memory"``) history by name; ``None``: unknown."""


def api_routes(
    mind: Callable[[], dict[str, Any]],
    status: Callable[[], dict[str, Any]],
    step: Callable[[int], dict[str, Any] | None],
    stream: Callable[[], AsyncIterator[bytes]],
    history: History,
) -> list[Any]:
    """The read-only API, live or replayed.

    ``/mind``, ``/status``, ``/steps/{t}``, ``/history/{codelet|memory}/{name}`` and
    ``/events``.
    """
    from starlette.requests import Request
    from starlette.responses import JSONResponse, Response, StreamingResponse
    from starlette.routing import Route

    async def get_mind(request: Request) -> Response:
        return JSONResponse(await asyncio.to_thread(mind))

    async def get_status(request: Request) -> Response:
        return JSONResponse(status())

    async def get_step(request: Request) -> Response:
        text = request.path_params["step"]
        view = await asyncio.to_thread(step, int(text)) if text.isdigit() else None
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
            answer = await asyncio.to_thread(history, what, name)
        if answer is None:
            return JSONResponse(
                {"error": f"no {what[:20]} {name[:60]!r} in this mind"}, status_code=404
            )
        return JSONResponse(answer)

    async def get_events(request: Request) -> Response:
        return StreamingResponse(
            stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
        )

    return [
        Route("/mind", get_mind),
        Route("/status", get_status),
        Route("/steps/{step}", get_step),
        Route("/history/{what}/{name}", get_history),
        Route("/events", get_events),
    ]
