"""A learning sweep made serially, over 2 local processes, and over a local Dask cluster of 2.

The sweep is ``triune glas learn``'s: Table 5.3's events, N = 2..9, seeds 0..``--seeds``-1, the
default optimizer, so 8 × seeds searches of about a quarter of a second each. Each way runs
the same sweep in turn, in interleaved rounds, and the results are compared: they must be the
same to the last bit. Wall times include starting the pool or the cluster (a cluster is made
for the sweep and closed after, as ``--dask local:2`` does).

Usage: ``python benchmarks/sweep_spread.py [--seeds 8] [--repeats 3] [--json]``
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
from triune._parallel import spread
from triune.experiments.glas_batch import table_5_3
from triune.glas import sweep

WAYS = {"serial": (1, None), "2 processes": (2, None), "Dask, local:2": (1, "local:2")}


def one_sweep(seeds: int, jobs: int, dask: str | None) -> tuple[float, list[Any]]:
    """Seconds the sweep takes made this way, and its results as JSON."""
    start = time.perf_counter()
    with spread(jobs, dask) as mapper:
        results = sweep(
            table_5_3(),
            range(2, 10),
            seeds=list(range(seeds)),
            n_stimuli=7,
            n_actions=3,
            map=mapper,
        )
    return time.perf_counter() - start, [r.to_json() for r in results]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    seconds: dict[str, list[float]] = {way: [] for way in WAYS}
    reference: list[Any] | None = None
    same = True
    for _ in range(args.repeats):
        for way, (jobs, dask) in WAYS.items():
            took, results = one_sweep(args.seeds, jobs, dask)
            seconds[way].append(took)
            reference = results if reference is None else reference
            same = same and results == reference
    medians = {way: statistics.median(values) for way, values in seconds.items()}
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "python": sys.version.split()[0],
        "searches": 8 * args.seeds,
        "repeats": args.repeats,
        "seconds": medians,
        "speedup": {way: medians["serial"] / medians[way] for way in WAYS},
        "results_identical": same,
    }
    if printed_as_json(result, args.json):
        return
    searches = result["searches"]
    print(f"  {searches} searches (N = 2..9 × {args.seeds} seeds), medians of {args.repeats}")
    for way in WAYS:
        print(f"  {way:<16} {medians[way]:7.2f} s   {result['speedup'][way]:.2f}× serial")
    print(f"  results identical: {same}")


if __name__ == "__main__":
    main()
