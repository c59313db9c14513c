"""A recorded run as the inspector's page reads it: its mind, any step, any history."""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from triune._checks import finite
from triune.errors import FileFormatError
from triune.inspector._divergence import TURNS, StepDone
from triune.inspector._explainer import recorded_network
from triune.inspector._network_replay import NetworkRecording, is_network_recording
from triune.inspector._replay import (
    codelet_history_from_trace,
    memory_history_from_trace,
    mind_from_snapshot,
    step_from_trace,
    summary_of,
    tick_from_trace,
)
from triune.inspector._tick_log import TICK
from triune.trace import TraceReader


class Recording:
    """A trace store file recorded with the mind's snapshot (``--record``), read step by step.

    A recording of a network run on the engine (``triune bn run --record``) is shown as a
    mind's; one of a mind in real time (its events have no step) in ticks of ``tick`` seconds
    from its first event.

    Raises:
        FileFormatError: not a trace store, or one without a snapshot of a mind.
    """

    def __init__(self, path: str | Path, tick: float = TICK) -> None:
        self.path = Path(path)
        self.tick = finite(tick, "replay", "tick", 0.001, 3600.0)
        with TraceReader(self.path) as reader:
            snapshots = reader.snapshots()
            self.last_step = reader.last_step
            self.network = recorded_network(reader)
            """The network file the recording kept (``None``: none)."""
            span = reader.time_span()
            on_engine = is_network_recording(reader)
        self.network_run = NetworkRecording(self.path) if on_engine else None
        """For a recording of a network run on the engine, its steps shown as a mind's."""
        if self.network_run is not None:
            self.last_step = self.network_run.last_step
        # A recording without steps is of a mind in real time: shown tick by tick.
        self.ticks_from = None if self.last_step is not None or span is None else span[0]
        """For a recording of a mind in real time, when its first event happened (its ticks
        count from then); ``None`` for a stepped one."""
        if self.ticks_from is not None and span is not None:
            self.last_step = int((span[1] - span[0]) // self.tick) + 1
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

    def steps_done(self) -> Iterator[StepDone]:
        """What each recorded step did, from the first (a stepped recording only)."""
        if self.network_run is not None:
            for step in range(1, (self.last_step or 0) + 1):
                view = self.network_run.step_view(step)
                if view is not None:
                    yield StepDone.of(view)
            return
        with TraceReader(self.path) as reader:
            events = reader.stepped((*TURNS, "memory_written"))
            for step, grouped in itertools.groupby(events, key=lambda e: int(e.step or 0)):
                yield StepDone.of(summary_of(step, list(grouped)))
