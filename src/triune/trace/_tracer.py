"""Tracing stepped runs: which codelets ran, what they wrote, what was broadcast."""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from triune._checks import whole
from triune._jsonable import to_jsonable
from triune.core import (
    CodeletFailed,
    CodeletFailure,
    CodeletRan,
    CodeletSkipped,
    Event,
    Memory,
    MemoryContainer,
    MemoryWritten,
    Mind,
    Spotlight,
    WorkspaceBroadcast,
)


@dataclass(frozen=True)
class Write:
    """A memory that changed during a cycle, as it was at the end of the cycle.

    Attributes:
        memory: Its name.
        version: Its version after the cycle.
        info: Its info as JSON data (a container: each member's info, by name).
        evaluation: Its evaluation (``None`` for a container).
    """

    memory: str
    version: int
    info: Any
    evaluation: float | None


@dataclass(frozen=True)
class CycleRecord:
    """What happened in one cognitive cycle.

    Attributes:
        step: The cycle's number.
        ran: Codelets whose ``proc()`` was called, in the order they ran.
        skipped: Codelets below their threshold, or on-change with no change.
        failures: What codelets raised during the cycle.
        writes: The memories that changed, in creation order.
        spotlights: The global workspaces' decisions made in the cycle.
    """

    step: int
    ran: tuple[str, ...]
    skipped: tuple[str, ...]
    failures: tuple[CodeletFailure, ...]
    writes: tuple[Write, ...]
    spotlights: tuple[Spotlight, ...]

    def to_json(self) -> dict[str, Any]:
        """The record as JSON data."""
        return {
            "step": self.step,
            "ran": list(self.ran),
            "skipped": list(self.skipped),
            "failures": [
                {k: to_jsonable(v) for k, v in vars(f).items() if k != "traceback"}
                for f in self.failures
            ],
            "writes": [to_jsonable(w) for w in self.writes],
            "spotlights": [to_jsonable(s) for s in self.spotlights],
        }


TRACE_KEEP = 10_000
"""How many recent cycles a :class:`Tracer` keeps by default."""


class Tracer:
    """Steps a mind and records each cycle from the events it publishes; it changes nothing.

    Examples:
        >>> from triune import Mind
        >>> tracer = Tracer(Mind())
        >>> [r.step for r in tracer.run(2)]
        [1, 2]
    """

    def __init__(self, mind: Mind, keep: int = TRACE_KEEP) -> None:
        keep = whole(keep, "tracer", "keep", 1)
        self.mind = mind
        self.records: deque[CycleRecord] = deque(maxlen=keep)
        """The most recent cycles recorded, at most ``keep`` of them (older ones are dropped,
        so that a mind can be traced for days in bounded memory)."""

    def step(self) -> CycleRecord:
        """Run one cycle of the mind and return (and keep) its record."""
        mind = self.mind
        heard = _Cycle()
        unsubscribe = mind.events.subscribe(heard.hear)
        try:
            step = mind.step()
        finally:
            unsubscribe()
        record = heard.record(step, mind)
        self.records.append(record)
        return record

    def run(self, steps: int) -> list[CycleRecord]:
        """Run ``steps`` cycles and return their records."""
        return [self.step() for _ in range(steps)]


class _Cycle:
    """What one cycle's events said."""

    def __init__(self) -> None:
        self.ran: list[str] = []
        self.skipped: set[str] = set()
        self.failures: list[CodeletFailure] = []
        self.written: set[str] = set()
        self.spotlights: list[Spotlight] = []

    def hear(self, event: Event) -> None:
        if isinstance(event, CodeletRan):
            self.ran.append(event.codelet)
        elif isinstance(event, CodeletSkipped):
            self.skipped.add(event.codelet)
        elif isinstance(event, CodeletFailed):
            self.failures.append(event.failure)
            if event.failure.phase == "proc":  # it ran, and raised
                self.ran.append(event.codelet)
            else:
                self.skipped.add(event.codelet)
        elif isinstance(event, MemoryWritten):
            self.written.add(event.memory)
        elif isinstance(event, WorkspaceBroadcast):
            self.spotlights.append(event.spotlight)

    def record(self, step: int, mind: Mind) -> CycleRecord:
        """The cycle's record; codelets removed during the cycle are left out."""
        present = {c.name for c in mind.codelets}
        ran = tuple(name for name in self.ran if name in present)
        skipped = tuple(c.name for c in mind.codelets if c.name in self.skipped)
        writes = tuple(_write(m) for m in mind.memories if m.name in self.written)
        return CycleRecord(step, ran, skipped, tuple(self.failures), writes, tuple(self.spotlights))


def _write(m: Memory) -> Write:
    if isinstance(m, MemoryContainer):
        members = {
            member.name: to_jsonable(member.info)
            for member in m.members
            if not isinstance(member, MemoryContainer)
        }
        return Write(m.name, m.version, members, None)
    return Write(m.name, m.version, to_jsonable(m.info), m.evaluation)


def show(value: Any) -> str:
    """A short, deterministic rendering of a value: floats to 4 significant digits."""
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {show(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(show(v) for v in value) + "]"
    return repr(value)


def format_cycle(record: CycleRecord) -> str:
    """A readable, deterministic text of one cycle (no wall-clock times in it)."""
    lines = [f"cycle {record.step}"]
    lines.append("  ran        " + (", ".join(record.ran) or "-"))
    if record.skipped:
        lines.append("  skipped    " + ", ".join(record.skipped))
    for i, w in enumerate(record.writes):
        head = "  wrote      " if i == 0 else "             "
        evaluation = f", evaluation {show(w.evaluation)}" if w.evaluation else ""
        lines.append(f"{head}{w.memory} = {show(w.info)}  (v{w.version}{evaluation})")
    if not record.writes:
        lines.append("  wrote      -")
    for s in record.spotlights:
        if s.coalition:
            lines.append(
                f"  spotlight  coalition [{', '.join(s.coalition)}] at activation "
                f"{show(s.activation)}"
            )
            lines.append("  broadcast  " + ", ".join(s.contents))
        else:
            lines.append("  spotlight  no coalition competes; nothing broadcast")
    for f in record.failures:
        lines.append(f"  FAILED     {f.codelet} in {f.phase}(): {f.type}: {f.message}")
    return "\n".join(lines)
