"""The glas-online experiment (quick configuration)."""

from __future__ import annotations

from pathlib import Path

import pytest

from triune.experiments import REGISTRY, Context, Progress
from triune.experiments._glas_online_report import CHAPTER_5_TREE, holds_rare_contexts
from triune.experiments.glas_online import positive_share
from triune.glas import SolutionTree


@pytest.mark.over_budget(
    reason="the quick configuration's nine learning runs (3 agents of Figure 6.2, 3 learners × 2 "
    "seeds) are the only run of the glas-online report: 6 s here, 8.3 s in a loaded CI run"
)
def test_the_quick_run(tmp_path: Path) -> None:
    outcome = REGISTRY.get("glas-online").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("glas-online")  # a verdict, and its summary finished prose
    numbers = outcome.numbers
    assert numbers["figure_6_2"]["iterations"] == 8 and len(numbers["figure_6_2"]["runs"]) == 3
    assert numbers["standard_task"]["summary"]["GLAS"]["reached"] == 2
    assert numbers["standard_task"]["summary"]["Q-learning"]["reached"] == 0
    checks = {c.quantity.split(":")[0]: c for c in outcome.checks}
    assert checks["tabular Q-learning on the current stimulus (no memory)"].agrees
    assert checks["targets the final trees answer right (median)"].agrees
    assert outcome.status == "differs"
    # F_i can never exceed P_i, the share of positive reward among the events so far.
    figure = numbers["figure_6_2"]
    for run in figure["runs"]:
        assert all(
            f < p for f, p in zip(run["normalized_fitness"], run["positive_share"], strict=True)
        )
    assert figure["targets_right_from_iteration"] == 7
    assert [f.file for f in outcome.figures] == [
        "figures/glas-figure-6.2.png",
        "figures/glas-standard-task.png",
    ]


def test_positive_share_by_hand() -> None:
    events = [(1, 1, 1.0), (4, 2, -1.0), (5, 2, 10.0), (6, 1, -10.0)]
    assert positive_share(events, 2) == 0.5  # 1 of |1| + |−1|
    assert positive_share(events, 4) == 11 / 22
    assert positive_share([], 0) == 0.0


def test_rare_contexts_are_found() -> None:
    assert not holds_rare_contexts(CHAPTER_5_TREE)
    # root, 1, A under 1, Y under A
    assert holds_rare_contexts(SolutionTree([0, 1, 2, 3], [0, 1, 3, 6], [0, 1, 1, 1]))
