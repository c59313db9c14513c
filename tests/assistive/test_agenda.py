"""The agenda: TIME_<action> from iCalendar events, recurring ones too; bad files fail clearly."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import pytest

from triune.assistive import load_agenda, parse_agenda
from triune.errors import FileFormatError


def calendar(*events: str) -> str:
    body = "".join(f"BEGIN:VEVENT\r\n{e.strip()}\r\nEND:VEVENT\r\n" for e in events)
    return f"BEGIN:VCALENDAR\r\nVERSION:2.0\r\nPRODID:-//test//EN\r\n{body}END:VCALENDAR\r\n"


LUNCH = calendar("UID:1\nSUMMARY:LUNCH\nDTSTART:20261214T120000\nDTEND:20261214T130000")


def at(*parts: int) -> dt.datetime:
    return dt.datetime(*parts)  # type: ignore[arg-type]


def test_a_lunch_event_makes_time_lunch_true_exactly_during_it(tmp_path: Path) -> None:
    path = tmp_path / "agenda.ics"
    path.write_text(LUNCH)
    agenda = load_agenda(path)
    assert agenda.propositions_at(at(2026, 12, 14, 11, 59, 59)) == set()
    assert agenda.propositions_at(at(2026, 12, 14, 12, 0)) == {"TIME_LUNCH"}
    assert agenda.propositions_at(at(2026, 12, 14, 12, 59, 59)) == {"TIME_LUNCH"}
    assert agenda.propositions_at(at(2026, 12, 14, 13, 0)) == set()  # DTEND is excluded
    assert agenda.propositions_at(at(2026, 12, 15, 12, 30)) == set()


def test_summaries_name_actions_in_any_case_and_other_events_are_ignored() -> None:
    agenda = parse_agenda(
        calendar(
            "SUMMARY:Coffee\nDTSTART:20261214T100000\nDURATION:PT30M",
            "SUMMARY:Dentist at 10\nDTSTART:20261214T100000\nDURATION:PT1H",
        )
    )
    assert agenda.actions_at(at(2026, 12, 14, 10, 29)) == {"COFFEE"}
    assert agenda.actions_at(at(2026, 12, 14, 10, 30)) == set()
    assert len(agenda.events) == 1


def test_weekly_recurrence_with_byday_count_and_exdate() -> None:
    # Mondays and Wednesdays from Monday 7 December 2026, five times, but not on 9 December
    agenda = parse_agenda(
        calendar(
            "SUMMARY:LUNCH\nDTSTART:20261207T120000\nDTEND:20261207T130000\n"
            "RRULE:FREQ=WEEKLY;BYDAY=MO,WE;COUNT=5\nEXDATE:20261209T120000"
        )
    )
    days = [d for d in range(7, 32) if agenda.actions_at(at(2026, 12, d, 12, 30))]
    assert days == [7, 14, 16, 21]  # 7, 9 (excluded), 14, 16, 21: five occurrences
    assert agenda.actions_at(at(2026, 12, 14, 13, 0)) == set()


def test_daily_until_monthly_interval_and_all_day_events() -> None:
    daily = parse_agenda(
        calendar("SUMMARY:TV\nDTSTART:20261201T200000\nDTEND:20261201T210000\n"
                 "RRULE:FREQ=DAILY;INTERVAL=2;UNTIL=20261205T200000")
    )  # fmt: skip
    assert [d for d in range(1, 10) if daily.actions_at(at(2026, 12, d, 20, 15))] == [1, 3, 5]
    monthly = parse_agenda(
        calendar("SUMMARY:DINNER\nDTSTART;VALUE=DATE:20260131\nRRULE:FREQ=MONTHLY")
    )
    # the 31st, all day: no 31 February, April, June
    months = [m for m in range(1, 8) if monthly.actions_at(at(2026, m, 28 if m == 2 else 30, 9))]
    assert months == []
    months = [m for m in (1, 3, 5, 7) if monthly.actions_at(at(2026, m, 31, 23, 59))]
    assert months == [1, 3, 5, 7]
    assert monthly.actions_at(at(2026, 4, 1, 0, 0)) == set()
    assert monthly.actions_at(at(2026, 3, 3, 12, 0)) == set()  # 31 February is not 3 March


def test_utc_times_are_converted_and_aware_queries_accepted() -> None:
    agenda = parse_agenda(calendar("SUMMARY:WATER\nDTSTART:20261214T080000Z\nDURATION:PT1H"))
    plus_one = dt.timezone(dt.timedelta(hours=1))
    assert agenda.actions_at(dt.datetime(2026, 12, 14, 9, 30, tzinfo=plus_one)) == {"WATER"}
    assert agenda.actions_at(dt.datetime(2026, 12, 14, 10, 30, tzinfo=plus_one)) == set()


def test_folded_lines_are_unfolded() -> None:
    text = LUNCH.replace("SUMMARY:LUNCH", "SUMMARY:LU\r\n NCH")
    assert parse_agenda(text).actions_at(at(2026, 12, 14, 12, 30)) == {"LUNCH"}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("hello", "not an iCalendar file"),
        (calendar("SUMMARY:LUNCH\nDTSTART:2026-12-14 12:00"), "line 6: not an iCalendar date"),
        (
            calendar("SUMMARY:LUNCH\nDTEND:20261214T130000"),
            "line 4: the event 'LUNCH' has no DTSTART",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T130000\nDTEND:20261214T120000"),
            "the event 'LUNCH' ends before it starts",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T120000\nRRULE:FREQ=HOURLY"),
            "line 7: RRULE FREQ=HOURLY is not supported",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T120000\nDURATION:1H"),
            "not an iCalendar duration",
        ),
        ("BEGIN:VCALENDAR\nBEGIN:VEVENT\nSUMMARY:LUNCH\n", "line 2: BEGIN:VEVENT is never ended"),
        ("BEGIN:VCALENDAR\nEND:VEVENT\n", "line 2: END:VEVENT without BEGIN:VEVENT"),
        ("BEGIN:VCALENDAR\nnonsense\n", "line 2: not a property line"),
    ],
)
def test_bad_files_fail_naming_the_file_and_the_line(
    text: str, message: str, tmp_path: Path
) -> None:
    path = tmp_path / "bad.ics"
    path.write_text(text)
    with pytest.raises(FileFormatError, match=message) as info:
        load_agenda(path)
    assert str(info.value).startswith(f"{path}: ")


def test_a_missing_file_fails_clearly(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match=r"missing\.ics: cannot read the file"):
        load_agenda(tmp_path / "missing.ics")


@pytest.mark.parametrize(
    "rule", ["FREQ=DAILY;INTERVAL=3", "FREQ=WEEKLY;INTERVAL=2;BYDAY=MO,SU", "FREQ=MONTHLY"]
)
def test_asking_years_later_skips_ahead_and_agrees_with_every_occurrence(rule: str) -> None:
    agenda = parse_agenda(
        calendar(f"SUMMARY:TV\nDTSTART:20200131T230000\nDURATION:PT3H\nRRULE:{rule}")
    )
    (event,) = agenda.events
    when = at(2026, 1, 1)
    hours = [when + dt.timedelta(hours=h) for h in range(0, 24 * 70, 5)]
    every = event.occurrences(hours[-1] + dt.timedelta(hours=1))
    expected = [any(s <= h < e for s, e in every) for h in hours]
    assert [event.active(h) for h in hours] == expected and any(expected)
