"""Recording a run: events per second into the trace store, beside the mind unrecorded.

The three-codelet pipeline of ``core_throughput.py`` runs stepped for ``--seconds``, three
ways in interleaved rounds: unobserved; observed by a subscriber that does nothing (the cost
of the events alone); recorded into a trace store (each event turned into a row in the
publishing thread, rows written by the recorder's thread once a second). Two rates of the
recorded run: while it runs (events published per second, the writer thread writing
meanwhile), and overall (every event that reached the file, over the whole time from the first
step to the file closed: the last flush, the indexes and folding the write-ahead log into the
file included).

Usage: ``python benchmarks/trace_store.py [--rounds 3] [--seconds 3] [--json]``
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

from benchmarks.core_throughput import machine, printed_as_json, triune_pipeline
from triune.trace import TraceReader, TraceRecorder

EVENTS_PER_STEP = 8  # step begun, 3 x (memory written, codelet ran), step ended


def steps_within(mind: Any, seconds: float) -> tuple[int, float]:
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        mind.run(1000)
        steps += 1000
    return steps, time.perf_counter() - start


def round_trip(seconds: float, folder: Path) -> dict[str, float]:
    plain = triune_pipeline(0.0)
    steps, elapsed = steps_within(plain, seconds)
    observed = triune_pipeline(0.0)
    observed.events.subscribe(lambda _event: None)
    observed_steps, observed_elapsed = steps_within(observed, seconds)
    recorded = triune_pipeline(0.0)
    path = folder / "bench.sqlite"
    start = time.perf_counter()
    recorder = TraceRecorder(path)
    recorder.follow(recorded.events)
    recorded_steps, running = steps_within(recorded, seconds)
    recorder.close()
    total = time.perf_counter() - start
    with TraceReader(path) as reader:
        events = len(reader.events())
    return {
        "plain_steps_per_second": steps / elapsed,
        "observed_events_per_second": observed_steps * EVENTS_PER_STEP / observed_elapsed,
        "recorded_events_per_second_while_running": recorded_steps * EVENTS_PER_STEP / running,
        "recorded_events_per_second": events / total,
        "closing_seconds": total - running,
        "file_bytes_per_event": path.stat().st_size / events,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        rounds = [round_trip(args.seconds, Path(folder)) for _ in range(args.rounds)]
    medians = {k: statistics.median(r[k] for r in rounds) for k in rounds[0]}
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "rounds": args.rounds,
        "seconds": args.seconds,
        **medians,
    }
    if printed_as_json(result, args.json):
        return
    print(f"median of {args.rounds} rounds of {args.seconds:g} s")
    print(f"  unobserved mind        {medians['plain_steps_per_second']:>12,.0f} steps / s")
    print(f"  events, nobody keeping {medians['observed_events_per_second']:>12,.0f} events / s")
    print(
        "  recorded, while running"
        f"{medians['recorded_events_per_second_while_running']:>12,.0f} events / s"
    )
    print(f"  recorded, overall      {medians['recorded_events_per_second']:>12,.0f} events / s")
    print(f"  closing the file       {medians['closing_seconds']:>12.2f} s")
    print(f"  file                   {medians['file_bytes_per_event']:>12.1f} bytes / event")


if __name__ == "__main__":
    main()
