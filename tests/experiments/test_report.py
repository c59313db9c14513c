"""The experiment registry, the report writer and the progress display."""

from __future__ import annotations

import io
import json
import re
import threading
from pathlib import Path
from typing import Any

import numpy as np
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
from triune.experiments._prose import prose_problems, unsourced_numbers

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
        checks=[
            Check("fitness at N=7", 43.25, 43.25, True, "to 1e-4"),
            Check("best N", 7, 6, False, "the formulas peak elsewhere"),
            Check("accuracy", None, 0.99, None, reference_source="ours",
                  not_comparable="the thesis gives none"),
        ],
    )  # fmt: skip


def agreeing(context: Context) -> Outcome:
    return Outcome("All good.", {}, checks=[Check("goal", "met", "met", True, "", "ours")])


def unjudged(context: Context) -> Outcome:
    return Outcome(
        "Nothing judged.",
        {},
        checks=[Check("x", 1, 2, None, not_comparable="no reference")],
    )


def bad(context: Context) -> Outcome:
    raise RuntimeError("experiment exploded")


def registry() -> ExperimentRegistry:
    reg = ExperimentRegistry()
    reg.add(Experiment("good", "A good one", "Figure 5.8", good))
    reg.register("bad", title="A bad one", reproduces="Table 5.3")(bad)
    reg.add(Experiment("agreeing", "An agreeing one", "Table 5.1", agreeing))
    return reg


def test_names_are_unique_and_lookups_list_what_exists() -> None:
    reg = registry()
    assert reg.names() == ["good", "bad", "agreeing"] and len(reg) == 3
    with pytest.raises(ExperimentError, match="'good' is already registered"):
        reg.add(Experiment("good", "again", "x", good))
    with pytest.raises(
        ExperimentError, match="no experiment called 'nope'; registered: good, bad, agreeing"
    ):
        reg.select(["good", "nope"])
    with pytest.raises(ExperimentError, match="non-empty word"):
        reg.add(Experiment(" ", "blank", "x", good))
    assert [e.name for e in reg.select(["bad", "good", "bad"])] == ["bad", "good"]


def test_the_report_holds_figures_numbers_checks_and_failures(tmp_path: Path) -> None:
    target = tmp_path / "out"
    report = reproduce([], target, seed=9, quick=True, progress=QUIET, registry=registry())
    assert [e.experiment.name for e in report.failed] == ["bad"]
    assert [e.status for e in report.entries] == ["differs", "failed", "agrees"]
    results = json.loads((target / "results.json").read_text())
    assert results["triune"] and results["seed"] == 9 and results["quick"] is True
    good_results = results["experiments"]["good"]
    assert good_results["numbers"] == {"value": 1.5, "seed": 9, "quick": True}
    assert good_results["checks"][0]["reference"] == 43.25
    assert good_results["checks"][0]["reference_source"] == "thesis"
    assert good_results["checks"][2]["not_comparable"] == "the thesis gives none"
    assert (good_results["status"], good_results["differing"]) == ("differs", ["best N"])
    assert results["experiments"]["agreeing"]["status"] == "agrees"
    assert results["experiments"]["bad"]["status"] == "failed"
    assert "experiment exploded" in results["experiments"]["bad"]["error"]
    text = (target / "report.md").read_text()
    assert "![A figure.](figures/good.png)" in text
    assert "Reproduces Figure 5.8. exact to 4 decimals" in text
    assert "| fitness at N=7 | 43.25 | thesis | 43.25 | agrees | to 1e-4 |" in text
    assert "| best N | 7 | thesis | 6 | **differs** | the formulas peak elsewhere |" in text
    assert "| accuracy | none given | ours | 0.99 | not comparable: the thesis gives none |" in text
    assert "| [good](#good) | Figure 5.8 | **differs (1 of 2 checks)** |" in text
    assert "| [agreeing](#agreeing) | Table 5.1 | agrees |" in text
    assert "**Status: differs.** These checks do not agree:\n\n- best N\n" in text
    assert "—" not in text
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


def test_the_header_names_the_studies_that_run_only_when_named(tmp_path: Path) -> None:
    reg = ExperimentRegistry()
    reg.add(Experiment("agreeing", "An agreeing one", "Table 5.1", agreeing))
    reg.add(Experiment("long", "A long study", "the literature", agreeing, named_only=True))
    reproduce([], tmp_path / "all", progress=QUIET, registry=reg)
    text = (tmp_path / "all" / "report.md").read_text()
    assert "run only when named (`triune reproduce NAME`): `long` (A long study)." in text
    assert "## A long study" not in text
    reproduce(["long"], tmp_path / "named", progress=QUIET, registry=reg)
    text = (tmp_path / "named" / "report.md").read_text()
    assert "## A long study (`long`)" in text and "run only when named" not in text


def test_an_experiment_that_checks_nothing_is_failed(tmp_path: Path) -> None:
    reg = ExperimentRegistry()
    reg.add(Experiment("unjudged", "Judges nothing", "x", unjudged))
    report = reproduce([], tmp_path / "out", progress=QUIET, registry=reg)
    assert report.entries[0].status == "failed"
    assert "returned no check with a verdict" in (report.entries[0].error or "")


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"agrees": None}, "needs not_comparable, a one-line reason"),
        ({"agrees": None, "not_comparable": "two\nlines"}, "one-line reason"),
        ({"agrees": True, "not_comparable": "why"}, "only for a check without a verdict"),
        ({"agrees": "yes"}, "agrees must be true, false or None, got 'yes'"),
        ({"agrees": True, "reference_source": "issue"}, "must be one of thesis, literature"),
    ],
)
def test_a_check_states_its_verdict_or_why_it_has_none(
    kwargs: dict[str, Any], message: str
) -> None:
    with pytest.raises(ExperimentError, match=message):
        Check("q", 1, 1, **kwargs)


def test_numpy_verdicts_become_plain_booleans() -> None:
    check = Check("q", 1, 1, np.bool_(True))  # type: ignore[arg-type]
    assert check.agrees is True and check.verdict == "agrees"


def test_the_runner_prints_each_experiment_s_status_and_time_once(tmp_path: Path) -> None:
    stream = io.StringIO()
    report = reproduce(
        ["good", "agreeing"],
        tmp_path / "out",
        progress=Progress(stream, interactive=False, heartbeat=0),
        registry=registry(),
    )
    lines = stream.getvalue().splitlines()
    good, agreeing = report.entries
    assert f"good: differs (1 of 2 checks) in {good.seconds:.1f} s" in lines
    assert f"agreeing: agrees in {agreeing.seconds:.1f} s" in lines
    text = (tmp_path / "out" / "report.md").read_text()
    assert f"| {good.seconds:.1f} s |" in text


def test_progress_on_a_log_writes_start_and_end_lines() -> None:
    stream = io.StringIO()
    progress = Progress(stream, interactive=False, heartbeat=0)
    with progress.task("learning", total=100) as task:
        for _ in range(100):
            task.advance()
    lines = stream.getvalue().splitlines()
    assert lines[0] == "learning ..."
    assert lines[1].startswith("learning: 100/100 (100%) done in ")
    assert len(lines) == 2


def test_progress_on_a_log_beats_while_a_long_unit_of_work_runs() -> None:
    stream = io.StringIO()
    progress = Progress(stream, interactive=False, heartbeat=0.01)
    with progress.task("learning", total=3) as task:
        task.advance()
        # one long unit of work: the heartbeat thread writes while nothing advances
        for _ in range(1000):
            if "learning: 1/3 (33%) after" in stream.getvalue():
                break
            threading.Event().wait(0.01)
    lines = stream.getvalue().splitlines()
    assert lines[0] == "learning ..."
    assert any(line.startswith("learning: 1/3 (33%) after ") for line in lines[1:-1])
    assert lines[-1].startswith("learning: 1/3 (33%) done in ")
    assert not [t for t in threading.enumerate() if t.name == "triune:progress:learning"]


def test_progress_on_a_terminal_redraws_a_bar_in_place() -> None:
    stream = io.StringIO()
    task = Progress(stream, interactive=True).task("sweep", total=4)
    task.advance(4)
    task.close()
    task.close()
    text = stream.getvalue()
    assert text.startswith("\r") and text.endswith("\n") and text.count("\n") == 1
    assert "[" + "#" * 24 + "] 100% 4/4" in text


def test_progress_on_a_terminal_moves_while_a_long_unit_of_work_runs() -> None:
    stream = io.StringIO()
    with Progress(stream, interactive=True, tick=0.01).task("sweep", total=2) as task:
        task.advance()
        # one long unit of work: the clock redraws the bar while its elapsed time moves
        for _ in range(1000):
            seconds = {d.split()[-2] for d in stream.getvalue().split("\r") if "1/2" in d}
            if len(seconds) >= 3:
                break
            threading.Event().wait(0.01)
    assert len(seconds) >= 3
    assert not [t for t in threading.enumerate() if t.name == "triune:progress:sweep"]


def test_a_map_names_the_unit_under_way(tmp_path: Path) -> None:
    stream = io.StringIO()
    progress = Progress(stream, interactive=True, tick=3600)
    context = Context(seed=0, quick=True, directory=tmp_path, progress=progress)
    items = [("LSTM (supervised)", 0), ("GLAS", 1), ("GLAS", 2)]
    named: list[str | None] = []

    def run(item: tuple[str, int]) -> int:
        named.append(task.unit)  # made here, in order: the line names this very run
        return item[1]

    with progress.task("runs", total=3) as task:
        assert context.map(run, items, task) == [0, 1, 2]
    assert named == ["LSTM (supervised), 0", "GLAS, 1", "GLAS, 2"] and task.unit is None
    assert "3/3" in stream.getvalue() and "runs" in stream.getvalue()
    log = io.StringIO()
    with Progress(log, interactive=False, heartbeat=0.01).task("runs", total=1) as beating:
        beating.under_way("GLAS, 7")
        for _ in range(1000):
            if ", at GLAS, 7" in log.getvalue():
                break
            threading.Event().wait(0.01)
    assert "runs: 0/1 (0%) after 0 s, at GLAS, 7" in log.getvalue()


def test_a_bar_fits_its_terminal_row_and_covers_the_row_before() -> None:
    stream = io.StringIO()
    progress = Progress(stream, interactive=True, tick=0.01, columns=60)
    label = "Figure 6.2 (20 agents) and the standard task (3 learners × 20 seeds)"
    with progress.task(label, total=80) as task:
        task.advance()
        task.under_way("LSTM (supervised), 3")
        for _ in range(1000):  # the clock redraws the row with the run under way
            if " s  LSTM (supervised), 3" in stream.getvalue():
                break
            threading.Event().wait(0.01)
    rows = stream.getvalue().rstrip("\n").split("\r")[1:]
    assert len(rows) >= 3 and all(len(row) == 59 for row in rows)  # padded over the last
    assert any("1/80" in row and row.endswith(" s  LSTM (supervised), 3") for row in rows)
    assert rows[-1].startswith("Figure 6.2 (") and "LSTM" not in rows[-1]  # none at the end


def test_disabled_progress_is_silent() -> None:
    stream = io.StringIO()
    progress = Progress(stream, enabled=False)
    progress.write("hello")
    progress.task("x", total=1).close()
    assert stream.getvalue() == ""


def seeded_draw(seed: int) -> tuple[int, float]:
    """A seeded run, as an experiment spreads them (module level: picklable)."""
    import os

    return os.getpid(), float(np.random.default_rng(seed).random())


def spreading(context: Context) -> Outcome:
    with context.progress.task("runs", total=6) as task:
        runs = context.map(seeded_draw, list(range(6)), task.advance)
    return Outcome(
        "Spread.",
        {"draws": [r[1] for r in runs], "pids": sorted({r[0] for r in runs})},
        checks=[Check("ran", 6, len(runs), len(runs) == 6, "", "ours")],
    )


def test_jobs_spread_the_runs_over_processes_and_change_no_number(tmp_path: Path) -> None:
    reg = ExperimentRegistry()
    reg.add(Experiment("spreading", "Spreads its seeds", "ours", spreading))
    numbers = []
    for jobs in (1, 2):
        reproduce([], tmp_path / f"r{jobs}", progress=QUIET, registry=reg, jobs=jobs)
        results = json.loads((tmp_path / f"r{jobs}" / "results.json").read_text())
        numbers.append(results["experiments"]["spreading"]["numbers"])
    assert numbers[0]["draws"] == numbers[1]["draws"]
    assert numbers[0]["draws"][0] == float(np.random.default_rng(0).random())
    import os

    here = os.getpid()
    assert numbers[0]["pids"] == [here]  # one job: every run here
    assert here not in numbers[1]["pids"] and len(numbers[1]["pids"]) <= 2  # in the workers
    with pytest.raises(ExperimentError, match="jobs must be a whole number >= 1, got 0"):
        reproduce([], tmp_path / "r0", progress=QUIET, registry=reg, jobs=0)


def test_a_dask_cluster_makes_the_runs_and_changes_no_number(tmp_path: Path) -> None:
    pytest.importorskip("distributed")
    import os

    reg = ExperimentRegistry()
    reg.add(Experiment("spreading", "Spreads its seeds", "ours", spreading))
    reproduce([], tmp_path / "serial", progress=QUIET, registry=reg)
    reproduce([], tmp_path / "dask", progress=QUIET, registry=reg, dask="local:2")
    serial, spread_out = (
        json.loads((tmp_path / name / "results.json").read_text())["experiments"]["spreading"]
        for name in ("serial", "dask")
    )
    assert spread_out["numbers"]["draws"] == serial["numbers"]["draws"]
    assert os.getpid() not in spread_out["numbers"]["pids"]
    with pytest.raises(ExperimentError, match="jobs and dask exclude each other"):
        reproduce([], tmp_path / "both", progress=QUIET, registry=reg, jobs=2, dask="local:2")
    assert not (tmp_path / "both").exists()


def test_a_summary_with_a_placeholder_left_or_a_doubled_word_is_refused() -> None:
    check = Check("x", 1.0, 1.0, True, "equal")
    unformatted = Outcome("At γ = {GAMMAS[0]:g} it is hungry.", {}, checks=[check])
    with pytest.raises(ExperimentError, match=r"unformatted placeholder \{GAMMAS\[0\]:g\}"):
        unformatted.validate("x")
    doubled = Outcome("its salience exceeded the the urge", {}, checks=[check])
    with pytest.raises(ExperimentError, match="a doubled word 'the the'"):
        doubled.validate("x")
    fine = Outcome('Written `{"served": 1}`; the tree is `L L R`, and a table | L | L |.', {})
    assert prose_problems(fine.summary) == []


def test_a_number_in_prose_that_the_results_do_not_hold_is_refused() -> None:
    check = Check("meals", 4.0, 3.9, True, "within 0.2")
    numbers = {"rows": [{"share": 0.153, "steps": 21}], "limit": 300, "seeds": [1, 2, 3]}
    good = "In 3 seeds it was hungry 15.3% of the time and done by step 21 (limit 300, 3.9 meals)."
    Outcome(good, numbers, checks=[check]).validate("x")
    stale = Outcome("It was hungry 16.0% of the time.", numbers, checks=[check])
    with pytest.raises(ExperimentError, match=r"says 16\.0%, which no number"):
        stale.validate("x")
    # cited figures, tables, sections and years are not results; code spans are not prose
    cited = "Figures 4.7 and 4.8, Table 5.1 and section 6.3 (Maes 1989); `N = 7`."
    assert unsourced_numbers(cited, [{}]) == []
    assert unsourced_numbers("0.2 and 0.12", [{"a": 0.1234}]) == ["0.2"]  # 0.12 ← 0.1234


@pytest.mark.over_budget(reason="runs the quick configuration of every default experiment, ~20 s")
def test_the_whole_quick_report_is_finished_prose_whose_numbers_are_its_results(
    tmp_path: Path,
) -> None:
    """Every experiment that runs by default, rendered into one report: no placeholder left
    unformatted, no word doubled, and no number in its prose that results.json does not hold
    (run dates, versions and wall times aside: the report's header and the time each took)."""
    target = tmp_path / "report"
    reproduce([], target, seed=0, quick=True, progress=QUIET)
    text = (target / "report.md").read_text()
    results = json.loads((target / "results.json").read_text())
    assert prose_problems(text) == []
    body = text.split("\n## ", 1)[1]  # past the header (date, versions, the command)
    body = re.sub(r"\(\d+(?:\.\d+)? s\)|took [\d.]+ s|[\d.]+ s\b", " ", body)
    assert unsourced_numbers(body, [results]) == []
    assert all(e["status"] != "failed" for e in results["experiments"].values())
