"""The glas-batch experiment (quick configuration)."""

from __future__ import annotations

import shutil
from pathlib import Path

from triune.experiments import REGISTRY, Context, Progress


def test_the_quick_run_reproduces_figure_5_9s_numbers(tmp_path: Path) -> None:
    outcome = REGISTRY.get("glas-batch").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    checks = {c.quantity: c for c in outcome.checks}
    for n in (6, 7, 8):
        assert checks[f"best fitness, N = {n} (published profile)"].agrees
    assert checks["best N (published profile)"].agrees
    assert checks["default learner reaches the exhaustive optimum, N = 2..5 (published)"].agrees
    assert checks["default learner reaches the exhaustive optimum, N = 2..5 (thesis)"].agrees
    sweep = outcome.numbers["sweeps"]["default/published"]
    assert [r["nodes"] for r in sweep] == list(range(2, 10))
    files = [f.file for f in outcome.figures]
    assert files[0] == "figures/glas-figure-5.8.png"
    if shutil.which("dot"):
        assert files[1:] == [f"figures/glas-figure-5.9-n{n}.svg" for n in (6, 7, 8)]
