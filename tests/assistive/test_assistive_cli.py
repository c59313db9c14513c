"""triune assistive suggest and render."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from triune.cli import main

LUNCH = """BEGIN:VCALENDAR
VERSION:2.0
PRODID:-//test//EN
BEGIN:VEVENT
SUMMARY:LUNCH
DTSTART:20261214T120000
DTEND:20261214T130000
END:VEVENT
END:VCALENDAR
"""


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_suggest_json_is_the_documented_contract(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "assistive", "suggest", "--at", "HALL1", "--steps", "30", "--json")
    data = json.loads(out)
    assert code == 0 and set(data) == {"suggestions", "trace"}
    assert data["suggestions"] == [
        {"step": 21, "suggestion": "SU_WATER", "behavior": "DO_WATER_AT_HALL1"}
    ]
    assert [t["step"] for t in data["trace"]] == list(range(30))
    first = data["trace"][0]
    assert set(first) == {"step", "activation", "theta", "selected", "selected_activation", "state"}
    assert first["activation"]["DO_WATER_AT_HALL1"] == pytest.approx(1 / 180)
    assert first["theta"] == pytest.approx(0.9) and first["state"] == ["AT_HALL1"]
    assert data["trace"][21]["selected"] == "DO_WATER_AT_HALL1"


def test_suggest_prints_the_suggestions(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "assistive", "suggest", "--at", "ROOM3", "--to", "HALL1",
                       "--goal", "WATER", "RADIO", "--steps", "40")  # fmt: skip
    lines = out.splitlines()
    assert code == 0
    assert lines[0] == "user at ROOM3, path ahead COR1 → HALL1, goals WATER, RADIO; 40 steps"
    assert lines[1:] == ["no suggestion"]  # ROOM3 has no point of interest


def test_suggest_with_an_agenda_and_a_time(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    agenda = tmp_path / "agenda.ics"
    agenda.write_text(LUNCH)
    stream = tmp_path / "suggestions.jsonl"
    args = ["assistive", "suggest", "--at", "ROOM2", "--agenda", str(agenda), "--steps", "30"]
    code, out, _ = run(capsys, *args, "--time", "2026-12-14T12:30", "--json",
                       "--stream", str(stream))  # fmt: skip
    data = json.loads(out)
    assert code == 0 and data["suggestions"][0]["suggestion"] == "SU_LUNCH"
    assert "TIME_LUNCH" in data["trace"][0]["state"]
    assert [json.loads(line) for line in stream.read_text().splitlines()] == data["suggestions"]
    _, out, _ = run(capsys, *args, "--time", "2026-12-14T14:00", "--json")
    assert json.loads(out)["suggestions"][0]["suggestion"] == "SU_TV"  # no lunch: declared first


def test_suggest_with_an_explicit_path(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "assistive", "suggest", "--at", "HALL1", "--path", "ROOM2",
                       "--steps", "5", "--json")  # fmt: skip
    assert code == 0 and json.loads(out)["trace"][0]["state"] == ["AT_HALL1", "PATH_ROOM2"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--at", "ROOM99"], "there is no room 'ROOM99'"),
        (["--at", "HALL1", "--goal", "SWIM"], "no room offers 'SWIM'"),
        (["--at", "HALL1", "--time", "2026-12-14T12:00"], "--time needs --agenda"),
        (["--at", "HALL1", "--steps", "-1"], "--steps must be >= 0, got -1"),
        (["--at", "HALL1", "--to", "NOWHERE"], "there is no room 'NOWHERE'"),
    ],
)
def test_suggest_fails_clearly_and_writes_nothing(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    stream = tmp_path / "s.jsonl"
    code, out, err = run(capsys, "assistive", "suggest", *args, "--stream", str(stream))
    assert code == 2 and out == "" and message in err
    assert not stream.exists()


def test_a_bad_time_and_a_bad_building_fail_clearly(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    agenda = tmp_path / "a.ics"
    agenda.write_text(LUNCH)
    code, _, err = run(capsys, "assistive", "suggest", "--at", "HALL1", "--agenda", str(agenda),
                       "--time", "lunchtime")  # fmt: skip
    assert code == 2 and "--time must be an ISO date and time, got 'lunchtime'" in err
    building = tmp_path / "b.json"
    building.write_text('{"rooms": [{"name": "A"}], "links": [{"between": ["A", "B"]}]}')
    code, _, err = run(capsys, "assistive", "suggest", "--building", str(building), "--at", "A")
    assert code == 2 and f"{building}: links[0] (A–B): there is no room 'B'" in err


def test_render_prints_or_writes_dot(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, _ = run(capsys, "assistive", "render")
    assert code == 0 and out.startswith("graph building {")
    code, out, _ = run(capsys, "assistive", "render", "--network")
    assert code == 0 and out.startswith("digraph suggestion_network {")
    target = tmp_path / "network.dot"
    code, _, _ = run(capsys, "assistive", "render", "--network", "-o", str(target))
    assert code == 0 and target.read_text().startswith("digraph suggestion_network {")


def test_assistive_without_a_subcommand_prints_help(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "assistive")
    assert code == 2 and "suggest" in out and "render" in out
