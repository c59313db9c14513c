"""The inspector's page over a recording: ``triune replay FILE`` shows a run step by step."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncGenerator
from pathlib import Path
from typing import Any

from triune._checks import finite
from triune._web import Endpoint, ServesPages, Stream, WebServer, require_web
from triune.errors import FileFormatError, ValidationError
from triune.inspector._explainer import KEEP, Explainer, NotExplainedError, recorded_network
from triune.inspector._network_replay import NetworkRecording, is_network_recording
from triune.inspector._replay import (
    codelet_history_from_trace,
    memory_history_from_trace,
    mind_from_snapshot,
    step_from_trace,
    tick_from_trace,
)
from triune.inspector._routes import api_routes, page_routes, readable_route
from triune.inspector._tick_log import TICK
from triune.trace import TraceReader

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

    Args:
        path: The trace store file (recorded with the mind's snapshot, as ``--record`` does).
        endpoint: Where the page is served and the token that signs in (loopback, any free
            port and a new random token by default). The keywords ``host``, ``port``,
            ``allow_remote`` and ``token`` still work for this release, with a warning.
        tick: For a recording of a mind in real time, the length of a tick, in seconds.

    Raises:
        FileFormatError: not a trace store, or one without a snapshot of a mind.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        endpoint: Endpoint | None = None,
        tick: float = TICK,
        **old: Any,
    ) -> None:
        require_web()
        endpoint = Endpoint.given(endpoint, old, "ReplayServer")
        self.path = Path(path)
        self.tick = finite(tick, "replay", "tick", 0.001, 3600.0)
        with TraceReader(self.path) as reader:
            snapshots = reader.snapshots()
            self.last_step = reader.last_step
            network = recorded_network(reader)
            span = reader.time_span()
            on_engine = is_network_recording(reader)
        self.network_run = NetworkRecording(self.path) if on_engine else None
        """For a recording of a network run on the engine (``triune bn run --record``), its
        steps shown as a mind's; ``None`` for a recording of a mind."""
        if self.network_run is not None:
            self.last_step = self.network_run.last_step
        # A recording without steps is of a mind in real time: shown tick by tick.
        self.ticks_from = None if self.last_step is not None or span is None else span[0]
        """For a recording of a mind in real time, when its first event happened (its ticks
        count from then); ``None`` for a stepped one."""
        if self.ticks_from is not None and span is not None:
            self.last_step = int((span[1] - span[0]) // self.tick) + 1
        self.explainer = None
        if network is not None and self.ticks_from is None and self.last_step:
            self.explainer = Explainer(network, max(KEEP, min(self.last_step, EXPLAINED)))
        if self.network_run is not None:
            self.mind = self.network_run.mind
        elif snapshots:
            self.mind = mind_from_snapshot(snapshots[0][1], None if span is None else span[0])
        else:
            raise FileFormatError(
                f"{self.path}: the recording has no snapshot of a mind nor a network's steps to "
                "show (record with --record, or TraceRecorder.of_mind)"
            )
        self._names = [m["name"] for m in self.mind["memories"]]
        self._codelets = [c["name"] for c in self.mind["codelets"]]
        self._web = WebServer(self._routes(), endpoint, name="replay", readable=readable_route)

    def start(self) -> ReplayServer:
        """Start serving (and the explainer's copy of the network running ahead); return self."""
        super().start()
        if self.explainer is not None and self.last_step:
            self.explainer.run_ahead(min(self.last_step, EXPLAINED))
        return self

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
        }

    def step_view(self, step: int) -> dict[str, Any] | None:
        """A recorded step (or tick) with every memory's value at its end; ``None``: none."""
        if not 1 <= step <= (self.last_step or 0):
            return None
        if self.network_run is not None:
            return self.network_run.step_view(step)
        with TraceReader(self.path) as reader:
            if self.ticks_from is not None:
                return tick_from_trace(reader, step, self.ticks_from, self.tick, self._names)
            return step_from_trace(reader, step, self._names, self._codelets)

    def history(self, what: str, name: str) -> dict[str, list[Any]] | None:
        """A codelet's or memory's recorded history; ``None``: the recording has no such one."""
        kind = "codelets" if what == "codelet" else "memories"
        if name not in {entry["name"] for entry in self.mind[kind]}:
            return None
        if self.network_run is not None:
            return self.network_run.history(what, name)
        with TraceReader(self.path) as reader:
            if what == "codelet":
                return codelet_history_from_trace(reader, name)
            return memory_history_from_trace(reader, name)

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
        return [*page_routes(self.mind_view), *api_routes(self)]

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
