"""The cognitive-cycle experiment."""

from __future__ import annotations

from pathlib import Path

from triune.experiments import REGISTRY, Context, Progress
from triune.experiments.cognitive_cycle import PERCEPTION_COALITION, run_seed


def test_it_is_registered() -> None:
    assert REGISTRY.get("cognitive-cycle").reproduces.startswith("Chapter 3")


def test_the_spotlight_goes_to_the_percept_exactly_when_it_is_more_salient() -> None:
    result = run_seed(seed=2, cycles=80)
    assert result["spotlight_consistent_cycles"] == 80
    for won, salience in zip(result["percept_in_spotlight"], result["salience"], strict=True):
        if salience != 0.2:
            assert won == (salience > 0.2)
    assert result["failures"] == 0 and PERCEPTION_COALITION == ("sensor", "perception")


def test_the_quick_run_reports_numbers_checks_and_a_figure(tmp_path: Path) -> None:
    outcome = REGISTRY.get("cognitive-cycle").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("cognitive-cycle")  # a verdict, and its summary finished prose
    assert outcome.numbers["seeds"] == [0, 1, 2] and outcome.numbers["cycles_per_seed"] == 100
    assert all(check.agrees for check in outcome.checks)
    (figure,) = outcome.figures
    assert (tmp_path / figure.file).stat().st_size > 10_000
