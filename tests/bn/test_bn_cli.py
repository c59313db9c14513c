"""triune bn run, render, explain and plot."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from triune.cli import main
from triune.trace import TraceReader

EXAMPLE = str(Path(__file__).resolve().parents[2] / "examples" / "networks" / "explorer.yaml")


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_run_json_is_the_documented_contract(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "bn", "run", EXAMPLE, "--steps", "12", "--json")
    lines = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and [line["step"] for line in lines] == list(range(12))
    assert set(lines[0]) == {
        "step",
        "activation",
        "theta",
        "selected",
        "selected_activation",
        "state",
    }
    assert lines[0]["activation"] == {
        "EXPLORE": pytest.approx(0.105),
        "FORAGE": 0.0,
        "EAT": pytest.approx(0.01),
    }
    assert lines[0]["theta"] == pytest.approx(0.27) and lines[0]["selected"] is None
    winner = next(line for line in lines if line["selected"])
    assert winner["activation"][winner["selected"]] == 0.0 and winner["selected_activation"] > 0
    assert winner["theta"] == 0.3
    assert lines[5]["state"] == ["foundFood", "not_hungry"]  # the timeline's step-5 event


def test_run_prints_a_table(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "bn", "run", EXAMPLE, "--steps", "3")
    lines = out.splitlines()
    assert code == 0 and lines[0].split() == [
        "step",
        "θ",
        "after",
        "selected",
        "(activation)",
        "EXPLORE",
        "FORAGE",
        "EAT",
    ]
    assert lines[1].split() == ["0", "0.2700", "-", "0.1050", "0.0000", "0.0100"]
    assert "EXPLORE (0.2674)" in lines[3]


def test_explain(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "bn", "explain", EXAMPLE, "--step", "10", "--behavior", "EAT")
    assert (
        code == 0 and out.startswith("EAT at step 10") and "selected: the highest executable" in out
    )
    code, out, _ = run(
        capsys, "bn", "explain", EXAMPLE, "--step", "1", "--behavior", "FORAGE", "--json"
    )
    data = json.loads(out)
    assert data["missing_preconditions"] == ["hungry"] and data["executable"] is False


def test_errors_are_reported_with_status_2(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, _, err = run(capsys, "bn", "explain", EXAMPLE, "--step", "1", "--behavior", "SLEEP")
    assert code == 2 and "there is no behavior 'SLEEP'; behaviors: EXPLORE, FORAGE, EAT" in err
    bad = tmp_path / "bad.json"
    bad.write_text('{"behaviors": [{"name": "A", "add": "x"}]}')
    code, _, err = run(capsys, "bn", "run", str(bad))
    assert code == 2 and f"{bad}: behaviors[0] (A): field 'add'" in err
    assert run(capsys, "bn")[0] == 2


def test_render_prints_dot_or_writes_a_file(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    code, out, _ = run(capsys, "bn", "render", EXAMPLE)
    assert code == 0 and out.startswith("digraph behavior_network")
    monkeypatch.setattr("triune._graphviz.shutil.which", lambda _name: None)
    code, _, err = run(capsys, "bn", "render", EXAMPLE, "-o", str(tmp_path / "net.png"))
    assert code == 0 and "wrote the DOT text" in err and (tmp_path / "net.dot").exists()


def test_plot(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    target = tmp_path / "plot.png"
    code, out, _ = run(
        capsys, "bn", "plot", EXAMPLE, "--steps", "20", "-o", str(target), "--behaviors", "EAT"
    )
    assert code == 0 and target.stat().st_size > 5000 and "wrote" in out


def test_run_can_record_every_step_with_its_terms(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    trace = tmp_path / "run.sqlite"
    code, out, _ = run(
        capsys, "bn", "run", EXAMPLE, "--steps", "12", "--json", "--record", str(trace)
    )
    printed = [json.loads(line) for line in out.splitlines()]
    with TraceReader(trace) as reader:
        steps = reader.events(kind="network_stepped")
        assert code == 0 and [e.step for e in steps] == list(range(12))
        for line, event in zip(printed, steps, strict=True):
            assert {k: event.data[k] for k in line} == line  # what --json prints, and more
        assert set(steps[0].data["terms"]) >= {"previous", "state", "goals", "take", "scaled"}
        selected = [line["step"] for line in printed if line["selected"] == "EAT"]
        assert reader.selections("EAT") == selected
    text = tmp_path / "notes.txt"
    text.write_text("keep me\n")
    code, _, err = run(capsys, "bn", "run", EXAMPLE, "--record", str(text))
    assert code == 2 and "not a triune trace store" in err and text.read_text() == "keep me\n"


KITCHEN = str(Path(EXAMPLE).with_name("kitchen.yaml"))


def test_explain_with_simulate_explains_the_step_bn_run_simulate_printed(
    capsys: pytest.CaptureFixture[str],
) -> None:
    _, out, _ = run(capsys, "bn", "run", KITCHEN, "--simulate", "--seed", "3", "--json")
    simulated = [json.loads(line) for line in out.splitlines()]
    _, out, _ = run(capsys, "bn", "run", KITCHEN, "--json")
    open_loop = [json.loads(line) for line in out.splitlines()]
    explain = ["bn", "explain", KITCHEN, "--step", "5", "--behavior", "SERVE", "--json"]
    code, out, _ = run(capsys, *explain, "--simulate", "--seed", "3")
    explained = json.loads(out)
    assert code == 0 and explained["final"] == simulated[5]["activation"]["SERVE"]
    assert simulated[5]["activation"]["SERVE"] != open_loop[5]["activation"]["SERVE"]
    _, out, _ = run(capsys, *explain)  # without --simulate: the open loop's step
    assert json.loads(out)["final"] == open_loop[5]["activation"]["SERVE"]
