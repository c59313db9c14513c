"""Why a behavior was or was not selected at a step, for a network file the inspector runs.

The network runs in the mind; its explanation comes from the engine running the same file
to the same step, which gives the same numbers (the mind's run is the engine's, step for
step), so that the page shows exactly what ``triune bn explain`` prints.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from triune.bn import Recorder, Scenario, parse_network, read_network_data
from triune.core import TraceReader, TraceRecorder
from triune.errors import FileFormatError, ValidationError

NETWORK_FILE = "network_file"
"""The source under which a recording keeps the network file its mind runs."""


def keep_network_file(recorder: TraceRecorder, path: str | Path) -> None:
    """Keep a network file's contents in a recording: a replay then explains its behaviors.

    Raises:
        FileFormatError: the file cannot be read or parsed.
    """
    data = {"source": str(path), "network": read_network_data(path)}
    recorder.snapshot(data, None, source=NETWORK_FILE)


def recorded_network(reader: TraceReader) -> Callable[[], Scenario] | None:
    """What makes a fresh copy of the network a recording kept (``None``: it kept none).

    Raises:
        FileFormatError: the kept network is not a valid network file; nothing is made.
    """
    kept = reader.snapshots(NETWORK_FILE)
    if not kept:
        return None
    data = kept[-1][1]
    if not isinstance(data, dict) or not isinstance(data.get("source"), str):
        raise FileFormatError(f"{reader.path}: the network kept in the recording is malformed")
    source = f"{reader.path}: the recorded network {data['source']}"
    parse_network(data.get("network"), source)  # refused now, not at the first question
    return lambda: parse_network(data["network"], source)


class Explainer:
    """Runs a fresh copy of the network's scenario on the engine, as far as it is asked.

    Args:
        scenario: Makes a fresh scenario from the file (the same one the mind runs).
        keep: The engine steps kept; asking for an older one runs the file again from 0.
    """

    def __init__(self, scenario: Callable[[], Scenario], keep: int = 100_000) -> None:
        self._make = scenario
        self._keep = keep
        self._lock = threading.Lock()
        self._scenario = scenario()
        self._recorder = Recorder(self._scenario.network, follow=True, keep=keep)

    def explain(self, behavior: str, step: int) -> dict[str, Any]:
        """Behavior ``behavior`` at engine step ``step`` (from 0), as ``bn explain --json``.

        Raises:
            ValidationError: no such behavior.
        """
        with self._lock:
            if behavior not in self._scenario.network.names:
                known = ", ".join(self._scenario.network.names)
                raise ValidationError(f"there is no behavior {behavior!r}; behaviors: {known}")
            done = self._scenario.network.step_count
            first = done - len(self._recorder.results)
            if step < first:  # dropped: start again
                self._recorder.close()
                self._scenario = self._make()
                self._recorder = Recorder(self._scenario.network, follow=True, keep=self._keep)
                done = 0
            for _ in self._scenario.run(max(0, step + 1 - done)):
                pass
            return self._recorder.explain(step, behavior).to_json()
