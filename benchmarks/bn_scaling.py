"""Time per step of the behavior network engine on random networks, against a straightforward one.

Random networks of n behaviors, each with 3 preconditions, 1 soft precondition,
2 add and 1 delete propositions drawn from 2n propositions, half of them true,
and n/10 permanent goals. The engine (`triune.bn.BehaviorNetwork`) and the
straightforward implementation of SPEC section 3 kept in the tests
(`tests/bn/reference.py`, loops over every pair) run on the same networks in
the same process; the straightforward one only up to n = 1,000.

Usage: ``python benchmarks/bn_scaling.py [--sizes 100 1000 10000] [--steps 20] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tests.bn.reference import ReferenceNetwork

from benchmarks.core_throughput import machine
from triune.bn import Behavior, BehaviorNetwork, Goals, Parameters

REFERENCE_LIMIT = 1000


def random_network(n: int, seed: int) -> tuple[list[Behavior], set[str], set[str]]:
    rng = np.random.default_rng(seed)
    props = [f"p{i}" for i in range(2 * n)]
    behaviors = []
    for i in range(n):
        drawn = rng.choice(2 * n, size=7, replace=False)
        names = [props[k] for k in drawn]
        behaviors.append(Behavior(f"b{i}", names[:3], names[3:4], names[4:6], names[6:7]))
    state = {props[k] for k in rng.choice(2 * n, size=n, replace=False)}
    goals = {props[k] for k in rng.choice(2 * n, size=max(1, n // 10), replace=False)}
    return behaviors, state, goals


def time_engine(
    behaviors: list[Behavior], state: set[str], goals: set[str], steps: int
) -> tuple[float, float]:
    """Seconds to compile, and the median seconds per step."""
    net = BehaviorNetwork(behaviors, Parameters(), state=state, goals=Goals(permanent=goals))
    start = time.perf_counter()
    net.links  # noqa: B018  # compile once, timed apart
    compile_seconds = time.perf_counter() - start
    net.step()  # first step builds the state vector
    samples = []
    for _ in range(steps):
        start = time.perf_counter()
        net.step()
        samples.append(time.perf_counter() - start)
    return compile_seconds, statistics.median(samples)


def time_reference(
    behaviors: list[Behavior], state: set[str], goals: set[str], steps: int
) -> float:
    net = ReferenceNetwork(behaviors, Parameters())
    samples = []
    for _ in range(steps):
        start = time.perf_counter()
        net.step(state, goals, set(), set())
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    parser.add_argument("--steps", type=int, default=20, help="engine steps timed per size")
    parser.add_argument(
        "--reference-steps", type=int, default=2, help="straightforward steps per size"
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    rows: list[dict[str, Any]] = []
    for n in args.sizes:
        behaviors, state, goals = random_network(n, seed=n)
        compile_seconds, engine = time_engine(behaviors, state, goals, args.steps)
        row: dict[str, Any] = {
            "n": n,
            "links": BehaviorNetwork(behaviors).links.link_count(),
            "compile_ms": compile_seconds * 1e3,
            "engine_ms_per_step": engine * 1e3,
        }
        if n <= REFERENCE_LIMIT:
            reference = time_reference(behaviors, state, goals, args.reference_steps)
            row["straightforward_ms_per_step"] = reference * 1e3
            row["speedup"] = reference / engine
        rows.append(row)
    result = {"date": datetime.date.today().isoformat(), "machine": machine(), "rows": rows}
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{result['date']}  {result['machine']}")
    print()
    print(
        "| n | links | compile (ms) | engine (ms / step) | straightforward (ms / step) | speed-up |"
    )
    print("|---:|---:|---:|---:|---:|---:|")
    for row in rows:
        ref = row.get("straightforward_ms_per_step")
        speedup = row.get("speedup")
        shown_ref = "—" if ref is None else f"{ref:,.1f}"
        shown_speedup = "—" if speedup is None else f"{speedup:,.0f}"
        print(
            f"| {row['n']:,} | {row['links']:,} | {row['compile_ms']:.1f} "
            f"| {row['engine_ms_per_step']:.3f} | {shown_ref} | {shown_speedup} |"
        )


if __name__ == "__main__":
    main()
