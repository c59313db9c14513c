"""A network file kept in a recording of its run, so that a replay can explain the run."""

from __future__ import annotations

from pathlib import Path

from triune.bn._files import read_network_data
from triune.trace import TraceRecorder

NETWORK_FILE = "network_file"
"""The source under which a recording keeps the network file its run runs."""


def keep_network_file(
    recorder: TraceRecorder, path: str | Path, simulate: int | None = None
) -> None:
    """Keep a network file's contents in a recording: a replay then explains its behaviors.

    ``simulate``: the seed of the simulation the run closed its loop with, if it did.

    Raises:
        FileFormatError: the file cannot be read or parsed.
    """
    data = {"source": str(path), "network": read_network_data(path), "simulate": simulate}
    recorder.snapshot(data, None, source=NETWORK_FILE)
