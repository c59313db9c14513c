"""What sharing memories through Redis costs: RedisStore against the in-process store.

Three measurements, each side by side in one run against a Redis server of the benchmark's
own on 127.0.0.1 (``redis-server`` must be installed):

- writes per second to one memory object from one thread;
- proc calls per second of the three-codelet pipeline of ``core_throughput.py`` in stepped
  mode, with every memory in each store: in process; through Redis with each cycle's three
  writes sent together (the default); through Redis with each write sent when made
  (``batching=False``); and, as the limit, a bare redis-py pipeline sending the same three
  write scripts a cycle, with nothing of triune around it;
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

from benchmarks.core_throughput import NAMES, machine, triune_pipeline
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


def bare_pipeline(url: str, namespace: str, seconds: float) -> float:
    """Writes a second of redis-py alone: a pipeline of the store's write script, 3 a cycle.

    The same commands a cycle of the three-codelet pipeline sends (the keys, arguments and
    publish of each write), counted as the pipeline counts proc calls: one a write.
    """
    import redis

    from triune.core._redis_scripts import WRITE

    client = redis.Redis.from_url(url)
    prefix = f"triune:{namespace}"
    client.set(f"{prefix}:epoch", 1)
    for name in NAMES[1:]:
        client.hset(f"{prefix}:memory:{name}", mapping={"version": 0, "info": "0"})
    sha = client.script_load(WRITE)
    writes = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            pipe = client.pipeline(transaction=False)
            for name in NAMES[1:]:
                keys = [f"{prefix}:memory:{name}", f"{prefix}:write:{name}", f"{prefix}:epoch"]
                pipe.evalsha(sha, 3, *keys, 1, str(writes), 0, "", 1, 0, 1, f"1:{writes}")
                writes += 1
            pipe.execute()
    elapsed = time.perf_counter() - start
    client.delete(*client.keys(f"{prefix}:*"))
    client.close()
    return writes / elapsed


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
        "pipeline through Redis, a cycle's writes together": [],
        "pipeline through Redis, a write a round trip": [],
        "bare redis-py pipeline of the same writes": [],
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
            rounds["pipeline through Redis, a cycle's writes together"].append(
                stepped_pipeline(store, seconds)
            )
            store.drop()
        with RedisStore(url, namespace=namespace, batching=False) as store:
            rounds["pipeline through Redis, a write a round trip"].append(
                stepped_pipeline(store, seconds)
            )
            store.drop()
        rounds["bare redis-py pipeline of the same writes"].append(
            bare_pipeline(url, namespace, seconds)
        )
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
        "pipeline_ratio": medians["pipeline in process"]
        / medians["pipeline through Redis, a cycle's writes together"],
        "batching_gain": medians["pipeline through Redis, a cycle's writes together"]
        / medians["pipeline through Redis, a write a round trip"],
        "share_of_limit": medians["pipeline through Redis, a cycle's writes together"]
        / medians["bare redis-py pipeline of the same writes"],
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
        print(f"  {name:<52} {value:>12,.0f} / s")
    print(
        f"  in process / through Redis: writes {result['write_ratio']:.0f}×, "
        f"pipeline {result['pipeline_ratio']:.0f}×"
    )
    print(
        f"  a cycle's writes together / a write a round trip: {result['batching_gain']:.1f}×; "
        f"{result['share_of_limit']:.0%} of the bare redis-py pipeline"
    )
    latency = result["propagation_ms"]
    print(
        f"  a write reaches the second node in {latency['median']:.3f} ms "
        f"(median; 99th percentile {latency['p99']:.3f} ms; {latency['samples']} writes)"
    )


if __name__ == "__main__":
    main()
