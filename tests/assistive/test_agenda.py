"""The agenda: TIME_<action> from iCalendar events, recurring ones too; bad files fail clearly."""

from __future__ import annotations

import datetime as dt
import time
from pathlib import Path
from zoneinfo import ZoneInfo

import pytest

from triune.assistive.world import load_agenda, parse_agenda
from triune.errors import FileFormatError, ValidationError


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
        (
            calendar("SUMMARY:LUNCH\nDTSTART:2026-12-14 12:00"),
            "the event 'LUNCH': DTSTART cannot be read",
        ),
        (calendar("SUMMARY:LUNCH\nDTEND:20261214T130000"), "the event 'LUNCH' has no DTSTART"),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T130000\nDTEND:20261214T120000"),
            "the event 'LUNCH' ends before it starts",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T120000\nDURATION:1H"),
            "the event 'LUNCH': DURATION cannot be read",
        ),
        (
            calendar("UID:7\nSUMMARY:LUNCH\nDTSTART:20261214T120000\nRRULE:FREQ=DAILY;COUNT=-1"),
            r"the event 'LUNCH' \(UID 7\): RRULE COUNT must be a whole number >= 1, got -1",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:20261214T120000\nDURATION:P999999999D"),
            "the event 'LUNCH' lies outside the years 1 to 9999",
        ),
        (
            calendar("SUMMARY:LUNCH\nDTSTART:99991231T230000\nDURATION:PT2H"),
            "the event 'LUNCH' lies outside the years 1 to 9999",
        ),
        ("BEGIN:VCALENDAR\nBEGIN:VEVENT\nSUMMARY:LUNCH\n", "holds 0 complete calendars"),
        ("BEGIN:VCALENDAR\nEND:VEVENT\nEND:VCALENDAR\n", "END encountered without"),
        ("BEGIN:VCALENDAR\nnonsense\nEND:VCALENDAR\n", "Content line could not be parsed"),
    ],
)
def test_bad_files_fail_naming_the_file_and_the_event(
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


def test_a_huge_interval_is_legal_and_answers_every_query() -> None:
    agenda = parse_agenda(
        calendar(
            "SUMMARY:LUNCH\nDTSTART:20261214T120000\nDURATION:PT1H\n"
            "RRULE:FREQ=DAILY;INTERVAL=1000000000"
        )
    )
    assert agenda.actions_at(at(2026, 12, 14, 12, 30)) == {"LUNCH"}
    assert agenda.actions_at(at(2026, 12, 15, 12, 30)) == set()
    assert agenda.actions_at(at(9000, 1, 1, 12, 30)) == set()


def test_a_query_whose_occurrences_run_past_9999_fails_clearly() -> None:
    agenda = parse_agenda(
        calendar("SUMMARY:LUNCH\nDTSTART:99991230T230000\nDURATION:PT2H\nRRULE:FREQ=DAILY")
    )
    assert agenda.actions_at(at(9999, 12, 30, 23, 30)) == {"LUNCH"}
    with pytest.raises(ValidationError, match=r"<agenda>: the agenda's events at 9999-12-31T23:30"):
        agenda.actions_at(at(9999, 12, 31, 23, 30))


NEW_YORK = ZoneInfo("America/New_York")
BERLIN = ZoneInfo("Europe/Berlin")
CALENDARS = Path(__file__).parent / "calendars"


def test_an_exported_calendar_with_time_zones_exceptions_and_all_day_events() -> None:
    agenda = load_agenda(CALENDARS / "exported.ics")
    # Lunch at 12:00 New York time on weekdays from Monday 7 December 2026 ...
    assert agenda.actions_at(dt.datetime(2026, 12, 8, 12, 30, tzinfo=NEW_YORK)) == {"LUNCH"}
    assert agenda.actions_at(dt.datetime(2026, 12, 8, 18, 30, tzinfo=BERLIN)) == {"LUNCH"}
    assert agenda.actions_at(dt.datetime(2026, 12, 12, 12, 30, tzinfo=NEW_YORK)) == set()  # Sat
    # ... but not on the 9th (EXDATE), and on the 10th moved to 13:00 (RECURRENCE-ID) ...
    assert agenda.actions_at(dt.datetime(2026, 12, 9, 12, 30, tzinfo=NEW_YORK)) == set()
    assert agenda.actions_at(dt.datetime(2026, 12, 10, 12, 30, tzinfo=NEW_YORK)) == set()
    assert agenda.actions_at(dt.datetime(2026, 12, 10, 13, 30, tzinfo=NEW_YORK)) == {"LUNCH"}
    # ... and once more on Sunday the 13th (RDATE).
    assert agenda.actions_at(dt.datetime(2026, 12, 13, 12, 30, tzinfo=NEW_YORK)) == {"LUNCH"}
    # An all-day event: the whole of 24 December, local time.
    assert agenda.actions_at(at(2026, 12, 24, 0, 0)) == {"READ"}
    assert agenda.actions_at(at(2026, 12, 24, 23, 59)) == {"READ"}
    assert agenda.actions_at(at(2026, 12, 25, 0, 0)) == set()
    # The "Dentist" event names no action and is ignored.
    assert sorted(e.action for e in agenda.events) == ["LUNCH", "LUNCH", "READ"]


def test_a_time_without_a_zone_is_local_time(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TZ", "America/New_York")
    time.tzset()
    try:
        agenda = parse_agenda(
            calendar("SUMMARY:WATER\nDTSTART;TZID=Europe/Berlin:20261214T180000\nDURATION:PT1H")
        )
        assert agenda.actions_at(at(2026, 12, 14, 12, 30)) == {"WATER"}  # 18:30 in Berlin
        assert agenda.actions_at(at(2026, 12, 14, 18, 30)) == set()
    finally:
        monkeypatch.delenv("TZ")
        time.tzset()
