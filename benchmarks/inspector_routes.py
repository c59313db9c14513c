"""The inspector's routes at size: how long each request takes with 10,000 steps kept.

The mind of ``inspector_overhead.py`` (200 codelets, 1,000 memory objects, here without the
work) runs 10,000 steps under the inspector, which keeps them all; then every GET route is
asked ``--repeats`` times over HTTP, signed in with the bearer token, and timed from the
request to the last byte of the answer: the page, the mind, the status, a step at each end of
those kept and one in the middle, each kind of history (a codelet's and a memory's), and the
first message of the event stream. A network file (``examples/networks/explorer.yaml``) run
10,000 steps in a mind gives the explanations: one at each end of those kept. Requests that
must be refused at once are timed too: a step beyond the current one, an explanation of a
step not reached. Our target: every GET answered in at most 50 ms (the slowest answer of each
route is quoted, and the median). Then ``POST /control/step`` is timed with as many event
streams open as the server takes (8): it too must answer in at most 50 ms.

Usage: ``python benchmarks/inspector_routes.py [--repeats 20] [--steps 10000] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from benchmarks.inspector_overhead import Worker, large_mind
from triune.bn import load_network, scenario_mind
from triune.inspector import InspectorServer

EXPLORER = Path(__file__).resolve().parent.parent / "examples" / "networks" / "explorer.yaml"
TARGET_MS = 50.0


def timed_get(url: str, token: str, read: Callable[[Any], object]) -> tuple[float, int]:
    """Milliseconds from the request to the end of ``read(answer)``, and the status."""
    request = urllib.request.Request(url, headers={"Authorization": f"Bearer {token}"})
    start = time.perf_counter()
    try:
        with urllib.request.urlopen(request, timeout=30) as answer:
            read(answer)
            status = answer.status
    except urllib.error.HTTPError as error:
        error.read()
        status = error.code
    return (time.perf_counter() - start) * 1e3, status


def first_message(answer: Any) -> None:
    while not answer.readline().startswith(b"data: "):
        pass


def whole(answer: Any) -> None:
    answer.read()


def routes_timed(server: InspectorServer, paths: dict[str, str], repeats: int) -> dict[str, Any]:
    timings: dict[str, Any] = {}
    for label, path in paths.items():
        read = first_message if path == "events" else whole
        times, statuses = [], set()
        for _ in range(repeats):
            ms, status = timed_get(server.url + path, server.token, read)
            times.append(ms)
            statuses.add(status)
        timings[label] = {
            "path": "/" + path,
            "status": sorted(statuses),
            "median_ms": statistics.median(times),
            "max_ms": max(times),
        }
    return timings


def large(steps: int, repeats: int) -> dict[str, Any]:
    Worker.busy = False
    try:
        mind = large_mind()
        with InspectorServer(mind, keep=steps) as server:
            for _ in range(steps):
                mind.step()
            assert server.log.at(1) is not None and server.log.last_step() == steps
            paths = {
                "page": "",
                "mind": "mind",
                "status": "status",
                "the first step kept": "steps/1",
                "a middle step": f"steps/{steps // 2}",
                "the latest step": f"steps/{steps}",
                "a step not reached (404)": f"steps/{steps * 100}",
                "a codelet's history": "history/codelet/w0",
                "a memory's history": "history/memory/m0",
                "an unwritten memory's history": "history/memory/m999",
                "the event stream, first message": "events",
            }
            timings = routes_timed(server, paths, repeats)
            timings["a step, every stream open (POST)"] = stepped(server, repeats)
            return timings
    finally:
        Worker.busy = True


def stepped(server: InspectorServer, repeats: int) -> dict[str, Any]:
    """``POST /control/step`` timed with as many event streams open as the server takes."""
    headers = {"Authorization": f"Bearer {server.token}"}
    streams = [
        urllib.request.urlopen(urllib.request.Request(server.url + "events", headers=headers))
        for _ in range(server.web.max_streams)
    ]
    times, statuses = [], set()
    try:
        for _ in range(repeats):
            request = urllib.request.Request(
                server.url + "control/step", method="POST", data=b"", headers=headers
            )
            start = time.perf_counter()
            with urllib.request.urlopen(request, timeout=30) as answer:
                answer.read()
                statuses.add(answer.status)
            times.append((time.perf_counter() - start) * 1e3)
    finally:
        for stream in streams:
            stream.close()
    return {
        "path": "/control/step",
        "status": sorted(statuses),
        "median_ms": statistics.median(times),
        "max_ms": max(times),
    }


def explained(steps: int, repeats: int) -> dict[str, Any]:
    mind, _ = scenario_mind(load_network(EXPLORER))
    with InspectorServer(mind, scenario=lambda: load_network(EXPLORER), keep=steps) as server:
        for _ in range(steps):
            mind.step()
        paths = {
            "an explanation, the first step kept": "explain/EXPLORE/1",
            "an explanation, the latest step": f"explain/EXPLORE/{steps}",
            "an explanation not reached (404)": f"explain/EXPLORE/{steps * 100}",
        }
        return routes_timed(server, paths, repeats)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--steps", type=int, default=10_000)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    started = time.perf_counter()
    routes = {**large(args.steps, args.repeats), **explained(args.steps, args.repeats)}
    slowest = max(r["max_ms"] for r in routes.values())
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "steps_kept": args.steps,
        "repeats": args.repeats,
        "routes": routes,
        "slowest_ms": slowest,
        "within_target": slowest <= TARGET_MS,
        "seconds": time.perf_counter() - started,
    }
    if printed_as_json(result, args.json):
        return
    print(f"{args.steps} steps kept, {args.repeats} requests a route")
    for label, timing in routes.items():
        print(
            f"  {label:38s} {timing['path']:28s} {timing['status']!s:8s}"
            f" median {timing['median_ms']:6.1f} ms  max {timing['max_ms']:6.1f} ms"
        )
    verdict = "within" if result["within_target"] else "beyond"
    print(f"slowest answer {slowest:.1f} ms: {verdict} the {TARGET_MS:g} ms target")


if __name__ == "__main__":
    main()
