"""The inspector's page at size: frames a second and long tasks in Chromium, beside the mind.

The mind of ``inspector_overhead.py`` (200 codelets of about 20 µs each, 1,000 memory
objects) runs stepped at full speed under the inspector, with headless Chromium showing the
page; for ``--seconds`` the page counts its animation frames, and a ``PerformanceObserver``
lists every task of the main thread over 50 ms (Chromium's long tasks), while the DevTools
protocol's ``Performance.getMetrics`` gives how long the main thread was busy (its
``TaskDuration``) and ``psutil`` the CPU time of Chromium's processes. In the same round the
mind runs as long alone, and under the inspector with no page open, so that the mind's share
with the page open is a ratio within each round, and so is what the page itself costs (with
the page over without it). Targets: at least 30 frames a second, no
task over 100 ms, and the mind keeping at least 90% of its throughput (medians of the rounds).

Usage: ``python benchmarks/inspector_page.py [--rounds 5] [--seconds 5] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import shutil
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from benchmarks.inspector_overhead import CODELETS, MEMORIES, alone, large_mind
from triune.inspector import InspectorServer, Running

FLAGS = ["--headless", "--no-sandbox"]
WATCH = """() => {
  window.benchFrames = 0;
  window.benchLong = [];
  const count = () => { window.benchFrames++; requestAnimationFrame(count); };
  requestAnimationFrame(count);
  new PerformanceObserver(list => {
    for (const entry of list.getEntries()) window.benchLong.push(entry.duration);
  }).observe({ type: "longtask" });
}"""


def busy_seconds(cdp: Any) -> float:
    """The main thread's busy time so far (DevTools' ``TaskDuration``), in seconds."""
    metrics = cdp.send("Performance.getMetrics")["metrics"]
    return float(next(m["value"] for m in metrics if m["name"] == "TaskDuration"))


def chromium_seconds() -> float:
    """The CPU time Chromium's processes (children of this one's) have used so far."""
    import psutil

    total = 0.0
    for child in psutil.Process().children(recursive=True):
        try:
            if "chrom" in child.name():
                times = child.cpu_times()
                total += times.user + times.system
        except psutil.NoSuchProcess:
            continue
    return total


def without_page(seconds: float) -> float:
    """The mind's steps a second under the inspector (its step log, its server) with no page."""
    mind = large_mind()
    with InspectorServer(mind, running=Running(speed=0.0)) as server:
        server.runner.run()
        time.sleep(1.0)
        steps, start = mind.step_count, time.perf_counter()
        time.sleep(seconds)
        rate = (mind.step_count - steps) / (time.perf_counter() - start)
        server.runner.pause()
    return rate


def with_page(seconds: float) -> dict[str, float]:
    """The mind's steps a second with the page open, and what the page did meanwhile."""
    from playwright.sync_api import sync_playwright

    mind = large_mind()
    running = Running(speed=0.0)
    with InspectorServer(mind, running=running) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=shutil.which("chromium") or "/usr/bin/chromium", args=FLAGS
        )
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        cdp = page.context.new_cdp_session(page)
        cdp.send("Performance.enable")
        page.goto(server.sign_in_url)
        page.wait_for_selector("#memories tbody tr")
        server.runner.run()
        time.sleep(1.0)  # the stream is flowing and the page has settled
        page.evaluate(WATCH)
        steps, busy, start = mind.step_count, busy_seconds(cdp), time.perf_counter()
        chromium = chromium_seconds()
        time.sleep(seconds)
        elapsed = time.perf_counter() - start
        chromium = (chromium_seconds() - chromium) / elapsed
        rate = (mind.step_count - steps) / elapsed
        frames = page.evaluate("window.benchFrames") / elapsed
        long_tasks = page.evaluate("window.benchLong")
        busy_share = (busy_seconds(cdp) - busy) / elapsed
        rows = page.evaluate("document.querySelectorAll('#memories tbody tr').length")
        server.runner.pause()
        browser.close()
    return {
        "steps_per_second": rate,
        "frames_per_second": frames,
        "long_tasks_per_second": len(long_tasks) / elapsed,
        "longest_task_ms": max(long_tasks, default=0.0),
        "main_thread_busy": busy_share,
        "chromium_cores": chromium,
        "memory_rows_in_page": rows,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rounds: list[dict[str, float]] = []
    for _ in range(args.rounds):
        plain = alone(args.seconds)
        unseen = without_page(args.seconds)
        seen = with_page(args.seconds)
        rounds.append(
            {
                **seen,
                "steps_per_second_alone": plain,
                "steps_per_second_without_page": unseen,
                "share": seen["steps_per_second"] / plain,
                "share_without_page": unseen / plain,
                "page_share": seen["steps_per_second"] / unseen,
            }
        )

    def median(key: str) -> float:
        return statistics.median(r[key] for r in rounds)

    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "rounds": args.rounds,
        "seconds": args.seconds,
        "codelets": CODELETS,
        "memories": MEMORIES,
        "frames_per_second": median("frames_per_second"),
        "long_tasks_per_second": median("long_tasks_per_second"),
        "longest_task_ms": max(r["longest_task_ms"] for r in rounds),
        "main_thread_busy": median("main_thread_busy"),
        "chromium_cores": median("chromium_cores"),
        "steps_per_second_alone": median("steps_per_second_alone"),
        "steps_per_second_without_page": median("steps_per_second_without_page"),
        "steps_per_second_with_page": median("steps_per_second"),
        "share_of_throughput": median("share"),
        "shares": [round(r["share"], 3) for r in rounds],
        "share_without_page": median("share_without_page"),
        "with_page_over_without": median("page_share"),
        "memory_rows_in_page": max(r["memory_rows_in_page"] for r in rounds),
    }
    if printed_as_json(result, args.json):
        return
    print(
        f"{CODELETS} codelets, {MEMORIES} memories; medians of {args.rounds} rounds of "
        f"{args.seconds:g} s"
    )
    print(
        f"  page: {result['frames_per_second']:.1f} frames / s, main thread busy "
        f"{result['main_thread_busy']:.0%}, Chromium {result['chromium_cores']:.2f} cores, "
        f"{result['long_tasks_per_second']:.2f} long tasks / s, "
        f"the longest {result['longest_task_ms']:.0f} ms, {result['memory_rows_in_page']} "
        "memory rows in the page"
    )
    print(
        f"  mind: {result['steps_per_second_alone']:.1f} steps / s alone, "
        f"{result['steps_per_second_with_page']:.1f} with the page "
        f"({result['share_of_throughput']:.1%}; rounds {result['shares']}); under the inspector "
        f"without a page {result['steps_per_second_without_page']:.1f} "
        f"({result['share_without_page']:.1%}); with the page / without "
        f"{result['with_page_over_without']:.1%}"
    )


if __name__ == "__main__":
    main()
