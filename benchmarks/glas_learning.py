"""GLAS learning on Table 5.3 (published profile): the thesis' sweep and each optimizer's record.

(a) Wall time of the full sweep N = 2..9 with the thesis' GA settings (``ga-thesis``).
(b) Over ``--seeds`` seeds, how often each optimizer reaches the optimum at N = 6, 7 and 8,
    and its median time per N. The optima of N = 6 and 7 come from the exhaustive search
    (run here, it takes minutes for N = 7); N = 8 has 4.2·10^9 trees, beyond it, so its
    reference is the thesis' 42.3333 (the report says whether any run exceeded it).

Usage: ``python benchmarks/glas_learning.py [--seeds 20] [--optimizers default ga ga-thesis sa]
[--no-exhaustive] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from triune.experiments.glas_batch import table_5_3
from triune.glas import METHODS, exhaustive, learn

THESIS = {6: 40.2857, 7: 43.25, 8: 42.3333}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--optimizers", nargs="+", default=list(METHODS), choices=list(METHODS))
    parser.add_argument(
        "--no-exhaustive",
        action="store_true",
        help="use the thesis' values as the optima of N = 6, 7",
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    events = table_5_3()

    start = time.perf_counter()
    sweep = learn(events, range(2, 10), optimizer="ga-thesis", seed=0, n_stimuli=7, n_actions=3)
    sweep_seconds = time.perf_counter() - start

    optimum: dict[int, float] = {}
    exhaustive_seconds: dict[int, float] = {}
    for n in (6, 7):
        if args.no_exhaustive:
            optimum[n] = THESIS[n]
            continue
        start = time.perf_counter()
        optimum[n] = exhaustive(events, n, n_stimuli=7, n_actions=3).fitness
        exhaustive_seconds[n] = time.perf_counter() - start
    optimum[8] = THESIS[8]

    rows: list[dict[str, Any]] = []
    for name in args.optimizers:
        for n in (6, 7, 8):
            fitnesses, seconds = [], []
            for seed in range(args.seeds):
                best = learn(events, n, optimizer=name, seed=seed, n_stimuli=7, n_actions=3).best
                fitnesses.append(best.fitness)
                seconds.append(best.seconds)
            rows.append(
                {
                    "optimizer": name,
                    "nodes": n,
                    "optimum": optimum[n],
                    "reached": sum(round(f, 4) >= round(optimum[n], 4) for f in fitnesses),
                    "exceeded": sum(round(f, 4) > round(optimum[n], 4) for f in fitnesses),
                    "runs": args.seeds,
                    "median_seconds": statistics.median(seconds),
                    "max_seconds": max(seconds),
                    "worst_fitness": min(fitnesses),
                }
            )
    result: dict[str, Any] = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "thesis_sweep_seconds": sweep_seconds,
        "thesis_sweep_fitness": {r.nodes: r.fitness for r in sweep.results},
        "optimum": optimum,
        "exhaustive_seconds": exhaustive_seconds,
        "rows": rows,
    }
    if printed_as_json(result, args.json):
        return
    print(
        f"(a) the thesis' GA sweep N = 2..9: {sweep_seconds:.2f} s; best fitness "
        + ", ".join(f"{n}: {f:.4f}" for n, f in result["thesis_sweep_fitness"].items())
    )
    print(
        "    optima: "
        + ", ".join(f"N = {n}: {v:.4f}" for n, v in optimum.items())
        + (
            ""
            if args.no_exhaustive
            else " (exhaustive: "
            + ", ".join(f"N = {n} in {s:.0f} s" for n, s in exhaustive_seconds.items())
            + ")"
        )
    )
    print()
    print("| optimizer | N | reached the optimum | median s / N | slowest s | worst fitness |")
    print("|---|---:|---:|---:|---:|---:|")
    for row in rows:
        print(
            f"| {row['optimizer']} | {row['nodes']} | {row['reached']}/{row['runs']} "
            f"| {row['median_seconds']:.3f} | {row['max_seconds']:.3f} "
            f"| {row['worst_fitness']:.4f} |"
        )
    above = sum(row["exceeded"] for row in rows if row["nodes"] == 8)
    print(f"\nruns above the N = 8 reference (the thesis' 42.3333): {above}")


if __name__ == "__main__":
    main()
