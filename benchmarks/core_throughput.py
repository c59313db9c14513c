"""Proc calls per second of a three-codelet pipeline: triune (stepped, real time) and cst-python.

Each codelet reads the previous one's output and writes its own:
``a -> [s0] -> b -> [s1] -> c -> [s2] -> d``. Measured, interleaved
``--repeats`` times in one run (the machine is shared and noisy, so medians and
ratios are reported):

- triune's real-time mode and cst-python, each codelet a thread at period 0:
  the like-for-like comparison, since cst-python has only a threaded mode;
- triune's stepped mode, one loop over the codelets;
- a plain Python loop doing the same reads and writes, each under its memory's
  lock, as triune's memory objects take one: what a stepped runtime in Python
  can reach at best;
- cst-python's per-turn work (``access_memory_objects``,
  ``calculate_activation``, ``proc``) called in a plain loop, without its
  threads and its sleep: what its codelets cost apart from their scheduling.

cst-python (the Python port of CST) is measured only if it is installed, as it
is in the benchmark environment (``make bench``): ``pip install -r
benchmarks/requirements.txt``.

Usage: ``python benchmarks/core_throughput.py [--repeats 5] [--seconds 2] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import threading
import time
from collections.abc import Callable
from typing import Any

from triune import Codelet, Mind
from triune.core import MemoryStore

NAMES = "abcd"
REAL_TIME = "triune real time (threads, period 0)"
STEPPED = "triune stepped"
PLAIN = "plain Python loop, a lock per memory"


class Stage(Codelet):
    """Reads its input, writes input + 1 to its output."""

    def __init__(self, index: int, period: float) -> None:
        super().__init__(
            f"s{index}", inputs=[NAMES[index]], outputs=[NAMES[index + 1]], period=period
        )
        self.source, self.target = NAMES[index], NAMES[index + 1]

    def proc(self) -> None:
        self.write(self.target, self.read(self.source) + 1)


def triune_pipeline(period: float, store: MemoryStore | None = None) -> Mind:
    mind = Mind(seed=0, store=store)
    for name in NAMES:
        mind.create_memory_object(name, 0)
    for index in range(3):
        mind.insert_codelet(Stage(index, period))
    return mind


def triune_stepped(seconds: float) -> float:
    """Proc calls per second over ``seconds`` of ``mind.step()``."""
    mind = triune_pipeline(period=0.0)
    batch = 10_000
    start = time.perf_counter()
    elapsed = 0.0
    while elapsed < seconds:
        mind.run(batch)
        elapsed = time.perf_counter() - start
    return sum(c.proc_count for c in mind.codelets) / elapsed


def triune_real_time(seconds: float) -> float:
    """Proc calls per second with every codelet in its own thread at period 0."""
    mind = triune_pipeline(period=0.0)
    start = time.perf_counter()
    mind.start()
    time.sleep(seconds)
    count = sum(c.proc_count for c in mind.codelets)
    elapsed = time.perf_counter() - start
    mind.stop()
    return count / elapsed


def plain_loop(seconds: float) -> float:
    """Proc calls per second of the same reads and writes in a hand-written loop, with locks."""
    values = [0] * len(NAMES)
    locks = [threading.Lock() for _ in NAMES]
    batch = 10_000
    calls = 0
    start = time.perf_counter()
    elapsed = 0.0
    while elapsed < seconds:
        for _ in range(batch):
            for index in range(3):
                with locks[index]:
                    value = values[index]
                with locks[index + 1]:
                    values[index + 1] = value + 1
        calls += 3 * batch
        elapsed = time.perf_counter() - start
    return calls / elapsed


def cst_python_pipeline() -> tuple[Any, list[Any]]:
    """The pipeline in cst-python: its mind and its three codelets (``time_step = 0``)."""
    from cst_python.core.entities import Codelet as CstCodelet
    from cst_python.core.entities import Mind as CstMind

    class CstStage(CstCodelet):  # type: ignore[misc]
        def __init__(self, source: str, target: str) -> None:
            super().__init__()
            self.source_name, self.target_name = source, target
            self.count = 0

        def access_memory_objects(self) -> None:
            self.source = self.get_input(name=self.source_name)
            self.target = self.get_output(name=self.target_name)

        def calculate_activation(self) -> None:
            pass

        def proc(self) -> None:
            self.target.set_info(self.source.get_info() + 1)
            self.count += 1

    mind = CstMind()
    memories = [mind.create_memory_object(name, 0) for name in NAMES]
    stages = []
    for index in range(3):
        stage = CstStage(NAMES[index], NAMES[index + 1])
        stage.add_input(memories[index])
        stage.add_output(memories[index + 1])
        stage.time_step = 0
        mind.insert_codelet(stage)
        stages.append(stage)
    return mind, stages


def cst_python_real_time(seconds: float) -> float:
    """Proc calls per second of the same pipeline in cst-python with ``time_step = 0``."""
    mind, stages = cst_python_pipeline()
    start = time.perf_counter()
    mind.start()
    time.sleep(seconds)
    count: int = sum(s.count for s in stages)
    elapsed = time.perf_counter() - start
    mind.shutdown()
    return count / elapsed


def cst_python_turns_in_a_loop(seconds: float) -> float:
    """Proc calls per second of cst-python's per-turn work, called in a plain loop.

    One turn of a cst-python codelet thread (``Codelet._scheduled_run``) is
    ``access_memory_objects()``, ``calculate_activation()`` and, at or above the
    threshold, ``proc()``, then a sleep of ``time_step`` ms; here the turns of the
    three codelets follow each other in one loop, without threads or sleep.
    """
    _, stages = cst_python_pipeline()
    batch = 10_000
    start = time.perf_counter()
    elapsed = 0.0
    while elapsed < seconds:
        for _ in range(batch):
            for stage in stages:
                stage.access_memory_objects()
                stage.calculate_activation()
                if stage.activation >= stage.threshold:
                    stage.proc()
        elapsed = time.perf_counter() - start
    calls: int = sum(s.count for s in stages)
    return calls / elapsed


def cst_python_version() -> str | None:
    try:
        from importlib.metadata import version

        return version("cst_python")
    except Exception:
        return None


def machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.machine()}"


def printed_as_json(result: dict[str, Any], as_json: bool) -> bool:
    """Print ``result`` as JSON and say so; else print the date and machine, to head a table."""
    if as_json:
        print(json.dumps(result, indent=2))
        return True
    print(f"{result['date']}  {result['machine']}")
    print()
    return False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--repeats", type=int, default=5, help="interleaved rounds (default 5)")
    parser.add_argument("--seconds", type=float, default=2.0, help="seconds per measurement")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args()

    cst_version = cst_python_version()
    contenders: dict[str, Callable[[float], float]] = {
        REAL_TIME: triune_real_time,
    }
    if cst_version is not None:
        contenders[f"cst-python {cst_version} (threads, time_step 0)"] = cst_python_real_time
    contenders[STEPPED] = triune_stepped
    contenders[PLAIN] = plain_loop
    if cst_version is not None:
        contenders[f"cst-python {cst_version}: its turns in a plain loop"] = (
            cst_python_turns_in_a_loop
        )
    samples: dict[str, list[float]] = {name: [] for name in contenders}
    for _ in range(args.repeats):
        for name, measure in contenders.items():
            samples[name].append(measure(args.seconds))

    medians = {name: statistics.median(values) for name, values in samples.items()}
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "python": platform.python_version(),
        "repeats": args.repeats,
        "seconds": args.seconds,
        "proc_calls_per_second": medians,
        "samples": samples,
    }
    cst_name = next((n for n in medians if n.startswith("cst-python")), None)
    if cst_name is not None:
        result["ratios_to_cst_python"] = {
            name: medians[name] / medians[cst_name] for name in medians if name != cst_name
        }
    result["stepped_share_of_plain_loop"] = medians[STEPPED] / medians[PLAIN]
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{result['date']}  {result['machine']}  Python {result['python']}")
    print(f"median of {args.repeats} interleaved rounds of {args.seconds:g} s each")
    print()
    print("| pipeline | proc calls / s | ratio to cst-python (threads) |")
    print("|---|---:|---:|")
    for name, value in medians.items():
        ratio = result.get("ratios_to_cst_python", {}).get(name)
        shown = "1" if name == cst_name else ("not measured" if ratio is None else f"{ratio:.1f}")
        print(f"| {name} | {value:,.0f} | {shown} |")
    print(
        f"\ntriune stepped runs at {result['stepped_share_of_plain_loop']:.0%} of the plain loop."
    )
    if cst_name is None:
        print("\ncst-python is not installed: pip install -r benchmarks/requirements.txt")


if __name__ == "__main__":
    main()
