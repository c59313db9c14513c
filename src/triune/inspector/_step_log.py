"""What each step of a mind did, heard from its events and kept for the inspector's page."""

from __future__ import annotations

import threading
from collections import deque
from typing import Any

from triune._checks import whole
from triune._jsonable import to_jsonable
from triune.core import (
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    Event,
    MemoryWritten,
    Mind,
    StepEnded,
    WorkspaceBroadcast,
)

_PLAIN = (int, float, str, bool, type(None))

KEEP = 10_000
"""How many recent steps a :class:`StepLog` keeps."""


class StepLog:
    """The recent steps of a mind, one summary each, built from the events it publishes.

    A summary is JSON data: ``step``; ``outcomes`` (for each codelet that had its turn:
    ``"ran"``, the reason it was skipped, or ``"failed: <type>: <message>"``);
    ``seconds`` (how long each turn that ran took); ``writes`` (each memory written, with
    ``value``, ``version`` and ``writer``); ``spotlights``; and ``activations`` (every
    codelet's activation and threshold at the end of the step).

    Args:
        mind: The mind to follow.
        keep: How many recent steps to keep (older ones are dropped; a trace store keeps
            them all).
    """

    def __init__(self, mind: Mind, keep: int = KEEP) -> None:
        self.mind = mind
        self.steps: deque[dict[str, Any]] = deque(maxlen=whole(keep, "step log", "keep", 1))
        """The recent summaries, oldest first."""
        self.changed = threading.Condition()
        self._current = self._fresh()
        self._unsubscribe = mind.events.subscribe(self._heard)

    def close(self) -> None:
        """Stop following the mind."""
        self._unsubscribe()

    def latest(self) -> dict[str, Any] | None:
        """The last step's summary, or ``None`` before the first."""
        with self.changed:
            return self.steps[-1] if self.steps else None

    def at(self, step: int) -> dict[str, Any] | None:
        """The summary of ``step`` if it is still kept, else ``None``."""
        with self.changed:
            if not self.steps:
                return None
            first = self.steps[0]["step"]
            index = step - first
            return self.steps[index] if 0 <= index < len(self.steps) else None

    def wait(self, after: int, timeout: float) -> bool:
        """Wait until a step after ``after`` is kept; ``False`` on timeout."""
        with self.changed:
            return self.changed.wait_for(
                lambda: bool(self.steps) and self.steps[-1]["step"] > after, timeout
            )

    def _fresh(self) -> dict[str, Any]:
        return {"outcomes": {}, "seconds": {}, "writes": {}, "spotlights": []}

    def writes_between(self, after: int, last: int) -> dict[str, Any]:
        """Every memory's last write in the steps after ``after`` up to ``last``, by name."""
        with self.changed:
            newest_first = []
            for kept in reversed(self.steps):  # the newest are wanted: stop at the first older
                if kept["step"] <= after:
                    break
                if kept["step"] <= last:
                    newest_first.append(kept["writes"])
        merged: dict[str, Any] = {}
        for writes in reversed(newest_first):
            merged.update(writes)
        return merged

    def kept(self) -> tuple[int | None, int | None]:
        """The first and last steps kept (``None`` before the first)."""
        with self.changed:
            if not self.steps:
                return None, None
            return self.steps[0]["step"], self.steps[-1]["step"]

    def _heard(self, event: Event) -> None:
        current = self._current
        if type(event) is MemoryWritten:  # the commonest: tested first
            value = event.value
            current["writes"][event.memory] = {
                "value": value if type(value) in _PLAIN else to_jsonable(value),
                "version": event.version,
                "writer": event.writer,
            }
        elif isinstance(event, CodeletRan):
            current["outcomes"][event.codelet] = "ran"
            current["seconds"][event.codelet] = event.seconds
        elif isinstance(event, CodeletSkipped):
            current["outcomes"][event.codelet] = event.reason
        elif isinstance(event, CodeletFailed):
            failure = event.failure
            current["outcomes"][event.codelet] = f"failed: {failure.type}: {failure.message}"
        elif isinstance(event, WorkspaceBroadcast):
            current["spotlights"].append(to_jsonable(event.spotlight))
        elif isinstance(event, StepEnded):
            current["step"] = event.step
            current["activations"] = {
                c.name: [c.activation, c.threshold] for c in self.mind.codelets
            }
            self._current = self._fresh()
            with self.changed:
                self.steps.append(current)
                self.changed.notify_all()
