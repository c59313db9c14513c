"""The glas-online experiment (quick configuration)."""

from __future__ import annotations

from pathlib import Path

from triune.experiments import REGISTRY, Context, Progress


def test_the_quick_run(tmp_path: Path) -> None:
    outcome = REGISTRY.get("glas-online").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    numbers = outcome.numbers
    assert numbers["figure_6_2"]["iterations"] == 8 and len(numbers["figure_6_2"]["runs"]) == 3
    assert numbers["standard_task"]["summary"]["GLAS"]["reached"] == 2
    assert numbers["standard_task"]["summary"]["Q-learning"]["reached"] == 0
    checks = {c.quantity.split(":")[0]: c for c in outcome.checks}
    assert checks["tabular Q-learning on the current stimulus (no memory)"].agrees
    assert [f.file for f in outcome.figures] == [
        "figures/glas-figure-6.2.png",
        "figures/glas-standard-task.png",
    ]
