"""GLAS evaluation on Table 5.3: the numpy path, the compiled path, and a table lookup's limit.

A population of random trees of N = 7 nodes (the thesis' 1-2-AX tree's size) is evaluated on
Table 5.3's 28 events with best actions assigned, as the learners do: by the numpy path and by
the compiled one (numba, the extra ``fast``). The limit is what no evaluator can beat: the
trees' transition tables already compiled, one lookup per stimulus and nothing else, in
compiled code. The three are measured in turn, interleaved over ``--repeats`` rounds, and the
median of each is quoted with its ratio to the limit.

Usage: ``python benchmarks/glas_evaluation.py [--trees 1500] [--repeats 7] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numba

from benchmarks.core_throughput import machine, printed_as_json
from triune.experiments.glas_batch import table_5_3
from triune.glas import _fast as fast
from triune.glas import compile_tables, evaluate

N = 7


@numba.njit(cache=True)
def _lookups(nxt: np.ndarray, answer: np.ndarray, stimuli: np.ndarray, out: np.ndarray) -> None:
    for p in range(nxt.shape[0]):
        current = 0
        for e in range(stimuli.shape[0]):
            s = stimuli[e]
            out[p, e] = answer[p, current, s]
            current = nxt[p, current, s]


def population(trees: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    parents = np.zeros((trees, N), dtype=np.intp)
    for k in range(1, N):
        parents[:, k] = rng.integers(1, k + 1, trees)
    stimuli = rng.integers(0, 7, (trees, N))
    stimuli[:, 0] = 0
    return parents, stimuli


def timed(run: Callable[[], object], trees: int, seconds: float = 0.5) -> float:
    """Nanoseconds per tree over as many whole runs as fit in ``seconds``."""
    count, start = 0, time.perf_counter()
    while True:
        run()
        count += 1
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return elapsed / count / trees * 1e9


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--trees", type=int, default=1500, help="trees per population")
    parser.add_argument("--repeats", type=int, default=7, help="interleaved rounds")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    events = table_5_3()
    parents, stimuli = population(args.trees)
    tables = compile_tables(parents, stimuli, 7)
    nxt = tables.next.astype(np.intp)
    answer = tables.answer.astype(np.intp)
    event_stimuli = np.ascontiguousarray(events.stimuli, dtype=np.intp)
    out = np.empty((args.trees, len(events)), dtype=np.intp)
    compiled = fast.kernel()
    assert compiled is not None, "numba is needed: pip install 'triune[fast]'"

    def numpy_path() -> object:
        fast._KERNEL[:] = [None]
        try:
            return evaluate(parents, stimuli, None, events, n_stimuli=7, n_actions=3)
        finally:
            fast._KERNEL[:] = [compiled]

    def compiled_path() -> object:
        return evaluate(parents, stimuli, None, events, n_stimuli=7, n_actions=3)

    def limit() -> None:
        _lookups(nxt, answer, event_stimuli, out)

    same = np.array_equal(numpy_path().fitness, compiled_path().fitness)  # type: ignore[attr-defined]
    limit()  # compile before timing
    runs: dict[str, list[float]] = {"numpy": [], "compiled": [], "limit": []}
    for _ in range(args.repeats):
        runs["numpy"].append(timed(numpy_path, args.trees))
        runs["compiled"].append(timed(compiled_path, args.trees))
        runs["limit"].append(timed(limit, args.trees))
    median = {k: statistics.median(v) for k, v in runs.items()}
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "trees": args.trees,
        "events": len(events),
        "nodes": N,
        "ns_per_tree": median,
        "compiled_over_limit": median["compiled"] / median["limit"],
        "numpy_over_compiled": median["numpy"] / median["compiled"],
        "same_fitness": bool(same),
    }
    if printed_as_json(result, args.json):
        return
    print(f"{args.trees} trees of N = {N} on Table 5.3 ({len(events)} events), best actions")
    print(f"{'path':<10} {'ns / tree':>10} {'× limit':>8}")
    for name in ("numpy", "compiled", "limit"):
        print(f"{name:<10} {median[name]:>10.0f} {median[name] / median['limit']:>8.1f}")
    print(f"the same fitnesses on both paths: {same}")


if __name__ == "__main__":
    main()
