"""The inspector's cost: a large mind's step throughput with and without it, side by side.

A mind of 200 codelets, each doing about 20 µs of work (a busy loop on the clock) and writing
its own memory object, and 1,000 memory objects in all (each codelet also reads one of the
800 others) runs stepped for ``--seconds``, in interleaved
rounds: alone; then with the inspector attached (its step log following each step's digest,
its server up) and a headless Chromium showing the page, which follows the event stream and
counts the messages it shows. The inspector steps the mind itself (its runner, at full
speed). Our targets: at least 90% of the throughput without it, and at least 10 page updates
a second. Then the memory the step log holds for the 10,000 steps it keeps, measured with
``tracemalloc`` on the same mind without the work. Chromium is driven by Playwright
(``executable_path=/usr/bin/chromium``).

Usage: ``python benchmarks/inspector_overhead.py [--rounds 3] [--seconds 5] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
import tracemalloc
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from triune import Codelet, Mind
from triune.inspector import InspectorServer, StepLog
from triune.inspector._step_log import KEEP

CODELETS = 200
MEMORIES = 1000
WORK = 20e-6


class Worker(Codelet):
    """About 20 µs of work (none when ``busy`` is false), then a write to its output."""

    busy = True

    def proc(self) -> None:
        until = time.perf_counter() + (WORK if self.busy else 0.0)
        while time.perf_counter() < until:
            pass
        for memory in self.outputs:
            self.write(memory.name, self.proc_count)


def large_mind() -> Mind:
    mind = Mind(seed=0)
    for i in range(MEMORIES):
        mind.create_memory_object(f"m{i}", 0)
    for c in range(CODELETS):
        reads = f"m{CODELETS + c * (MEMORIES - CODELETS) // CODELETS}"
        mind.insert_codelet(Worker(f"w{c}", inputs=[reads], outputs=[f"m{c}"]))
    return mind


def alone(seconds: float) -> float:
    mind = large_mind()
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        mind.step()
    return mind.step_count / (time.perf_counter() - start)


def inspected(seconds: float) -> tuple[float, int]:
    """Steps a second with the inspector and the page, and how many updates the page showed."""
    from playwright.sync_api import sync_playwright

    mind = large_mind()
    with InspectorServer(mind, speed=0) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path="/usr/bin/chromium", args=["--headless", "--no-sandbox"]
        )
        page = browser.new_page()
        page.goto(server.sign_in_url)
        page.wait_for_selector("#codelets tbody tr")
        shown = "window.inspectorUpdates || 0"  # the messages the page has shown
        start_steps, start, start_shown = mind.step_count, time.perf_counter(), page.evaluate(shown)
        server.runner.run()
        time.sleep(seconds)
        server.runner.pause()
        rate = (mind.step_count - start_steps) / (time.perf_counter() - start)
        updates = page.evaluate(shown) - start_shown
        browser.close()
    return rate, updates


def kept_memory(steps: int = KEEP) -> float:
    """MiB the step log holds after ``steps`` steps of the large mind (the work left out)."""
    Worker.busy = False
    try:
        mind = large_mind()
        tracemalloc.start()
        log = StepLog(mind)
        for _ in range(steps):
            mind.step()
        held, _ = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        log.close()
    finally:
        Worker.busy = True
    return held / 2**20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    plain, watched, updates = [], [], []
    for _ in range(args.rounds):
        plain.append(alone(args.seconds))
        rate, count = inspected(args.seconds)
        watched.append(rate)
        updates.append(count / args.seconds)
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "rounds": args.rounds,
        "steps_per_second_alone": statistics.median(plain),
        "steps_per_second_inspected": statistics.median(watched),
        "ratio": statistics.median(watched) / statistics.median(plain),
        "page_updates_per_second": statistics.median(updates),
        "step_log_mib_for_10000_steps": kept_memory(),
    }
    if printed_as_json(result, args.json):
        return
    print(f"{CODELETS} codelets of about {WORK * 1e6:.0f} µs, {MEMORIES} memories")
    print(f"medians of {args.rounds} rounds of {args.seconds:g} s")
    print(f"  alone      {result['steps_per_second_alone']:8.1f} steps / s")
    print(
        f"  inspected  {result['steps_per_second_inspected']:8.1f} steps / s  "
        f"({result['ratio']:.1%}), page updates {result['page_updates_per_second']:.1f} / s"
    )
    print(f"  the step log holds {result['step_log_mib_for_10000_steps']:.0f} MiB for {KEEP} steps")


if __name__ == "__main__":
    main()
