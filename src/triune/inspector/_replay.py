"""A recorded run, read back for the inspector's page: the mind as it was, step by step."""

from __future__ import annotations

import time
from bisect import bisect_right
from collections.abc import Callable
from typing import Any

from triune.inspector._mind_json import STAMPED_BY_CYCLE
from triune.trace import RecordedEvent, TraceReader


def mind_from_snapshot(snapshot: dict[str, Any], started: float | None = None) -> dict[str, Any]:
    """The first snapshot of a recording in the shape of CST's ``MindJson`` (as ``/mind``).

    Timestamps are milliseconds since the epoch; a write stamped with a cycle number has the
    time the recording ``started`` (seconds since the epoch; now if not given) and its cycle
    as ``step``.
    """
    start = int((time.time() if started is None else started) * 1000)

    def stamps(stamp: float) -> dict[str, int | None]:
        if stamp < STAMPED_BY_CYCLE:  # a cycle number: the recording's start, and the cycle
            return {"timestamp": start, "step": int(stamp)}
        return {"timestamp": int(stamp * 1000), "step": None}

    memories = [
        {
            "name": m["name"],
            "I": m.get("info"),
            "evaluation": m.get("evaluation", 0.0),
            **stamps(float(m.get("timestamp", 0))),
            "group": m.get("group"),
            "memories": [],
            "id": i,
            "version": m.get("version", 0),
            "shared": None,  # a snapshot does not say
        }
        for i, m in enumerate(snapshot.get("memories", []))
    ]
    by_name = {m["name"]: m for m in memories}

    def listed(names: list[str]) -> list[dict[str, Any]]:
        return [by_name[n] for n in names if n in by_name]

    codelets = [
        {
            "name": c["name"],
            "activation": c.get("activation", 0.0),
            "threshold": c.get("threshold", 0.0),
            "proc_count": c.get("proc_count"),
            "timestamp": start,
            "group": c.get("group"),
            "broadcast": listed(c.get("broadcast", [])),
            "inputs": listed(c.get("inputs", [])),
            "outputs": listed(c.get("outputs", [])),
        }
        for c in snapshot.get("codelets", [])
    ]
    return {
        "memories": memories,
        "codelets": codelets,
        "coalitions": snapshot.get("coalitions", []),
    }


def step_from_trace(
    reader: TraceReader, step: int, memories: list[str], codelets: list[str] | None = None
) -> dict[str, Any] | None:
    """A step's summary as the trace store holds it (for steps the page no longer keeps).

    With ``codelets``, their activations and thresholds too, where the trace holds them.
    """
    events = reader.events(step=step, source="mind")
    if not events:
        return None
    summary = summary_of(step, events)
    levels = {name: reader.levels_at(name, step) for name in codelets or []}
    summary["activations"] = {name: list(both) for name, both in levels.items() if both}
    return {**summary, "values": _values(memories, lambda name: reader.write_at(name, step))}


def tick_from_trace(
    reader: TraceReader, tick: int, start: float, period: float, memories: list[str]
) -> dict[str, Any] | None:
    """Tick ``tick`` (from 1) of a recording of a mind in real time, as the live ticks are.

    The tick spans ``period`` seconds from ``start`` + (``tick`` − 1) · ``period``: each
    codelet's last turn in it, each memory's last write in it, and every memory's value at its
    end. ``None`` past the last event.
    """
    span = reader.time_span()
    begin = start + (tick - 1) * period
    if span is None or tick < 1 or begin > span[1]:
        return None
    end = begin + period
    summary = summary_of(tick, reader.events_between(begin, end))
    summary["time"] = end
    summary["activations"] = {}
    return {**summary, "values": _values(memories, lambda name: reader.write_before(name, end))}


def summary_of(step: int, events: list[RecordedEvent]) -> dict[str, Any]:
    """Recorded events as a step's (or tick's) summary: turns, writes and broadcasts."""
    summary: dict[str, Any] = {
        "step": step,
        "outcomes": {},
        "seconds": {},
        "writes": {},
        "spotlights": [],
    }
    for e in events:
        if e.kind in ("codelet_ran", "codelet_skipped", "codelet_failed"):
            summary["outcomes"][e.subject] = _outcome(e.kind, e.data)
            if e.kind == "codelet_ran":
                summary["seconds"][e.subject] = e.data["seconds"]
        elif e.kind == "memory_written":
            summary["writes"][e.subject] = _write(e.data)
        elif e.kind == "workspace_broadcast":
            summary["spotlights"].append(e.data["spotlight"])
    return summary


def _values(
    memories: list[str], last_write: Callable[[str], RecordedEvent | None]
) -> dict[str, dict[str, Any]]:
    """Each memory's value, version and writer as its last recorded write says."""
    values = {}
    for name in memories:
        write = last_write(name)
        if write is not None:
            values[name] = _write(write.data)
    return values


def _write(data: dict[str, Any]) -> dict[str, Any]:
    return {k: data[k] for k in ("value", "version", "writer")}


def memory_history_from_trace(reader: TraceReader, name: str) -> dict[str, list[Any]]:
    """Every recorded write of memory ``name``: the steps, values, versions and writers."""
    writes = reader.events(kind="memory_written", subject=name, source="mind")
    return {
        "steps": [w.step for w in writes],
        "values": [w.data["value"] for w in writes],
        "versions": [w.data["version"] for w in writes],
        "writers": [w.data["writer"] for w in writes],
    }


def codelet_history_from_trace(reader: TraceReader, name: str) -> dict[str, list[Any]]:
    """Codelet ``name``'s recorded turns: the steps, its levels then, and the outcomes.

    The levels are those recorded by each step (or the first snapshot's); a trace without
    any (of a mind in real time) gives empty lists of activations and thresholds.
    """
    events = reader.events(subject=name, source="mind")  # its turns and its levels, at once
    turns = [e for e in events if e.kind in ("codelet_ran", "codelet_skipped", "codelet_failed")]
    rows = [e for e in events if e.kind == TraceReader.LEVELS and e.step is not None]
    start = reader.levels_at(name, -1)  # the snapshot's, before any step
    steps = [int(e.step or 0) for e in rows]
    levels: list[tuple[float, float] | None] = []
    for e in turns:
        if e.step is None:
            levels.append(None)
            continue
        at = bisect_right(steps, e.step)  # the last levels recorded by the end of its step
        data = rows[at - 1].data if at else None
        levels.append(start if data is None else (data["activation"], data["threshold"]))
    known = all(both is not None for both in levels) and bool(levels)
    return {
        "steps": [e.step for e in turns],
        "activations": [both[0] for both in levels if both] if known else [],
        "thresholds": [both[1] for both in levels if both] if known else [],
        "outcomes": [_outcome(e.kind, e.data) for e in turns],
    }


def _outcome(kind: str, data: dict[str, Any]) -> str:
    if kind == "codelet_ran":
        return "ran"
    if kind == "codelet_skipped":
        return str(data["reason"])
    failure = data["failure"]
    return f"failed: {failure['type']}: {failure['message']}"
