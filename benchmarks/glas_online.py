"""On-line GLAS over 20 seeds: from scratch on the thesis stream; the standard task, with baselines.

(a) Thesis stream, N_e = 100: for each seed, the first iteration whose tree reaches 95%
    greedy accuracy on a fresh stream, and the first with every target right (10 iterations).
(b) Standard task: outer loops to criterion (no greedy error in two consecutive epochs of 25
    outer loops) within a budget, and wall time, for GLAS, GLAS with the resetting walk and
    each baseline, same seeds.

Usage: ``python benchmarks/glas_online.py [--seeds 20] [--budget 3000] [--json]``
"""

from __future__ import annotations

import argparse
import datetime
import statistics
import sys
import time
from functools import partial
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json
from triune.baselines import learners, run_glas
from triune.envs.onetwoax import OneTwoAXEnv
from triune.experiments.glas_strong import RESETTING
from triune.glas import RESETTING as RESETTING_WALK
from triune.glas import AgentConfig, OnlineAgent


def from_scratch(seed: int, iterations: int) -> dict[str, Any]:
    start = time.perf_counter()
    agent = OnlineAgent(OneTwoAXEnv("thesis", episode_length=10**9), AgentConfig(seed=seed))
    rows = list(agent.iterate(iterations))
    first_95 = next((r.iteration for r in rows if (r.accuracy or 0) >= 0.95), None)
    first_targets = next((r.iteration for r in rows if r.target_accuracy == 1.0), None)
    return {
        "seed": seed,
        "first_95": first_95,
        "first_all_targets": first_targets,
        "final_accuracy": rows[-1].accuracy,
        "seconds": time.perf_counter() - start,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--budget", type=int, default=3000, help="outer loops per run")
    parser.add_argument("--iterations", type=int, default=10)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    seeds = list(range(args.seeds))

    scratch = [from_scratch(seed, args.iterations) for seed in seeds]
    task: dict[str, list[dict[str, Any]]] = {}
    runs = dict(learners())
    runs = {"GLAS": runs.pop("GLAS"), RESETTING: partial(run_glas, profile=RESETTING_WALK), **runs}
    for name, run in runs.items():
        task[name] = [run(seed, args.budget).to_json() for seed in seeds]

    summary: dict[str, Any] = {}
    for name, results in task.items():
        loops = [r["loops_to_criterion"] for r in results if r["reached"]]
        summary[name] = {
            "reached": len(loops),
            "median_loops": statistics.median(loops) if loops else None,
            "min_loops": min(loops) if loops else None,
            "max_loops": max(loops) if loops else None,
            "median_seconds": statistics.median(r["seconds"] for r in results),
            "total_seconds": sum(r["seconds"] for r in results),
        }
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "seeds": args.seeds,
        "budget": args.budget,
        "from_scratch": scratch,
        "standard_task": summary,
    }
    if printed_as_json(result, args.json):
        return
    hits = [r for r in scratch if r["first_95"] is not None]
    targets = [r["first_all_targets"] for r in scratch if r["first_all_targets"] is not None]
    print(
        f"(a) thesis stream: {len(hits)} of {len(seeds)} seeds reach 95% greedy accuracy within "
        f"{args.iterations} iterations (median first iteration "
        f"{statistics.median(r['first_95'] for r in hits) if hits else '—'}); "
        f"{len(targets)} of {len(seeds)} answer every target right within {args.iterations} "
        f"(median first iteration {statistics.median(targets) if targets else '—'}); median "
        f"{statistics.median(r['seconds'] for r in scratch):.1f} s per run"
    )
    print()
    print(f"(b) standard task, budget {args.budget} outer loops:")
    print()
    print("| learner | reached | median outer loops (range) | median s / run | total s |")
    print("|---|---:|---:|---:|---:|")
    for name, s in summary.items():
        shown = (
            "—"
            if s["median_loops"] is None
            else f"{s['median_loops']:g} ({s['min_loops']}–{s['max_loops']})"
        )
        print(
            f"| {name} | {s['reached']}/{args.seeds} | {shown} | {s['median_seconds']:.1f} "
            f"| {s['total_seconds']:.0f} |"
        )
    lstm = summary.get("LSTM (supervised)")
    for name in ("GLAS", RESETTING):
        glas = summary[name]
        if lstm and glas["median_loops"] and lstm["median_loops"]:
            print()
            loops_ratio = lstm["median_loops"] / glas["median_loops"]
            time_ratio = glas["median_seconds"] / lstm["median_seconds"]
            print(
                f"{name} needs {loops_ratio:.1f}× fewer outer loops than the supervised LSTM "
                f"(medians), at {time_ratio:.2f}× its wall time per run"
            )


if __name__ == "__main__":
    main()
