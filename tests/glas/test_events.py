"""Events from CSV."""

from __future__ import annotations

from pathlib import Path

import pytest

from triune.errors import FileFormatError
from triune.glas import Events, load_events, parse_events

TABLE_5_3 = Path(__file__).resolve().parents[2] / "src" / "triune" / "data" / "table-5.3-events.csv"


def test_table_5_3() -> None:
    events = load_events(TABLE_5_3)
    assert len(events) == 28
    assert events.rows()[:4] == [(1, 1, 1.0), (4, 1, 1.0), (3, 1, 1.0), (5, 2, 10.0)]
    assert events.rows()[-1] == (6, 2, -10.0)
    assert events.absolute_reward() == 28 - 5 + 5 * 10  # five events of magnitude 10


def test_columns_in_any_order_extra_columns_comments_and_blank_lines() -> None:
    text = "# a comment\n\nreward,note,action,stimulus\n1,first,1,3\n  # another\n-10,x,2,5\n"
    assert parse_events(text).rows() == [(3, 1, 1.0), (5, 2, -10.0)]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "no header line"),
        ("stimulus,action\n1,2\n", "line 1: the header has no column 'reward'"),
        (
            "stimulus,action,reward\n1,1,1\n2,L,1\n",
            "line 3: action must be a code (a whole number from 0 to 4095, digits 0-9), got 'L'",
        ),
        (
            "stimulus,action,reward\n-1,1,1\n",
            "line 2: stimulus must be a code (a whole number from 0 to 4095, digits 0-9), got '-1'",
        ),
        (
            "stimulus,action,reward\n1,1,much\n",
            "line 2: reward must be a number from -1e+09 to 1e+09, got 'much'",
        ),
        (
            "stimulus,action,reward\n1,1,inf\n",
            "line 2: reward must be a number from -1e+09 to 1e+09, got 'inf'",
        ),
        ("# c\nstimulus,action,reward\n1,1\n", "line 3: 2 fields, the header has 3"),
    ],
)
def test_bad_rows_name_the_line(text: str, message: str) -> None:
    with pytest.raises(FileFormatError) as info:
        parse_events(text, "e.csv")
    assert str(info.value).startswith("e.csv: ") and message in str(info.value)


def test_slicing_joining_and_csv_round_trip() -> None:
    events = load_events(TABLE_5_3)
    assert events[:10] + events[10:] == events
    assert parse_events(events.to_csv()) == events
    with pytest.raises(FileFormatError, match="cannot read"):
        load_events("no/such/file.csv")
    assert Events.from_rows([]).absolute_reward() == 0.0
