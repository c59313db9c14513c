"""The whole test suite's wall time: ``make test`` of a tree before against this tree's.

Both run one after the other in one environment (this tree's ``.venv``, with every extra),
each from cold caches (no mypy, pytest, ruff or import-linter cache), the sources on
``PYTHONPATH``; the environment is never reinstalled (``make -o``).

Usage: ``python benchmarks/suite_time.py BEFORE_TREE [--venv .venv] [--json]``
(``git worktree add /tmp/before b652666`` makes the tree before).
"""

from __future__ import annotations

import argparse
import datetime
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json

HERE = Path(__file__).resolve().parent.parent
CACHES = (".mypy_cache", ".pytest_cache", ".ruff_cache", ".import_linter_cache", ".hypothesis")


def make_test(tree: Path, venv: Path, log: Path) -> tuple[float, int]:
    """Seconds ``make test`` takes in ``tree`` from cold caches, and its exit status."""
    for cache in CACHES:
        shutil.rmtree(tree / cache, ignore_errors=True)
    stamp = venv / ".installed-dev"
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    start = time.perf_counter()
    with log.open("w") as out:
        status = subprocess.run(
            ["make", "-o", str(stamp), "test", f"VENV={venv}", f"STAMP={stamp}"],
            cwd=tree,
            env=env,
            stdout=out,
            stderr=subprocess.STDOUT,
            check=False,
        ).returncode
    return time.perf_counter() - start, status


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("before", type=Path, help="a checkout of the tree before")
    parser.add_argument("--venv", type=Path, default=HERE / ".venv")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    venv = args.venv.resolve()
    before, before_status = make_test(args.before.resolve(), venv, Path("suite-before.log"))
    after, after_status = make_test(HERE, venv, Path("suite-after.log"))
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "seconds": {"before": before, "after": after},
        "exit_status": {"before": before_status, "after": after_status},
        "after_over_before": after / before,
    }
    if printed_as_json(result, args.json):
        return
    print("make test, cold caches (logs: suite-before.log, suite-after.log)")
    print(f"  before ({args.before}): {before:6.1f} s   exit {before_status}")
    print(f"  after:  {after:6.1f} s   exit {after_status}   {after / before:.2f} of the time")


if __name__ == "__main__":
    main()
