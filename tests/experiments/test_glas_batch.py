"""The glas-batch experiment (quick configuration)."""

from __future__ import annotations

import shutil
from pathlib import Path

from triune.experiments import REGISTRY, Context, Progress


def test_the_quick_run_reproduces_figure_5_9s_numbers(tmp_path: Path) -> None:
    outcome = REGISTRY.get("glas-batch").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("glas-batch")  # a verdict, and its summary finished prose
    checks = {c.quantity: c for c in outcome.checks}
    for n in (6, 7, 8):
        assert checks[f"best fitness, N = {n} (published profile)"].agrees
    assert checks["best N (published profile)"].agrees
    assert checks["default learner reaches the exhaustive optimum, N = 2..5 (published)"].agrees
    assert checks["default learner reaches the exhaustive optimum, N = 2..5 (thesis)"].agrees
    table_5_1 = checks["actions of the best N = 7 tree on Table 5.1's stimuli 1 B A X 2 Y B Y"]
    assert table_5_1.agrees and table_5_1.ours == "L L L R L L L R"
    assert checks["best fitness, N = 7 with one start node (Figure 5.9c)"].agrees is None
    # Expression 5.2 as written peaks at N = 6, and one seeded run of the thesis' GA falls
    # short: the experiment says it differs, and which checks.
    assert [c.quantity for c in outcome.differing] == [
        "best N (thesis profile: Expressions 5.1 and 5.2 as written)",
        "the thesis' GA settings, one run (published profile), N = 6, 7, 8",
    ]
    sweep = outcome.numbers["sweeps"]["default/published"]
    assert [r["nodes"] for r in sweep] == list(range(2, 10))
    files = [f.file for f in outcome.figures]
    assert files[0] == "figures/glas-figure-5.8.png"
    if shutil.which("dot"):
        assert files[1:] == [f"figures/glas-figure-5.9-n{n}.svg" for n in (6, 7, 8)]
