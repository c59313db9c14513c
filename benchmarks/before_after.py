"""The runtime, the network's step and GLAS' evaluation, for two source trees, side by side.

Each round runs, from each tree's own ``benchmarks/``, ``core_throughput.py`` (stepped and
real-time proc calls per second), ``bn_scaling.py`` (the engine's milliseconds per step at
1,000 and 10,000 behaviors, the spBN and the extended network) and ``glas_evaluation.py``
(nanoseconds per tree of the compiled walk, and of the table-lookup limit), on the tree before,
then on the tree after; rounds interleave, so both trees see the same machine. Medians and the
ratio of after to before are printed: for throughput higher is better, for times lower.

Usage: ``python benchmarks/before_after.py BEFORE_TREE AFTER_TREE [--rounds 5] [--json]``
(each tree a checkout of triune; ``git worktree add /tmp/before COMMIT`` makes one).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json

HIGHER_IS_BETTER = ("stepped", "real time")


def measure(tree: Path) -> dict[str, float]:
    """One round of every figure, from ``tree``'s own benchmarks and sources."""
    env = {**os.environ, "PYTHONPATH": f"{tree / 'src'}{os.pathsep}{tree}"}

    def run(script: str, *args: str) -> dict[str, Any]:
        out = subprocess.run(
            [sys.executable, str(tree / "benchmarks" / script), *args, "--json"],
            env=env,
            capture_output=True,
            text=True,
            check=True,
        )
        return dict(json.loads(out.stdout))

    core = run("core_throughput.py", "--repeats", "1", "--seconds", "1")
    bn = run("bn_scaling.py", "--sizes", "1000", "10000", "--steps", "40")
    glas = run("glas_evaluation.py", "--repeats", "3")
    calls = core["proc_calls_per_second"]
    rows = {row["n"]: row for row in bn["rows"]}
    return {
        "stepped": float(calls["triune stepped"]),
        "real time": float(calls["triune real time (threads, period 0)"]),
        "bn step ms, 1,000": float(rows[1000]["engine_ms_per_step"]),
        "bn step ms, 10,000": float(rows[10000]["engine_ms_per_step"]),
        "extended step ms, 10,000": float(rows[10000]["extended_ms_per_step"]),
        "GLAS compiled ns a tree": float(glas["ns_per_tree"]["compiled"]),
        "GLAS limit ns a tree": float(glas["ns_per_tree"]["limit"]),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    samples: dict[str, list[dict[str, float]]] = {"before": [], "after": []}
    for _ in range(args.rounds):
        samples["before"].append(measure(args.before))
        samples["after"].append(measure(args.after))
    keys = list(samples["before"][0])
    medians = {
        side: {k: statistics.median(s[k] for s in rounds) for k in keys}
        for side, rounds in samples.items()
    }
    b, a = medians["before"], medians["after"]
    # each figure as a speed ratio, after / before: above 1 is faster
    speed = {k: a[k] / b[k] if k in HIGHER_IS_BETTER else b[k] / a[k] for k in keys}
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "rounds": args.rounds,
        "before": b,
        "after": a,
        "speed_after_over_before": speed,
        "GLAS compiled over limit": {
            side: m["GLAS compiled ns a tree"] / m["GLAS limit ns a tree"]
            for side, m in medians.items()
        },
    }
    if printed_as_json(result, args.json):
        return
    print(f"{args.rounds} rounds, medians")
    print(f"  {'figure':<26} {'before':>12} {'after':>12} {'speed':>7}")
    for k in keys:
        print(f"  {k:<26} {b[k]:>12,.3f} {a[k]:>12,.3f} {speed[k]:>7.3f}")
    ratios = result["GLAS compiled over limit"]
    print(f"  GLAS compiled / limit: before {ratios['before']:.2f}, after {ratios['after']:.2f}")


if __name__ == "__main__":
    main()
