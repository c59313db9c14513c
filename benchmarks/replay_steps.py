"""Replaying a long recording: how long ``GET /steps/{t}`` takes, early and late in the run.

The mind of ``inspector_overhead.py`` (200 codelets, 1,000 memory objects, here without the
work) is recorded ``--steps`` steps with ``TraceRecorder.of_mind`` (every event, as
``triune inspect --record`` keeps them); a replay server then serves the file and each of
``--positions`` steps spread evenly over the run (the first and the last among them) is asked
``--repeats`` times over HTTP, signed in with the bearer token, timed from the request to the
last byte of the answer. Our target: any step in at most 100 ms (the slowest answer of each
position is quoted, and the median).

Usage: ``python benchmarks/replay_steps.py [--steps 1500] [--positions 7] [--repeats 5] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from benchmarks.inspector_overhead import Worker, large_mind
from benchmarks.inspector_routes import timed_get
from triune.inspector import ReplayServer
from triune.trace import TraceRecorder

TARGET_MS = 100.0


def record(path: Path, steps: int) -> tuple[float, int]:
    """Record the large mind (without its work) ``steps`` steps: the file's MB, its events."""
    Worker.busy = False
    try:
        mind = large_mind()
        with TraceRecorder.of_mind(path, mind) as recorder:
            mind.run(steps)
        events = recorder.recorded
    finally:
        Worker.busy = True
    return path.stat().st_size / 1e6, events


def timed_steps(path: Path, positions: list[int], repeats: int) -> dict[int, list[float]]:
    """Milliseconds of each ask of ``/steps/{t}`` for each of ``positions``, in rounds."""
    times: dict[int, list[float]] = {t: [] for t in positions}
    with ReplayServer(path) as server:
        for _ in range(repeats):
            for t in positions:
                ms, status = timed_get(f"{server.url}steps/{t}", server.token, lambda a: a.read())
                if status != 200:
                    raise SystemExit(f"GET /steps/{t} answered {status}")
                times[t].append(ms)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1500)
    parser.add_argument("--positions", type=int, default=7)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    span = max(args.positions - 1, 1)
    positions = sorted({1 + (args.steps - 1) * i // span for i in range(args.positions)})
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "large.sqlite"
        started = time.perf_counter()
        megabytes, events = record(path, args.steps)
        recorded = time.perf_counter() - started
        times = timed_steps(path, positions, args.repeats)
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "steps": args.steps,
        "file_mb": round(megabytes, 1),
        "events": events,
        "recording_seconds": round(recorded, 1),
        "slowest_ms": {t: round(max(v), 1) for t, v in times.items()},
        "median_ms": {t: round(statistics.median(v), 1) for t, v in times.items()},
        "target_ms": TARGET_MS,
    }
    result["within_target"] = max(result["slowest_ms"].values()) <= TARGET_MS
    if printed_as_json(result, args.json):
        return
    print(f"  {args.steps} steps recorded: {megabytes:.0f} MB, {events:,} events, {recorded:.0f} s")
    for t in positions:
        median, slowest = result["median_ms"][t], result["slowest_ms"][t]
        print(f"  /steps/{t}: median {median} ms, slowest {slowest} ms")
    verdict = "within" if result["within_target"] else "over"
    print(f"  every step {verdict} the target of {TARGET_MS:.0f} ms")


if __name__ == "__main__":
    main()
