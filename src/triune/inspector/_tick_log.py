"""A real-time mind's recent history for the inspector: its events grouped into ticks."""

from __future__ import annotations

import threading
from typing import Any

from triune._checks import finite
from triune._jsonable import to_jsonable
from triune.core import (
    Codelet,
    CodeletFailed,
    CodeletFailure,
    CodeletRan,
    CodeletSkipped,
    Event,
    MemoryWritten,
    Mind,
    WorkspaceBroadcast,
)
from triune.inspector._kept import PLAIN, Kept, Written
from triune.inspector._step_log import KEEP, StepLog

TICK = 0.1
"""The default length of a tick, in seconds."""


class TickLog(StepLog):
    """The recent ticks of a mind running in real time, one summary each.

    A real-time mind has no steps: each codelet runs in its own thread at its own period.
    The log groups what happens into ticks of ``period`` seconds, numbered from 1 in the
    order they end; a tick in which nothing happened is not kept. A tick's summary has the
    shape of a step's (:class:`StepLog`), with ``step`` the tick's number and ``time`` when
    it ended: each codelet's last turn in it, each memory's last write in it (the value as
    written), and the activations when it ended.

    Args:
        mind: The mind to follow (it may be started and stopped at will).
        keep: How many recent ticks to keep.
        period: The length of a tick, in seconds.
    """

    def __init__(self, mind: Mind, keep: int = KEEP, period: float = TICK) -> None:
        self.period = finite(period, "inspector", "tick", 0.001, 3600.0)
        self._lock = threading.Lock()
        self._turns: dict[str, tuple[CodeletFailure | str | None, float]] = {}
        self._writes: dict[str, tuple[Any, int, str | None]] = {}
        self._count = 0
        self._stopping = threading.Event()
        super().__init__(mind, keep)
        self._thread = threading.Thread(target=self._tick, name="triune:ticks", daemon=True)
        self._thread.start()

    def _follow(self) -> Any:
        kinds = [CodeletRan, CodeletSkipped, CodeletFailed, MemoryWritten, WorkspaceBroadcast]
        return self.mind.events.subscribe(self._heard, kinds)

    def close(self) -> None:
        """Stop following the mind, and stop ticking."""
        self._stopping.set()
        self._thread.join()
        super().close()

    def _heard(self, event: Event) -> None:
        with self._lock:
            if type(event) is MemoryWritten:
                value = event.value
                plain = value if type(value) in PLAIN else to_jsonable(value)
                self._writes[event.memory] = (plain, event.version, event.writer)
            elif isinstance(event, CodeletRan):
                self._turns[event.codelet] = (None, event.seconds)
            elif isinstance(event, CodeletSkipped):
                self._turns[event.codelet] = (event.reason, 0.0)
            elif isinstance(event, CodeletFailed):
                self._turns[event.codelet] = (event.failure, 0.0)
            elif isinstance(event, WorkspaceBroadcast):
                self._spotlights.append(to_jsonable(event.spotlight))

    def _tick(self) -> None:
        while not self._stopping.wait(self.period):
            self.end_tick()

    def end_tick(self) -> int | None:
        """End the tick under way now; return its number, or ``None`` if nothing happened."""
        with self._lock:
            turns, self._turns = self._turns, {}
            writes, self._writes = self._writes, {}
            spotlights, self._spotlights = self._spotlights, []
        if not (turns or writes or spotlights):
            return None
        codelets = {c.name: c for c in self.mind.codelets}
        names = tuple(n for n in turns if n in codelets)
        self._count += 1
        self._keep(
            Kept(
                self._count,
                (names, tuple(turns[n][0] for n in names), tuple(turns[n][1] for n in names)),
                Codelet.levels_of([codelets[n] for n in names]),
                Written.of(
                    tuple(writes),
                    tuple(w[0] for w in writes.values()),
                    tuple(w[1] for w in writes.values()),
                    tuple(w[2] for w in writes.values()),
                ),
                spotlights,
            )
        )
        return self._count
