"""Time per step of the behavior network engine on random networks, against two plain versions.

Random networks of n behaviors, each with 3 preconditions, 1 soft precondition,
2 add and 1 delete propositions drawn from 2n propositions, half of them true,
and n/10 permanent goals. Three ways of computing the same step run on the same
networks in the same process:

- the engine (`triune.bn.BehaviorNetwork`): the compiled links as arrays, a
  step a few numpy scatters;
- a plain Python loop over the same compiled links, behavior by behavior
  (`triune.bn.behavior_terms`, which the codelet binding uses), then the same
  normalization and selection: what the indexing alone buys;
- the straightforward implementation of the equations kept in the tests
  (`tests/bn/reference.py`: sets, and loops over every pair of behaviors),
  only up to n = 1,000;
- the engine in extended mode on the same behaviors: the true propositions
  with truth values drawn from (0, 1], every behavior using one unit of one of
  ten resources (n/20 units each), so that a step weighs every link by truth
  values and selects concurrently.

The engine's spBN and extended steps alternate, step by step, in the same loop.

Usage: ``python benchmarks/bn_scaling.py [--sizes 100 1000 10000] [--steps 20] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tests.bn.reference import ReferenceNetwork

from benchmarks.core_throughput import machine, printed_as_json
from triune.bn import (
    EXTENDED,
    Behavior,
    BehaviorNetwork,
    Goals,
    Parameters,
    behavior_terms,
    normalize,
    select,
)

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


def time_both(
    behaviors: list[Behavior], state: set[str], goals: set[str], steps: int, seed: int
) -> tuple[float, float, float]:
    """Median seconds per step of the spBN and the extended engine, stepped in turn.

    Also returns the mean number of behaviors the extended network ran per step.
    """
    rng = np.random.default_rng(seed)
    spbn = BehaviorNetwork(behaviors, Parameters(), state=state, goals=Goals(permanent=goals))
    resources = {f"r{i}": max(1, len(behaviors) // 20) for i in range(10)}
    extended_behaviors = [
        Behavior(
            b.name, b.preconditions, b.soft_preconditions, b.add, b.delete,
            uses={f"r{i % 10}": 1},
        )
        for i, b in enumerate(behaviors)
    ]  # fmt: skip
    truth = {p: float(rng.uniform(0.01, 1.0)) for p in sorted(state)}
    extended = BehaviorNetwork(
        extended_behaviors,
        Parameters(mode=EXTENDED),
        state=truth,
        goals=Goals(permanent=goals),
        resources=resources,
    )
    spbn.step()
    extended.step()
    spbn_samples, extended_samples, ran = [], [], []
    for _ in range(steps):
        start = time.perf_counter()
        spbn.step()
        spbn_samples.append(time.perf_counter() - start)
        start = time.perf_counter()
        ran.append(len(extended.step().ran))
        extended_samples.append(time.perf_counter() - start)
    return (
        statistics.median(spbn_samples),
        statistics.median(extended_samples),
        float(np.mean(ran)),
    )


def time_link_loop(
    behaviors: list[Behavior], state: set[str], goals: set[str], steps: int
) -> float:
    """Median seconds per step of a Python loop over the compiled links, behavior by behavior."""
    net = BehaviorNetwork(behaviors, Parameters(), state=state, goals=Goals(permanent=goals))
    links = net.links
    inputs = net.step_inputs()
    s, g, r = inputs.s, inputs.g, inputs.r
    alpha = np.zeros(links.n)
    theta_now = net.parameters.theta
    samples = []
    for _ in range(steps):
        start = time.perf_counter()
        executable = links.executable(s)
        raw = np.empty(links.n)
        for y in range(links.n):
            state_in, goals_in, protect, backward, forward, take = behavior_terms(
                links, y, alpha, s, g, r, executable
            )
            raw[y] = alpha[y] + state_in + goals_in - protect + backward + forward - take
        _, _, scaled = normalize(raw, links.parameters.pi)
        chosen = select(scaled, executable, theta_now, net.parameters.theta)
        alpha, theta_now = chosen.activation, chosen.theta_after
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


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
    parser.add_argument(
        "--loop-steps", type=int, default=3, help="steps of the loop over links per size"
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
        loop = time_link_loop(behaviors, state, goals, args.loop_steps)
        spbn_step, extended_step, ran = time_both(behaviors, state, goals, args.steps, seed=n)
        row["spbn_ms_per_step_beside_extended"] = spbn_step * 1e3
        row["extended_ms_per_step"] = extended_step * 1e3
        row["extended_over_spbn"] = extended_step / spbn_step
        row["extended_ran_per_step"] = ran
        row["link_loop_ms_per_step"] = loop * 1e3
        row["engine_speedup_over_link_loop"] = loop / engine
        if n <= REFERENCE_LIMIT:
            reference = time_reference(behaviors, state, goals, args.reference_steps)
            row["straightforward_ms_per_step"] = reference * 1e3
            row["speedup"] = reference / engine
            row["link_loop_speedup_over_straightforward"] = reference / loop
        rows.append(row)
    result = {"date": datetime.date.today().isoformat(), "machine": machine(), "rows": rows}
    if printed_as_json(result, args.json):
        return
    print(
        "| n | links | compile (ms) | engine (ms / step) | loop over links (ms / step) "
        "| straightforward (ms / step) | engine ÷ loop | loop ÷ straightforward |"
    )
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for row in rows:
        ref = row.get("straightforward_ms_per_step")
        shown_ref = "not run" if ref is None else f"{ref:,.1f}"
        by_index = row.get("link_loop_speedup_over_straightforward")
        shown_index = "not run" if by_index is None else f"{by_index:,.0f}×"
        print(
            f"| {row['n']:,} | {row['links']:,} | {row['compile_ms']:.1f} "
            f"| {row['engine_ms_per_step']:.3f} | {row['link_loop_ms_per_step']:,.1f} "
            f"| {shown_ref} | {row['engine_speedup_over_link_loop']:,.0f}× | {shown_index} |"
        )
    print()
    print("| n | spBN (ms / step) | extended (ms / step) | extended ÷ spBN | ran per step |")
    print("|---:|---:|---:|---:|---:|")
    for row in rows:
        print(
            f"| {row['n']:,} | {row['spbn_ms_per_step_beside_extended']:.3f} "
            f"| {row['extended_ms_per_step']:.3f} | {row['extended_over_spbn']:.2f} "
            f"| {row['extended_ran_per_step']:.1f} |"
        )


if __name__ == "__main__":
    main()
