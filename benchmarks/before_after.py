"""Core throughput and a behavior network step, for two source trees, side by side in one run.

Each round runs ``core_throughput.py`` (stepped and real-time proc calls per second) and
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


def measure(tree: Path) -> tuple[float, float, float]:
    """(stepped and real-time proc calls per second, engine ms per step at n = 10,000)."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}

    def run(*args: str) -> dict[str, object]:
        out = subprocess.run(
            [sys.executable, *args, "--json"], env=env, capture_output=True, text=True, check=True
        )
        return dict(json.loads(out.stdout))

    core = run(str(HERE / "core_throughput.py"), "--repeats", "1", "--seconds", "1")
    bn = run(str(HERE / "bn_scaling.py"), "--sizes", "10000", "--steps", "40")
    calls = core["proc_calls_per_second"]
    stepped = calls["triune stepped"]  # type: ignore[index]
    real_time = calls["triune real time (threads, period 0)"]  # type: ignore[index]
    step_ms = bn["rows"][0]["engine_ms_per_step"]  # type: ignore[index]
    return float(stepped), float(real_time), float(step_ms)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    samples: dict[str, list[tuple[float, float, float]]] = {"before": [], "after": []}
    for _ in range(args.rounds):
        samples["before"].append(measure(args.before))
        samples["after"].append(measure(args.after))
    medians = {
        k: tuple(statistics.median(s[i] for s in v) for i in range(3)) for k, v in samples.items()
    }
    print(
        f"{datetime.date.today()}  {platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores  Python {platform.python_version()}  {args.rounds} rounds"
    )
    for k, (stepped, real_time, step_ms) in medians.items():
        print(
            f"  {k:<6}  stepped {stepped:>10,.0f}  real time {real_time:>10,.0f} proc calls/s"
            f"   bn step {step_ms:.3f} ms"
        )
    b, a = medians["before"], medians["after"]
    print(
        f"  after / before: stepped {a[0] / b[0]:.3f}, real time {a[1] / b[1]:.3f}, "
        f"bn step time {a[2] / b[2]:.3f}"
    )


if __name__ == "__main__":
    main()
