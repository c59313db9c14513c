"""A recorded run, read back for the inspector's page: the mind as it was, step by step."""

from __future__ import annotations

from typing import Any

from triune.core import TraceReader


def mind_from_snapshot(snapshot: dict[str, Any]) -> dict[str, Any]:
    """The first snapshot of a recording in the shape of CST's ``MindJson`` (as ``/mind``)."""
    memories = [
        {
            "name": m["name"],
            "I": m.get("info"),
            "evaluation": m.get("evaluation", 0.0),
            "timestamp": int(m.get("timestamp", 0)),
            "group": m.get("group"),
            "memories": [],
            "id": i,
            "version": m.get("version", 0),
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
            "timestamp": 0,
            "group": c.get("group"),
            "broadcast": listed(c.get("broadcast", [])),
            "inputs": listed(c.get("inputs", [])),
            "outputs": listed(c.get("outputs", [])),
        }
        for c in snapshot.get("codelets", [])
    ]
    return {"memories": memories, "codelets": codelets}


def step_from_trace(reader: TraceReader, step: int, memories: list[str]) -> dict[str, Any] | None:
    """A step's summary as the trace store holds it (for steps the page no longer keeps)."""
    events = reader.events(step=step, source="mind")
    if not events:
        return None
    summary: dict[str, Any] = {
        "step": step,
        "outcomes": {},
        "seconds": {},
        "writes": {},
        "spotlights": [],
    }
    for e in events:
        if e.kind == "codelet_ran":
            summary["outcomes"][e.subject] = "ran"
            summary["seconds"][e.subject] = e.data["seconds"]
        elif e.kind == "codelet_skipped":
            summary["outcomes"][e.subject] = e.data["reason"]
        elif e.kind == "codelet_failed":
            failure = e.data["failure"]
            summary["outcomes"][e.subject] = f"failed: {failure['type']}: {failure['message']}"
        elif e.kind == "memory_written":
            summary["writes"][e.subject] = {k: e.data[k] for k in ("value", "version", "writer")}
        elif e.kind == "workspace_broadcast":
            summary["spotlights"].append(e.data["spotlight"])
    values = {}
    for name in memories:
        write = reader.write_at(name, step)
        if write is not None:
            values[name] = {k: write.data[k] for k in ("value", "version", "writer")}
    return {**summary, "values": values}
