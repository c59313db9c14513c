"""The experiment registry, the report writer and the progress display."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from triune.errors import ExperimentError
from triune.experiments import (
    Check,
    Context,
    Experiment,
    ExperimentRegistry,
    Figure,
    Outcome,
    Progress,
    reproduce,
)

QUIET = Progress(enabled=False)


def good(context: Context) -> Outcome:
    path, relative = context.figure_path("good")
    path.write_bytes(b"\x89PNG fake")
    with context.progress.task("good", total=2) as task:
        task.advance(2)
    return Outcome(
        summary=f"Ran with seed {context.seed}.",
        numbers={"value": 1.5, "seed": context.seed, "quick": context.quick},
        figures=[Figure(relative, "A figure.", "Figure 5.8", "exact to 4 decimals")],
        checks=[Check("fitness at N=7", 43.25, 43.25, True, "to 1e-4")],
    )


def bad(context: Context) -> Outcome:
    raise RuntimeError("experiment exploded")


def registry() -> ExperimentRegistry:
    reg = ExperimentRegistry()
    reg.add(Experiment("good", "A good one", "Figure 5.8", good))
    reg.register("bad", title="A bad one", reproduces="Table 5.3")(bad)
    return reg


def test_names_are_unique_and_lookups_list_what_exists() -> None:
    reg = registry()
    assert reg.names() == ["good", "bad"] and len(reg) == 2
    with pytest.raises(ExperimentError, match="'good' is already registered"):
        reg.add(Experiment("good", "again", "x", good))
    with pytest.raises(ExperimentError, match="no experiment called 'nope'; registered: good, bad"):
        reg.select(["good", "nope"])
    with pytest.raises(ExperimentError, match="non-empty word"):
        reg.add(Experiment(" ", "blank", "x", good))
    assert [e.name for e in reg.select(["bad", "good", "bad"])] == ["bad", "good"]


def test_the_report_holds_figures_numbers_checks_and_failures(tmp_path: Path) -> None:
    target = tmp_path / "out"
    report = reproduce([], target, seed=9, quick=True, progress=QUIET, registry=registry())
    assert [e.experiment.name for e in report.failed] == ["bad"]
    results = json.loads((target / "results.json").read_text())
    assert results["triune"] and results["seed"] == 9 and results["quick"] is True
    assert results["experiments"]["good"]["numbers"] == {"value": 1.5, "seed": 9, "quick": True}
    assert results["experiments"]["good"]["checks"][0]["thesis"] == 43.25
    assert results["experiments"]["bad"]["status"] == "failed"
    assert "experiment exploded" in results["experiments"]["bad"]["error"]
    text = (target / "report.md").read_text()
    assert "![A figure.](figures/good.png)" in text
    assert "Reproduces Figure 5.8. exact to 4 decimals" in text
    assert "| fitness at N=7 | 43.25 | 43.25 | yes | to 1e-4 |" in text
    assert "**This experiment failed:**" in text and "RuntimeError: experiment exploded" in text
    assert (target / "figures" / "good.png").read_bytes() == b"\x89PNG fake"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no scratch folder left


def test_a_previous_report_is_replaced_whole(tmp_path: Path) -> None:
    target = tmp_path / "out"
    reproduce([], target, progress=QUIET, registry=registry())
    (target / "figures" / "stale.png").write_bytes(b"old")
    reproduce(["good"], target, progress=QUIET, registry=registry())
    assert sorted(p.name for p in (target / "figures").iterdir()) == ["good.png"]
    assert list(json.loads((target / "results.json").read_text())["experiments"]) == ["good"]


def test_a_folder_that_is_not_a_report_is_never_replaced(tmp_path: Path) -> None:
    target = tmp_path / "thesis"
    target.mkdir()
    (target / "notes.txt").write_text("precious")
    with pytest.raises(
        ExperimentError, match=r"refusing to replace .*thesis.*choose another --output"
    ):
        reproduce([], target, progress=QUIET, registry=registry())
    assert (target / "notes.txt").read_text() == "precious"
    file_target = tmp_path / "file"
    file_target.write_text("x")
    with pytest.raises(ExperimentError, match="it is a file"):
        reproduce([], file_target, progress=QUIET, registry=registry())


def test_an_interrupted_run_leaves_the_previous_report_intact(tmp_path: Path) -> None:
    target = tmp_path / "out"
    reproduce(["good"], target, progress=QUIET, registry=registry())
    before = (target / "results.json").read_text()

    def interrupted(context: Context) -> Outcome:
        raise KeyboardInterrupt

    reg = registry()
    reg.add(Experiment("interrupted", "stops", "x", interrupted))
    with pytest.raises(KeyboardInterrupt):
        reproduce(["good", "interrupted"], target, progress=QUIET, registry=reg)
    assert (target / "results.json").read_text() == before
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_an_empty_registry_writes_a_report_saying_so(tmp_path: Path) -> None:
    reproduce([], tmp_path / "out", progress=QUIET, registry=ExperimentRegistry())
    assert "No experiment is registered yet." in (tmp_path / "out" / "report.md").read_text()


def test_progress_on_a_log_writes_start_and_end_lines_only() -> None:
    stream = io.StringIO()
    progress = Progress(stream, interactive=False)
    with progress.task("learning", total=100) as task:
        for _ in range(100):
            task.advance()
    lines = stream.getvalue().splitlines()
    assert lines[0] == "learning ..." and lines[1].startswith("learning done in ")
    assert len(lines) == 2


def test_progress_on_a_terminal_redraws_a_bar_in_place() -> None:
    stream = io.StringIO()
    task = Progress(stream, interactive=True).task("sweep", total=4)
    task.advance(4)
    task.close()
    task.close()
    text = stream.getvalue()
    assert text.startswith("\r") and text.endswith("\n") and text.count("\n") == 1
    assert "[" + "#" * 24 + "] 100% 4/4" in text


def test_disabled_progress_is_silent() -> None:
    stream = io.StringIO()
    progress = Progress(stream, enabled=False)
    progress.write("hello")
    progress.task("x", total=1).close()
    assert stream.getvalue() == ""
