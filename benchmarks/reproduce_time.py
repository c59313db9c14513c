"""The main job's wall time: ``triune reproduce`` of a tree before, against this tree, in one run.

The experiments the tree before has (by default those of commit 642b2b6: assistive,
cognitive-cycle, explorer, glas-batch, glas-online) run there with its defaults, then here
with ``--jobs`` processes; the experiments added since run here apart and are timed on their
own. Each run writes its report to a temporary folder; the numbers both versions of an
experiment report are compared, timings aside.

Usage: ``python benchmarks/reproduce_time.py BEFORE_TREE [--jobs 2] [--keep DIR] [--json]``
(``git worktree add /tmp/before 642b2b6`` makes the tree before).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks.core_throughput import machine, printed_as_json

HERE = Path(__file__).resolve().parent

BEFORE = ("assistive", "cognitive-cycle", "explorer", "glas-batch", "glas-online")
LATER = ("continuous-explorer", "kitchen", "assistive-learning", "glas-strong")
RUN = "import sys; from triune.cli import main; sys.exit(main(sys.argv[1:]))"


def reproduce(tree: Path, names: tuple[str, ...], out: Path, *extra: str) -> float:
    """Seconds ``triune reproduce NAMES`` takes with the sources of ``tree``."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", RUN, "reproduce", *names, "-o", str(out), "--quiet", *extra],
        env=env,
        check=False,
        stdout=subprocess.DEVNULL,
    )
    return time.perf_counter() - start


def differences(before: Any, after: Any, path: str = "") -> list[str]:
    """Where the numbers both versions report differ.

    Wall times are left aside, and so are keys only one has: what an experiment added since.
    """
    if isinstance(before, dict) and isinstance(after, dict):
        out = []
        for key in sorted(set(before) & set(after)):
            if "seconds" not in key:
                out += differences(before[key], after[key], f"{path}/{key}")
        return out
    if isinstance(before, list) and isinstance(after, list):
        if len(before) != len(after):
            return [f"{path} (lengths)"]
        out = []
        for i, (b, a) in enumerate(zip(before, after, strict=True)):
            out += differences(b, a, f"{path}[{i}]")
        return out
    return [] if before == after else [path]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("before", type=Path, help="a checkout of the tree before")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--keep", type=Path, help="keep the three reports in this folder")
    args = parser.parse_args()
    here = HERE.parent
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or Path(scratch)
        before = reproduce(args.before, BEFORE, folder / "before")
        after = reproduce(here, BEFORE, folder / "after", "--jobs", str(args.jobs))
        later = reproduce(here, LATER, folder / "later", "--jobs", str(args.jobs))
        old = json.loads((folder / "before" / "results.json").read_text())["experiments"]
        new = json.loads((folder / "after" / "results.json").read_text())["experiments"]
        later_results = json.loads((folder / "later" / "results.json").read_text())
    same = {name: not differences(old[name]["numbers"], new[name]["numbers"]) for name in BEFORE}
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "jobs": args.jobs,
        "seconds": {"before": before, "after": after, "later experiments": later},
        "after_over_before": after / before,
        "per_experiment": {
            "before": {n: old[n]["seconds"] for n in BEFORE},
            "after": {n: new[n]["seconds"] for n in BEFORE},
            "later": {n: later_results["experiments"][n]["seconds"] for n in LATER},
        },
        "same_numbers": same,
    }
    if printed_as_json(result, args.json):
        return
    print(f"triune reproduce {' '.join(BEFORE)}")
    print(f"  before ({args.before}): {before:7.1f} s")
    print(f"  after (--jobs {args.jobs}):  {after:7.1f} s   {after / before:.2f} of the time")
    print(f"  later experiments ({', '.join(LATER)}): {later:.1f} s")
    for name in BEFORE:
        print(
            f"  {name:<16} {old[name]['seconds']:7.1f} s -> {new[name]['seconds']:7.1f} s"
            f"   numbers {'the same' if same[name] else 'DIFFER'}"
        )


if __name__ == "__main__":
    main()
