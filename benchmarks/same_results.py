"""Whether two reproduction runs give the same numbers, key by key, timings aside.

    python benchmarks/same_results.py OLD/results.json NEW/results.json

Compares every experiment the two files share (and names those only one holds): each key
and value, to the bit, except the times the runs took (``seconds`` and ``median_seconds``
anywhere, and the words of a summary, whose tables quote them). Prints one line per
experiment and exits 1 when any differs.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

TIMINGS = {"seconds", "median_seconds"}
"""Keys holding how long something took: they differ from run to run."""
PROSE = {"summary"}
"""Keys holding an experiment's words (which quote its timings)."""


def differences(old: Any, new: Any, path: str = "") -> list[str]:
    """Where ``old`` and ``new`` differ, timings aside (at most a few paths each)."""
    if isinstance(old, dict) and isinstance(new, dict):
        out: list[str] = []
        for key in sorted(set(old) | set(new)):
            if key in TIMINGS or key in PROSE:
                continue
            if key not in old or key not in new:
                out.append(f"{path}/{key}: only in {'new' if key not in old else 'old'}")
            else:
                out += differences(old[key], new[key], f"{path}/{key}")
        return out
    if isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            return [f"{path}: {len(old)} items against {len(new)}"]
        return [
            d
            for i, (a, b) in enumerate(zip(old, new, strict=True))
            for d in differences(a, b, f"{path}[{i}]")
        ]
    return [] if old == new else [f"{path}: {old!r} against {new!r}"]


def main(old_file: str, new_file: str) -> int:
    old = json.loads(Path(old_file).read_text(encoding="utf-8"))["experiments"]
    new = json.loads(Path(new_file).read_text(encoding="utf-8"))["experiments"]
    differ = False
    for name in sorted(set(old) | set(new)):
        if name not in new or name not in old:
            print(f"{name}: only in {'the old run' if name in old else 'the new run'}")
            continue
        found = differences(old[name], new[name])
        differ = differ or bool(found)
        print(f"{name}: " + ("the same" if not found else f"differs at {'; '.join(found[:5])}"))
    return 1 if differ else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
