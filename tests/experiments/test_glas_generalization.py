"""The experiments glas-strong and glas-tasks (quick configurations)."""

from __future__ import annotations

from pathlib import Path

import pytest

from triune.experiments import REGISTRY, Context, Progress


def _quick(name: str, tmp_path: Path) -> object:
    outcome = REGISTRY.get(name).run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate(name)  # a verdict, and its summary finished prose
    return outcome


def test_glas_strong_runs_to_a_streak_of_1000(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    outcome = _quick("glas-strong", tmp_path)
    summary = outcome.numbers["summary"]  # type: ignore[attr-defined]
    # seed 0 of the standard task: the baselines' own test finds GLAS' streak ends at 250,
    # and at 189 with the resetting walk
    assert summary["GLAS"]["loops"] == [250] and summary["GLAS"]["reached"] == 1
    assert summary["GLAS, resetting walk"]["loops"] == [189]
    checks = {c.quantity: c for c in outcome.checks}  # type: ignore[attr-defined]
    for name in ("GLAS, published walk", "GLAS, resetting walk"):
        assert checks[f"{name}: median outer loops to the strong criterion"].agrees
        her = checks[
            f"{name} against HER, the fastest in the archibrain files (median outer loops)"
        ]
        assert her.reference == 598 and her.agrees


@pytest.mark.over_budget(
    reason="the quick configuration's 34 learning runs (six tasks and four popgym games, each "
    "with GLAS, the resetting walk and an LSTM) are the only run of the glas-tasks report"
)
def test_glas_tasks_runs_only_when_named_and_reports_every_task(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    assert "glas-tasks" not in [e.name for e in REGISTRY.select()]
    assert REGISTRY.select(["glas-tasks"])[0].named_only
    outcome = _quick("glas-tasks", tmp_path)
    tasks = outcome.numbers["tasks"]  # type: ignore[attr-defined]
    assert list(tasks) == [
        "1-2-AX, 1 inner loop",
        "1-2-AX, 1-2 inner loops",
        "1-2-AX, 1-4 inner loops (standard)",
        "1-2-AX, 1-8 inner loops",
        "AX-CPT",
        "1-2-3-AX",
    ]
    # the standard variant draws the standard task's stream: GLAS meets the criterion at
    # 150 outer loops from seed 0, as in glas-online
    assert tasks["1-2-AX, 1-4 inner loops (standard)"]["GLAS"]["loops"] == [150]
    # and at 75 with the resetting walk, as the baselines' own test finds
    assert tasks["1-2-AX, 1-4 inner loops (standard)"]["GLAS, resetting walk"]["loops"] == [75]
    assert all(row["GLAS"]["nodes"][0] >= 2 for row in tasks.values())
    assert all(set(row) == {"GLAS", "GLAS, resetting walk", "LSTM"} for row in tasks.values())
    popgym = outcome.numbers["popgym"]  # type: ignore[attr-defined]
    assert popgym["episodes"] == 10 and popgym["seeds"] == [0]
    assert list(popgym["tasks"]) == ["RepeatPrevious", "RepeatFirst", "CountRecall", "Autoencode"]
    for row in popgym["tasks"].values():
        assert set(row) == {"GLAS", "GLAS, resetting walk", "LSTM (reward)", "random"}
        assert all(-1.0 <= r["median_score"] <= 1.0 for r in row.values())


def test_the_list_says_which_run_only_when_named(capsys: pytest.CaptureFixture[str]) -> None:
    from triune.cli import main

    assert main(["reproduce", "--list"]) == 0
    lines = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()}
    assert lines["glas-tasks"].endswith("(runs only when named)")
    assert "runs only when named" not in lines["glas-online"]
