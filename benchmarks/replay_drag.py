"""Dragging the slider over a long recording: how soon the page settles, and in what order.

The 1,500-step recording of ``replay_steps.py`` (the mind of ``inspector_overhead.py``,
200 codelets and 1,000 memory objects, every event kept) is replayed, and headless Chromium
shows the page. The slider is dragged through ``--positions`` steps spread over the run,
one every ``--every`` milliseconds (a hand's drag), each an ``input`` event as a browser
sends while dragging; the page notes every step it shows (its ``data-shown-step``). Quoted:
how long after the last position the page shows it (it has settled), and whether any step
was shown after a later position had been (an answer out of order). Rounds are medians.

Usage: ``python benchmarks/replay_drag.py [--steps 1500] [--positions 15] [--every 60]
[--rounds 3] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import itertools
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from benchmarks.replay_steps import record
from triune.inspector import ReplayServer

FLAGS = ["--headless", "--no-sandbox"]
WATCH = """() => {
  window.benchShown = [];
  new MutationObserver(() => {
    window.benchShown.push([Number(document.body.dataset.shownStep), performance.now()]);
  }).observe(document.body, { attributes: true, attributeFilter: ["data-shown-step"] });
}"""
DRAG = """async ([positions, every]) => {
  const slider = document.getElementById("scrubber");
  const asked = [];
  for (const step of positions) {
    slider.value = String(step);
    slider.dispatchEvent(new Event("input", { bubbles: true }));
    asked.push([step, performance.now()]);
    await new Promise(done => setTimeout(done, every));
  }
  return asked;
}"""


def until(page: Any, predicate: str, argument: Any, seconds: float = 120.0) -> None:
    """Wait until ``predicate`` holds in the page (asked every 10 ms: the page's content
    security policy refuses the evaluated strings Playwright's own wait would use)."""
    deadline = time.monotonic() + seconds
    while not page.evaluate(predicate, argument):
        if time.monotonic() > deadline:
            raise SystemExit(f"the page did not settle within {seconds:g} s")
        time.sleep(0.01)


def drag(path: Path, positions: list[int], every: float) -> dict[str, float]:
    """One drag through ``positions``: when the last was shown, and any answer out of order."""
    from playwright.sync_api import sync_playwright

    with ReplayServer(path) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=shutil.which("chromium") or "/usr/bin/chromium", args=FLAGS
        )
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        page.goto(server.sign_in_url)
        page.wait_for_selector("#memories tbody tr")
        until(page, "() => document.body.dataset.shownStep !== undefined", None)
        page.evaluate(WATCH)
        asked = page.evaluate(DRAG, [positions, every])
        last, asked_at = asked[-1]
        until(page, "last => window.benchShown.some(([step]) => step === last)", last)
        shown = page.evaluate("() => window.benchShown")
        browser.close()
    shown_at = next(at for step, at in shown if step == last)
    order = {step: i for i, (step, _) in enumerate(asked)}
    places = [order[step] for step, _ in shown if step in order]
    out_of_order = sum(1 for a, b in itertools.pairwise(places) if b < a)
    after_last = sum(1 for step, at in shown if at > shown_at and step != last)
    return {
        "settled_ms": shown_at - asked_at,
        "shown": len(places),
        "out_of_order": out_of_order + after_last,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1500)
    parser.add_argument("--positions", type=int, default=15)
    parser.add_argument("--every", type=float, default=60.0, help="ms between two positions")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    span = max(args.positions - 1, 1)
    positions = [1 + (args.steps - 1) * i // span for i in range(args.positions)]
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "large.sqlite"
        megabytes, events = record(path, args.steps)
        rounds = [drag(path, positions, args.every) for _ in range(args.rounds)]
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "steps": args.steps,
        "megabytes": megabytes,
        "events": events,
        "positions": args.positions,
        "every_ms": args.every,
        "drag_ms": args.every * args.positions,
        "settled_ms": statistics.median(r["settled_ms"] for r in rounds),
        "settled_ms_rounds": [round(r["settled_ms"]) for r in rounds],
        "steps_shown": statistics.median(r["shown"] for r in rounds),
        "out_of_order": max(r["out_of_order"] for r in rounds),
    }
    if printed_as_json(result, args.json):
        return
    print(
        f"{args.steps}-step recording ({megabytes:.0f} MB, {events:,} events); a drag through "
        f"{args.positions} positions, one every {args.every:g} ms; medians of {args.rounds} rounds"
    )
    print(
        f"  the last position shown {result['settled_ms']:.0f} ms after it was reached "
        f"(rounds {result['settled_ms_rounds']}); {result['steps_shown']:g} of the "
        f"{args.positions} positions shown on the way; {result['out_of_order']} shown out of order"
    )


if __name__ == "__main__":
    main()
