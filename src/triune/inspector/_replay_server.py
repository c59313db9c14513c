"""The inspector's page over a recording: ``triune replay FILE`` shows a run step by step."""

from __future__ import annotations

import asyncio
import json
import threading
from collections.abc import AsyncGenerator
from pathlib import Path
from typing import Any

from triune._web import Endpoint, ServesPages, Stream, WebServer, require_web
from triune.errors import FileFormatError, ValidationError
from triune.inspector._divergence import Divergence, first_divergence
from triune.inspector._explainer import KEEP, Explainer, NotExplainedError
from triune.inspector._recording import Recording
from triune.inspector._routes import api_routes, page_routes, readable_route
from triune.inspector._tick_log import TICK

EXPLAINED = 100_000
"""A replay explains at most the first this many steps of a recording."""


class ReplayServer(ServesPages):
    """Serve the inspector's page for a trace store file: every recorded step, read-only.

    The page shows the mind as the recording's first snapshot describes it, and the slider
    goes to any recorded step; a recording of a mind in real time (its events have no step)
    is shown in ticks of ``tick`` seconds from its first event, as the live inspector shows
    one. Nothing can be changed: there are no controls. A recording
    that kept its network file (as ``triune inspect FILE --record`` does) also explains any
    behavior at any step (``GET /explain/{behavior}/{t}``): a copy of the kept file runs in
    a thread of its own up to the recording's last step as soon as the replay starts (the
    first :data:`EXPLAINED` steps of a longer recording), and a step it has not reached yet
    is answered 404 with ``Retry-After``. Every request needs the sign-in, as on the live
    inspector.

    With ``compare``, a second recording of a stepped mind is read beside the first: its
    charts are drawn over the first's (``GET /other/history/{what}/{name}``), and, in a
    thread from the start, the two are compared step by step, turns and writes, until the
    first step where they part (``GET /compare``, :meth:`divergence`).

    Args:
        path: The trace store file (recorded with the mind's snapshot, as ``--record`` does).
        endpoint: Where the page is served and the token that signs in (loopback, any free
            port and a new random token by default). The keywords ``host``, ``port``,
            ``allow_remote`` and ``token`` still work for this release, with a warning.
        tick: For a recording of a mind in real time, the length of a tick, in seconds.
        compare: Another recording to compare with this one.

    Raises:
        FileFormatError: not a trace store, or one without a snapshot of a mind; or, with
            ``compare``, a recording of a mind in real time (it has no steps to compare).
    """

    def __init__(
        self,
        path: str | Path,
        *,
        endpoint: Endpoint | None = None,
        tick: float = TICK,
        compare: str | Path | None = None,
        **old: Any,
    ) -> None:
        require_web()
        endpoint = Endpoint.given(endpoint, old, "ReplayServer")
        self.recording = Recording(path, tick)
        """The recording served."""
        self.other = None if compare is None else Recording(compare, tick)
        """The recording compared with this one (``triune replay A B``), or ``None``."""
        for recording in (self.recording, self.other) if self.other is not None else ():
            if recording.ticks_from is not None:
                raise FileFormatError(
                    f"{recording.path}: a recording of a mind in real time has no steps to "
                    "compare; compare two recordings of stepped minds"
                )
        self.explainer = None
        network = self.recording.network
        if network is not None and self.ticks_from is None and self.last_step:
            self.explainer = Explainer(network, max(KEEP, min(self.last_step, EXPLAINED)))
        self._compared = threading.Event()
        self._divergence: Divergence | None = None
        self._web = WebServer(self._routes(), endpoint, name="replay", readable=readable_route)

    @property
    def path(self) -> Path:
        """The trace store file served."""
        return self.recording.path

    @property
    def tick(self) -> float:
        """For a recording of a mind in real time, the length of a tick, in seconds."""
        return self.recording.tick

    @property
    def last_step(self) -> int | None:
        """The last step (or tick) recorded; ``None``: none."""
        return self.recording.last_step

    @property
    def ticks_from(self) -> float | None:
        """For a recording of a mind in real time, when its ticks count from (else ``None``)."""
        return self.recording.ticks_from

    @property
    def mind(self) -> dict[str, Any]:
        """The mind as the recording describes it (CST's ``MindJson``)."""
        return self.recording.mind

    def start(self) -> ReplayServer:
        """Start serving, the explainer and the comparison running ahead; return self."""
        super().start()
        if self.explainer is not None and self.last_step:
            self.explainer.run_ahead(min(self.last_step, EXPLAINED))
        if self.other is not None:
            threading.Thread(target=self._compare, name="replay-compare", daemon=True).start()
        return self

    def _compare(self) -> None:
        assert self.other is not None
        self._divergence = first_divergence(self.recording.steps_done(), self.other.steps_done())
        self._compared.set()

    def divergence(self, timeout: float | None = None) -> tuple[bool, Divergence | None]:
        """Whether the comparison is done (within ``timeout`` s), and where the runs part.

        Where: ``None`` if they never do, or while it is not known yet.
        """
        done = self._compared.wait(timeout)
        return done, self._divergence

    def comparison_line(self) -> str:
        """Once the comparison is done, one line saying where the two runs part, or not."""
        _, found = self.divergence()
        a, b = self.names()
        if found is None:
            return f"{a} and {b} agree at every one of their {self.last_step or 0} steps"
        return found.sentence(a, b)

    def stop(self) -> None:
        """Stop serving and explaining."""
        super().stop()
        if self.explainer is not None:
            self.explainer.close()

    def status(self) -> dict[str, Any]:
        """The last recorded step, and the steps that can be shown."""
        return {
            "step": self.last_step or 0,
            "running": False,
            "speed": 0.0,
            "first_kept": 1 if self.last_step else None,
            "last_kept": self.last_step,
            "recorded": True,
            "replay": True,
            "mode": "stepped" if self.ticks_from is None else "real_time",
            "network": self.explainer is not None,
            "compare": None if self.other is None else self.names(),
        }

    def names(self) -> list[str]:
        """The two recordings' names as the page and the command line say them."""
        assert self.other is not None
        a, b = self.path.name, self.other.path.name
        return [str(self.path), str(self.other.path)] if a == b else [a, b]

    def step_view(self, step: int) -> dict[str, Any] | None:
        """A recorded step (or tick) with every memory's value at its end; ``None``: none."""
        return self.recording.step_view(step)

    def history(self, what: str, name: str) -> dict[str, list[Any]] | None:
        """A codelet's or memory's recorded history; ``None``: the recording has no such one."""
        return self.recording.history(what, name)

    def mind_view(self) -> dict[str, Any]:
        """The mind as the recording's first snapshot describes it."""
        return self.mind

    def explain(self, behavior: str, step: int) -> dict[str, Any]:
        """Behavior ``behavior`` at the recording's step ``step``, as ``bn explain --json``.

        Raises:
            ValidationError: no kept network, no such behavior, or a step the explainer has
                not reached yet or never will (:class:`NotExplainedError`).
        """
        if self.explainer is None:
            raise ValidationError("this recording kept no network file")
        last = min(self.last_step or 0, EXPLAINED)
        if not 1 <= step <= last:
            raise NotExplainedError(
                f"step {step} is not a step the replay explains (1 to {last})", gone=True
            )
        return self.explainer.explain(behavior, step - 1)  # the engine counts from 0

    def _routes(self) -> list[Any]:
        return [*page_routes(self.mind_view), *api_routes(self), *self._comparison_routes()]

    def _comparison_routes(self) -> list[Any]:
        """``/compare`` (where the runs part) and ``/other/history/...`` (the other run's)."""
        from starlette.requests import Request
        from starlette.responses import JSONResponse, Response
        from starlette.routing import Route

        async def compared(request: Request) -> Response:
            if self.other is None:
                return JSONResponse({"error": "this replay compares no recordings"}, 404)
            done, found = self.divergence(0)
            answer = {"done": done, "names": self.names(), "divergence": None}
            if found is not None:
                answer["divergence"] = {
                    **found.to_json(),
                    "sentence": found.sentence(*self.names()),
                }
            return JSONResponse(answer)

        async def other_history(request: Request) -> Response:
            what, name = request.path_params["what"], request.path_params["name"]
            answer = None
            if self.other is not None and what in ("codelet", "memory"):
                answer = await asyncio.to_thread(self.other.history, what, name)
            if answer is None:
                return JSONResponse(
                    {"error": f"no {what[:20]} {name[:60]!r} in the other run"}, 404
                )
            return JSONResponse(answer)

        return [
            Route("/compare", compared),
            Route("/other/history/{what}/{name:path}", other_history),
        ]

    async def messages(self, stream: Stream) -> AsyncGenerator[bytes, None]:
        """The last recorded step once, then keep-alives (a recording does not change)."""
        last = self.last_step
        view = None if last is None else await asyncio.to_thread(self.step_view, last)
        if view is not None:
            writes = {n: [w["value"], w["version"], w["writer"]] for n, w in view["values"].items()}
            message = {"status": self.status(), "step": view, "writes": writes}
            yield b"data: " + json.dumps(message).encode("utf-8") + b"\n\n"
        while stream.open:
            if not await stream.wait(stream.broadcast.generation, 1.0) and stream.open:
                yield b": keep-alive\n\n"
