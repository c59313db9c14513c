"""A recording of a network run on the engine (``triune bn run --record``), shown as a mind.

Such a recording holds one ``network_stepped`` event per step of the engine and no mind. The
page shows it as the mind that runs the same file would be (``triune.bn.scenario_mind``): the
network's memories ``bn.state``, ``bn.goals``, ``bn.activation``, ``bn.selected`` and
``bn.theta``, a codelet per behavior and the selection codelet; the page's step t is the
engine's step t − 1, as in a mind (whose cycle t is the engine's step t − 1).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from triune.trace import TraceReader

STEPPED = "network_stepped"
PREFIX = "bn"
MEMORIES = ("state", "goals", "activation", "selected", "theta")
SELECTION = f"{PREFIX}:selection"


def is_network_recording(reader: TraceReader) -> bool:
    """Whether ``reader``'s file records a network on the engine (and no mind)."""
    return not reader.snapshots() and reader.has_kind(STEPPED)


class NetworkRecording:
    """The steps of a network recording, as the replay's routes ask for them.

    Args:
        path: The trace store file.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        with TraceReader(path) as reader:
            first = reader.events(kind=STEPPED, step=0)
            last = reader.last_step
            span = reader.time_span()
        data = first[0].data if first else {}
        self.names: list[str] = list(data.get("names", []))
        self.last_step = None if last is None else last + 1
        """The last page step (the engine's last step + 1)."""
        started = time.time() if span is None else span[0]
        self.mind = self._mind(data, int(started * 1000))

    def _mind(self, first: dict[str, Any], started: int) -> dict[str, Any]:
        values = _values(first) if first else {}
        memories: list[dict[str, Any]] = [
            {
                "name": f"{PREFIX}.{what}",
                "I": values.get(f"{PREFIX}.{what}", {}).get("value"),
                "evaluation": 0.0,
                "timestamp": started,
                "step": 1,
                "group": "central_executive",
                "memories": [],
                "id": i,
                "version": 0,
                "shared": None,
            }
            for i, what in enumerate(MEMORIES)
        ]
        by_name = {m["name"]: m for m in memories}

        def listed(*whats: str) -> list[dict[str, Any]]:
            return [by_name[f"{PREFIX}.{what}"] for what in whats]

        def codelet(name: str, inputs: list[Any], outputs: list[Any]) -> dict[str, Any]:
            return {
                "name": name,
                "activation": 0.0,
                "threshold": 0.0,
                "proc_count": None,
                "timestamp": started,
                "group": "central_executive",
                "broadcast": [],
                "inputs": inputs,
                "outputs": outputs,
            }

        behaviors = [
            codelet(f"{PREFIX}:{name}", listed("state", "goals", "activation"), [])
            for name in self.names
        ]
        selection = codelet(SELECTION, listed("state", "goals"), listed(*MEMORIES[2:]))
        return {"memories": memories, "codelets": [*behaviors, selection], "coalitions": []}

    def step_view(self, step: int) -> dict[str, Any] | None:
        """Page step ``step`` (from 1): every codelet ran, the network's memories written."""
        if not 1 <= step <= (self.last_step or 0):
            return None
        with TraceReader(self.path) as reader:
            events = reader.events(kind=STEPPED, step=step - 1)
        if not events:
            return None
        values = _values(events[-1].data, version=step)
        outcomes = {c["name"]: "ran" for c in self.mind["codelets"]}
        return {
            "step": step,
            "time": events[-1].time,
            "outcomes": outcomes,
            "seconds": {},
            "writes": values,
            "spotlights": [],
            "activations": {},
            "values": values,
        }

    def history(self, what: str, name: str) -> dict[str, list[Any]] | None:
        """A network memory's values over the run, or a behavior's activation; else ``None``."""
        with TraceReader(self.path) as reader:
            rows = reader.events(kind=STEPPED)
        steps = [int(e.step or 0) + 1 for e in rows]
        if what == "memory" and name in {f"{PREFIX}.{m}" for m in MEMORIES}:
            written = [_values(e.data, version=s)[name] for e, s in zip(rows, steps, strict=True)]
            return {
                "steps": steps,
                "values": [w["value"] for w in written],
                "versions": steps,
                "writers": [w["writer"] for w in written],
            }
        codelets = {c["name"] for c in self.mind["codelets"]}
        if what != "codelet" or name not in codelets:
            return None
        behavior = name.removeprefix(f"{PREFIX}:")
        levels = [e.data["activation"].get(behavior) for e in rows]
        known = name != SELECTION
        return {
            "steps": steps,
            "activations": [float(v) for v in levels] if known else [],
            "thresholds": [float(e.data["theta_before"]) for e in rows] if known else [],
            "outcomes": ["ran"] * len(rows),
        }


def _values(data: dict[str, Any], version: int = 0) -> dict[str, dict[str, Any]]:
    """The network memories' values a step's record gives (as the step's writes)."""
    goals = {"goals": data.get("goals", []), "protected": data.get("protected", [])}
    written = {
        "state": data.get("state"),
        "goals": goals,
        "activation": data.get("activation"),
        "selected": data.get("selected"),
        "theta": data.get("theta"),
    }
    writers = {"state": None, "goals": SELECTION}
    return {
        f"{PREFIX}.{what}": {
            "value": value,
            "version": version,
            "writer": writers.get(what, SELECTION),
        }
        for what, value in written.items()
    }
