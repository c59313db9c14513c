"""Core throughput and a behavior network step, for two source trees, side by side in one run.

Each round runs ``core_throughput.py`` (stepped mode, proc calls per second) and
``bn_scaling.py`` (engine milliseconds per step at 10,000 behaviors) on the tree before,
then on the tree after; rounds interleave, so both trees see the same machine. Medians and
the ratio after / before are printed.

Usage: ``python benchmarks/before_after.py BEFORE_TREE AFTER_TREE [--rounds 5]`` (each tree a
checkout of triune; ``git worktree add /tmp/before COMMIT`` makes one).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def measure(tree: Path) -> tuple[float, float]:
    """(stepped proc calls per second, engine ms per step at n = 10,000) for ``tree``."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}

    def run(*args: str) -> dict[str, object]:
        out = subprocess.run(
            [sys.executable, *args, "--json"], env=env, capture_output=True, text=True, check=True
        )
        return dict(json.loads(out.stdout))

    core = run(str(HERE / "core_throughput.py"), "--repeats", "1", "--seconds", "1")
    bn = run(str(HERE / "bn_scaling.py"), "--sizes", "10000", "--steps", "40")
    stepped = core["proc_calls_per_second"]["triune stepped"]  # type: ignore[index]
    step_ms = bn["rows"][0]["engine_ms_per_step"]  # type: ignore[index]
    return float(stepped), float(step_ms)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    samples: dict[str, list[tuple[float, float]]] = {"before": [], "after": []}
    for _ in range(args.rounds):
        samples["before"].append(measure(args.before))
        samples["after"].append(measure(args.after))
    medians = {
        k: (statistics.median(s[0] for s in v), statistics.median(s[1] for s in v))
        for k, v in samples.items()
    }
    print(
        f"{datetime.date.today()}  {platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores  Python {platform.python_version()}  {args.rounds} rounds"
    )
    for k, (stepped, step_ms) in medians.items():
        print(f"  {k:<6}  stepped {stepped:>12,.0f} proc calls/s   bn step {step_ms:.3f} ms")
    b, a = medians["before"], medians["after"]
    print(f"  after / before: stepped {a[0] / b[0]:.3f}, bn step time {a[1] / b[1]:.3f}")


if __name__ == "__main__":
    main()
