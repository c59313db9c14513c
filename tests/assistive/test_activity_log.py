"""Real users: a CASAS activity log read as days of wants, and simulated from."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import numpy as np
import pytest

from triune.assistive.users import BayesAgent, load_activity_log, load_mapping, simulate_days
from triune.assistive.world import load_building
from triune.cli import main
from triune.errors import FileFormatError

BUILDING = load_building()
DATA = Path(__file__).parent / "data"
LOG, MAPPING = DATA / "casas_small.txt", DATA / "casas_mapping.json"


def test_each_day_is_its_mapped_activities_begun_in_time_order() -> None:
    log = load_activity_log(LOG, load_mapping(MAPPING, BUILDING), BUILDING)
    assert log.dates == [dt.date(2010, 11, 4), dt.date(2010, 11, 6)]
    # the 6th: Relax began at 09:00, before Meal_Preparation at 12:00 (a line above it)
    assert log.wants == [["COFFEE", "TV"], ["TV", "COFFEE"]]
    assert log.unmapped == {"Sleeping": 1, "R2_Work": 1}  # another resident's label too
    assert log.empty_days == 1  # the 5th has sensor events only
    assert log.day(2, np.random.default_rng(0)) == ["TV", "COFFEE"]
    assert log.start == BUILDING.room_names[0] and log.wants_per_day == 2


def test_the_logs_ceiling_is_the_counts_of_the_whole_log() -> None:
    log = load_activity_log(LOG, load_mapping(MAPPING, BUILDING), BUILDING)
    assert log.odds([], 1) == {"COFFEE": 0.5, "TV": 0.5}  # each began one day
    assert log.odds(["COFFEE"], 1) == {"TV": 1.0}  # start > COFFEE: TV, once
    assert log.odds(["TV", "TV"], 1) == {"COFFEE": 1.0}  # backs off to TV: COFFEE once
    assert BayesAgent(log).profile is log


@pytest.mark.parametrize(
    ("line", "problem"),
    [
        ("2010-11-04 08:00:00 M003 ON Relax", "line 2: expected 'date time sensor value"),
        ("2010-13-04 08:00:00 M003 ON", "line 2: the date '2010-13-04' is not YYYY-MM-DD"),
        ("2010-11-04 25:00:00 M003 ON", "line 2: the time '25:00:00' is not HH:MM:SS"),
        ("2010-11-04 08:00:00 M003 ON Relax start", "line 2: an activity must be followed by"),
        ("2010-11-04 08:00:00 M003 ON " + "x" * 5000, "line 2: longer than 4,096 characters"),
    ],
)
def test_a_bad_line_is_named_by_its_file_and_line(tmp_path: Path, line: str, problem: str) -> None:
    path = tmp_path / "bad.txt"
    path.write_text("2010-11-04 07:00:00 M010 ON Relax begin\n" + line + "\n")
    with pytest.raises(FileFormatError, match=f"^{path}: {problem}"):
        load_activity_log(path, {"Relax": "TV"}, BUILDING)


def test_bad_mappings_and_logs_without_mapped_activities_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "map.json"
    path.write_text(json.dumps({"Relax": "SWIM"}))
    with pytest.raises(FileFormatError, match="activity 'Relax': the text 'SWIM' is not a point"):
        load_mapping(path, BUILDING)
    with pytest.raises(FileFormatError, match="no activity the mapping names begins"):
        load_activity_log(LOG, {"Cooking": "COFFEE"}, BUILDING)
    raw = tmp_path / "latin.txt"
    raw.write_bytes(b"2010-11-04 07:00:00 M010 ON Caf\xe9 begin\n")
    with pytest.raises(FileFormatError, match="is not UTF-8"):
        load_activity_log(raw, {"Relax": "TV"}, BUILDING)


def week(tmp_path: Path) -> Path:
    """Eight days: COFFEE then TV, and on even days RADIO between them."""
    lines = []
    for d in range(1, 9):
        lines.append(f"2011-01-{d:02d} 08:00:00 M001 ON Meal_Preparation begin")
        if d % 2 == 0:
            lines.append(f"2011-01-{d:02d} 09:00:00 M002 ON Music begin")
        lines.append(f"2011-01-{d:02d} 10:00:00 M003 ON Relax begin")
    path = tmp_path / "week.txt"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_the_command_simulates_a_log(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    mapping = tmp_path / "map.json"
    mapping.write_text(json.dumps({"Meal_Preparation": "COFFEE", "Music": "RADIO", "Relax": "TV"}))
    log = week(tmp_path)
    args = ["assistive", "simulate", "--log", str(log), "--mapping", str(mapping)]
    assert main([*args, "--agent", "oracle", "--json"]) == 0
    captured = capsys.readouterr()
    lines = [json.loads(line) for line in captured.out.splitlines()]
    assert [line["wants"] for line in lines[:-1]] == [2, 3] * 4
    assert lines[-1]["summary"]["accept_rate"] == 1.0 and lines[-1]["summary"]["days"] == 8
    assert "8 days of mapped activities" in captured.err
    assert main([*args, "--agent", "bayes", "--json"]) == 0  # the in-sample ceiling
    assert main(["assistive", "simulate", "--log", str(log), "--agent", "none"]) == 2
    assert "--log needs --mapping" in capsys.readouterr().err
    assert main([*args, "--agent", "none", "--days", "9"]) == 2
    assert "--days must be from 7 to that, got 9" in capsys.readouterr().err
    days = simulate_days(
        load_activity_log(log, load_mapping(mapping, BUILDING), BUILDING),
        BUILDING,
        BayesAgent(load_activity_log(log, load_mapping(mapping, BUILDING), BUILDING)),
        8,
    )
    # the day's start: COFFEE, right 8 times; after COFFEE, TV 4 times and RADIO 4: RADIO
    # (name order), right on the 4 even days; after COFFEE then RADIO, TV: right 4 times
    assert sum(d.accepted for d in days) == 8 + 4 + 4
