"""The main job's wall time: the default ``triune reproduce`` of a tree before against this tree's.

Both run their default experiments with ``--jobs`` processes, one after the other, each
writing its report to a temporary folder. The experiments the tree before ran by default and
this tree runs only when named are then run here by name (timed apart). Every experiment of
the tree before is compared with this tree's, key by key, timings aside (``seconds`` and
``median_seconds`` anywhere, and the summary's words, whose tables quote them): a key only one
of them holds is a difference too.

Usage: ``python benchmarks/reproduce_time.py BEFORE_TREE [--quick] [--jobs 2] [--keep DIR]
[--json]`` (``--quick`` compares the quick runs).
(``git worktree add /tmp/before b652666`` makes the tree before). A quick run of each tree
first (``--warm``) compiles both trees' numba kernels into their caches, as a second run finds
them.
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

HERE = Path(__file__).resolve().parent.parent
RUN = "import sys; from triune.cli import main; sys.exit(main(sys.argv[1:]))"
TIMINGS = {"seconds", "median_seconds"}
"""Keys holding how long something took: they differ from run to run."""
PROSE = {"summary"}
"""Keys holding an experiment's words, which quote its timings."""


def reproduce(tree: Path, names: list[str], out: Path, *extra: str) -> tuple[float, Any]:
    """Seconds ``triune reproduce NAMES`` takes with the sources of ``tree``, and its results."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", RUN, "reproduce", *names, "-o", str(out), "--quiet", *extra],
        env=env,
        check=False,
        stdout=subprocess.DEVNULL,
    )
    seconds = time.perf_counter() - start
    return seconds, json.loads((out / "results.json").read_text(encoding="utf-8"))["experiments"]


def differences(before: Any, after: Any, path: str = "") -> list[str]:
    """Where two results differ, key by key, timings and words aside."""
    if isinstance(before, dict) and isinstance(after, dict):
        out: list[str] = []
        for key in sorted(set(before) | set(after)):
            if key in TIMINGS or key in PROSE:
                continue
            if key not in before or key not in after:
                out.append(f"{path}/{key} (only {'after' if key not in before else 'before'})")
            else:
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
    parser.add_argument("--warm", action="store_true", help="a quick run of each tree first")
    parser.add_argument(
        "--quick", action="store_true", help="compare the quick runs (--quick) of both trees"
    )
    parser.add_argument("--keep", type=Path, help="keep the reports in this folder")
    args = parser.parse_args()
    jobs = ("--jobs", str(args.jobs), *(("--quick",) if args.quick else ()))
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or Path(scratch)
        if args.warm:
            for name, tree in (("warm-before", args.before), ("warm-after", HERE)):
                reproduce(tree, [], folder / name, "--quick", "--jobs", str(args.jobs))
        before, old = reproduce(args.before, [], folder / "before", *jobs)
        after, new = reproduce(HERE, [], folder / "after", *jobs)
        moved = [name for name in old if name not in new]
        named, named_results = (
            reproduce(HERE, moved, folder / "named", *jobs) if moved else (0.0, {})
        )
    found = {**named_results, **new}
    same = {
        name: differences(old[name], found[name]) if name in found else ["not run here"]
        for name in old
    }
    result = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "jobs": args.jobs,
        "seconds": {"before": before, "after": after, "named here": named},
        "after_over_before": after / before,
        "run only when named here": moved,
        "per_experiment": {
            "before": {n: old[n]["seconds"] for n in old},
            "after": {n: found[n]["seconds"] for n in found},
        },
        "differences": same,
    }
    if printed_as_json(result, args.json):
        return
    quick = " --quick" if args.quick else ""
    print(f"triune reproduce{quick} --jobs {args.jobs}, the default experiments of each tree")
    print(f"  before ({args.before}): {before:7.1f} s")
    print(f"  after:  {after:7.1f} s   {after / before:.2f} of the time")
    if moved:
        print(f"  run only when named here ({', '.join(moved)}): {named:.1f} s")
    for name in sorted(set(old) | set(found)):
        was = f"{old[name]['seconds']:7.1f} s" if name in old else "      —  "
        now = f"{found[name]['seconds']:7.1f} s" if name in found else "   —"
        verdict = "the same" if not same.get(name) else f"DIFFER at {'; '.join(same[name][:3])}"
        print(f"  {name:<20} {was} -> {now}   numbers {verdict if name in old else 'new'}")


if __name__ == "__main__":
    main()
