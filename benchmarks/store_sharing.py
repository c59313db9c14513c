"""What sharing memories through Redis costs: RedisStore against the in-process store.

Three measurements, each side by side in one run against a Redis server of the benchmark's
own on 127.0.0.1 (``redis-server`` must be installed):

- writes per second to one memory object from one thread;
- proc calls per second of the three-codelet pipeline of ``core_throughput.py`` in stepped
  mode, with every memory in each store: in process; through Redis with each cycle's three
  writes sent together (the default); through Redis with write-behind (``write_behind=True``:
  a thread sends the batches as they gather, several cycles a call, and the clock stops once
  every write has been answered); through Redis with each write sent when made
  (``batching=False``); and bare redis-py calling the same write script once a cycle with the
  same three writes, with nothing of triune around it: the limit of a round trip a cycle;
- how long a write takes to reach a second node (a second store in this process, with its
  own connections): from just before ``set()`` to the other node's observer, median and 99th
  percentile.

With ``--before TREE`` (a git worktree of an older commit), each round also runs the pipeline
through Redis with that tree's store, in a process of its own and without redis-py's C parser
(hiredis, which the store's extra brings now), as it was installed then: the figure to quote
a speed-up against.

Usage: ``python benchmarks/store_sharing.py [--repeats 5] [--seconds 1] [--before TREE] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tests.redis_server import find_redis_server, redis_server

from benchmarks.core_throughput import NAMES, machine, triune_pipeline
from triune import Mind
from triune.core import InProcessStore, MemoryStore
from triune.stores import RedisStore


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
    """Proc calls a second; through Redis, the clock stops once every write has been answered."""
    mind = triune_pipeline(period=0.0, store=store)
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        mind.run(100)
    if isinstance(store, RedisStore):
        store.sync()  # with write-behind, the writes still queued are sent and answered
    return sum(c.proc_count for c in mind.codelets) / (time.perf_counter() - start)


def bare_pipeline(url: str, namespace: str, seconds: float) -> float:
    """Writes a second of redis-py alone: the store's write script, called once a cycle.

    The same command a cycle of the three-codelet pipeline sends (the keys and arguments of
    its three writes, made and published by one call), counted as the pipeline counts proc
    calls: one a write. Nothing listens to the message, as nothing of triune runs around it.
    """
    import redis

    from triune.stores._redis_scripts import WRITE

    client = redis.Redis.from_url(url)
    prefix = f"triune:{namespace}"
    client.set(f"{prefix}:epoch", 1)
    for name in NAMES[1:]:
        client.hset(
            f"{prefix}:memory:{name}", mapping={"version": 0, "info": "0", "evaluation": "0.0"}
        )
    sha = client.script_load(WRITE)
    keys = [f"{prefix}:epoch", f"{prefix}:states:1", *(f"{prefix}:memory:{n}" for n in NAMES[1:])]
    writes = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            each = []
            for name in NAMES[1:]:
                each.append([name, str(writes), False, 0, f"1:{writes}"])
                writes += 1
            client.evalsha(sha, len(keys), *keys, 1, 1, json.dumps(each))
    elapsed = time.perf_counter() - start
    client.delete(*client.keys(f"{prefix}:*"))
    client.close()
    return writes / elapsed


BEFORE = """
import sys, time
sys.modules["hiredis"] = None  # as installed then: redis-py without its C parser
from benchmarks.core_throughput import triune_pipeline
from triune.stores import RedisStore
url, namespace, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
with RedisStore(url, namespace=namespace) as store:
    mind = triune_pipeline(period=0.0, store=store)
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        mind.run(100)
    print(sum(c.proc_count for c in mind.codelets) / (time.perf_counter() - start))
    store.drop()
"""


def before_pipeline(tree: Path, url: str, namespace: str, seconds: float) -> float:
    """The stepped pipeline through Redis with the store of the sources in ``tree``."""
    env = {**os.environ, "PYTHONPATH": f"{tree / 'src'}{os.pathsep}{tree}"}
    done = subprocess.run(
        [sys.executable, "-c", BEFORE, url, namespace, str(seconds)],
        cwd=tree,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return float(done.stdout.split()[-1])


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


def measure(url: str, repeats: int, seconds: float, before: Path | None) -> dict[str, Any]:
    rounds: dict[str, list[float]] = {
        "writes in process": [],
        "writes through Redis": [],
        "pipeline in process": [],
        "pipeline through Redis, a cycle's writes together": [],
        "pipeline through Redis, write-behind": [],
        "pipeline through Redis, a write a round trip": [],
        "bare redis-py, the same write script a cycle": [],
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
        with RedisStore(url, namespace=namespace, write_behind=True) as store:
            rounds["pipeline through Redis, write-behind"].append(stepped_pipeline(store, seconds))
            store.drop()
        with RedisStore(url, namespace=namespace, batching=False) as store:
            rounds["pipeline through Redis, a write a round trip"].append(
                stepped_pipeline(store, seconds)
            )
            store.drop()
        rounds["bare redis-py, the same write script a cycle"].append(
            bare_pipeline(url, namespace, seconds)
        )
        if before is not None:
            rounds.setdefault("pipeline through Redis, the tree before", []).append(
                before_pipeline(before, url, f"before{round_}", seconds)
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
        "against_before": medians["pipeline through Redis, a cycle's writes together"]
        / medians["pipeline through Redis, the tree before"]
        if before is not None
        else None,
        "write_behind_against_before": medians["pipeline through Redis, write-behind"]
        / medians["pipeline through Redis, the tree before"]
        if before is not None
        else None,
        "write_behind_gain": medians["pipeline through Redis, write-behind"]
        / medians["pipeline through Redis, a cycle's writes together"],
        "share_of_limit": medians["pipeline through Redis, a cycle's writes together"]
        / medians["bare redis-py, the same write script a cycle"],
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
    parser.add_argument(
        "--before",
        type=Path,
        help="also run the pipeline with the store of this tree (a git worktree), without hiredis",
    )
    options = parser.parse_args()
    executable = find_redis_server()
    if executable is None:
        sys.exit("store_sharing.py needs redis-server (Debian package redis-server)")
    with redis_server(executable) as url:
        result = measure(url, options.repeats, options.seconds, options.before)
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
        f"{result['share_of_limit']:.0%} of bare redis-py"
    )
    print(f"  write-behind / a cycle's writes together: {result['write_behind_gain']:.1f}×")
    if result["against_before"] is not None:
        print(f"  a cycle's writes together / the tree before: {result['against_before']:.1f}×")
        print(f"  write-behind / the tree before: {result['write_behind_against_before']:.1f}×")
    latency = result["propagation_ms"]
    print(
        f"  a write reaches the second node in {latency['median']:.3f} ms "
        f"(median; 99th percentile {latency['p99']:.3f} ms; {latency['samples']} writes)"
    )


if __name__ == "__main__":
    main()
