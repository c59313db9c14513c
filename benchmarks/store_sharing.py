"""What sharing memories through Redis costs: RedisStore against the in-process store.

Three measurements, each side by side in one run against a Redis server of the benchmark's
own on 127.0.0.1 (``redis-server`` must be installed):

- writes per second to one memory object from one thread;
- proc calls per second of the three-codelet pipeline of ``core_throughput.py`` in stepped
  mode, with every memory in each store;
- how long a write takes to reach a second node (a second store in this process, with its
  own connections): from just before ``set()`` to the other node's observer, median and 99th
  percentile.

Usage: ``python benchmarks/store_sharing.py [--repeats 5] [--seconds 1] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import json
import statistics
import sys
import threading
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tests.redis_server import find_redis_server, redis_server

from benchmarks.core_throughput import machine, triune_pipeline
from triune import Mind
from triune.core import InProcessStore, MemoryStore, RedisStore


def writes_per_second(store: MemoryStore, seconds: float) -> float:
    memory = Mind(store=store).create_memory_object("x", 0)
    count = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            memory.set(count)
            count += 1
    return count / (time.perf_counter() - start)


def stepped_pipeline(store: MemoryStore, seconds: float) -> float:
    mind = triune_pipeline(period=0.0, store=store)
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        mind.run(100)
    return sum(c.proc_count for c in mind.codelets) / (time.perf_counter() - start)


def propagation_ms(writer: RedisStore, reader: RedisStore, samples: int) -> list[float]:
    source = Mind(store=writer).create_memory_object("latency", 0)
    arrived = threading.Event()
    Mind(store=reader).create_memory_object("latency").add_observer(lambda _m: arrived.set())
    delays = []
    for i in range(samples):
        arrived.clear()
        start = time.perf_counter()
        source.set(i)
        if not arrived.wait(5):
            raise RuntimeError(f"write {i} did not reach the second node in 5 s")
        delays.append((time.perf_counter() - start) * 1000)
    return delays


def measure(url: str, repeats: int, seconds: float) -> dict[str, Any]:
    rounds: dict[str, list[float]] = {
        "writes in process": [],
        "writes through Redis": [],
        "pipeline in process": [],
        "pipeline through Redis": [],
    }
    delays: list[float] = []
    for round_ in range(repeats):
        namespace = f"bench{round_}"
        rounds["writes in process"].append(writes_per_second(InProcessStore(), seconds))
        with RedisStore(url, namespace=namespace) as store:
            rounds["writes through Redis"].append(writes_per_second(store, seconds))
            store.drop()
        rounds["pipeline in process"].append(stepped_pipeline(InProcessStore(), seconds))
        with RedisStore(url, namespace=namespace) as store:
            rounds["pipeline through Redis"].append(stepped_pipeline(store, seconds))
            store.drop()
        with (
            RedisStore(url, namespace=namespace) as writer,
            RedisStore(url, namespace=namespace) as reader,
        ):
            delays += propagation_ms(writer, reader, samples=200)
            writer.drop()
    medians = {name: statistics.median(values) for name, values in rounds.items()}
    delays.sort()
    return {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "python": sys.version.split()[0],
        "repeats": repeats,
        "seconds": seconds,
        "per_second": medians,
        "write_ratio": medians["writes in process"] / medians["writes through Redis"],
        "pipeline_ratio": medians["pipeline in process"] / medians["pipeline through Redis"],
        "propagation_ms": {
            "median": statistics.median(delays),
            "p99": delays[int(0.99 * (len(delays) - 1))],
            "samples": len(delays),
        },
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--json", action="store_true")
    options = parser.parse_args()
    executable = find_redis_server()
    if executable is None:
        sys.exit("store_sharing.py needs redis-server (Debian package redis-server)")
    with redis_server(executable) as url:
        result = measure(url, options.repeats, options.seconds)
    if options.json:
        print(json.dumps(result))
        return
    print(f"{result['date']}  {result['machine']}  Python {result['python']}")
    for name, value in result["per_second"].items():
        print(f"  {name:<24} {value:>12,.0f} / s")
    print(
        f"  in process / through Redis: writes {result['write_ratio']:.0f}×, "
        f"pipeline {result['pipeline_ratio']:.0f}×"
    )
    latency = result["propagation_ms"]
    print(
        f"  a write reaches the second node in {latency['median']:.3f} ms "
        f"(median; 99th percentile {latency['p99']:.3f} ms; {latency['samples']} writes)"
    )


if __name__ == "__main__":
    main()
