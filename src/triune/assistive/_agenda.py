"""The agenda: TIME_<action> from a standard iCalendar (.ics) file (RFC 5545).

The thesis read the user's agenda from Google Calendar; any calendar exports
iCalendar, so an ``.ics`` file works offline.

Convention: every VEVENT whose SUMMARY names an action (letters, digits and
underscores, in any case: ``Lunch`` is the action LUNCH) makes TIME_<ACTION>
true from DTSTART (included) to DTEND (excluded), or for DURATION; without
either, for one day if DTSTART is a date, else for an instant. Recurring events
follow RRULE with FREQ=DAILY, WEEKLY or MONTHLY, INTERVAL, COUNT, UNTIL and,
for weekly rules, BYDAY; EXDATE removes occurrences. Times are compared as
written: a time with ``Z`` is converted to UTC and made naive, a TZID is
ignored (the time is taken as local), dates are midnights.
"""

from __future__ import annotations

import datetime as dt
import re
from dataclasses import dataclass, field
from pathlib import Path

from triune._files import read_text
from triune.errors import FileFormatError

WEEKDAYS = {"MO": 0, "TU": 1, "WE": 2, "TH": 3, "FR": 4, "SA": 5, "SU": 6}
ACTION = re.compile(r"^[A-Za-z0-9_]+$")
DURATION = re.compile(
    r"^(?P<sign>[+-])?P(?:(?P<weeks>\d+)W)?(?:(?P<days>\d+)D)?"
    r"(?:T(?:(?P<hours>\d+)H)?(?:(?P<minutes>\d+)M)?(?:(?P<seconds>\d+)S)?)?$"
)


@dataclass(frozen=True)
class Rule:
    """A recurrence rule (the supported part of RRULE)."""

    freq: str
    interval: int = 1
    count: int | None = None
    until: dt.datetime | None = None
    by_day: tuple[int, ...] = ()


@dataclass(frozen=True)
class Event:
    """One VEVENT: an action's time, possibly recurring."""

    action: str
    start: dt.datetime
    end: dt.datetime
    rule: Rule | None = None
    exdates: frozenset[dt.datetime] = field(default_factory=frozenset)

    def occurrences(
        self, until: dt.datetime, since: dt.datetime | None = None
    ) -> list[tuple[dt.datetime, dt.datetime]]:
        """Every (start, end) of the event beginning before ``until`` (and, if ``since`` is
        given, not before it; rules without COUNT then skip the earlier periods unread)."""
        length = self.end - self.start
        if self.rule is None:
            starts = [self.start] if self.start < until else []
        else:
            starts = [
                s for s in _recur(self.start, self.rule, until, since) if s not in self.exdates
            ]
        return [(s, s + length) for s in starts if since is None or s >= since]

    def active(self, when: dt.datetime) -> bool:
        """Whether ``when`` falls within an occurrence (from its start, included, to its end)."""
        later = when + dt.timedelta(seconds=1)
        earliest = when - (self.end - self.start)
        return any(s <= when < e for s, e in self.occurrences(later, earliest))


def _first_period(first: dt.datetime, rule: Rule, since: dt.datetime | None) -> int:
    """A period of ``rule`` all of whose predecessors begin before ``since`` (0 with COUNT,
    which must count every occurrence from the first)."""
    if since is None or rule.count is not None or since <= first:
        return 0
    if rule.freq == "MONTHLY":
        elapsed = (since.year - first.year) * 12 + since.month - first.month
    else:
        elapsed = (since - first).days // (7 if rule.freq == "WEEKLY" else 1)
    return max(0, elapsed // rule.interval - 1)


def _recur(
    first: dt.datetime, rule: Rule, until: dt.datetime, since: dt.datetime | None = None
) -> list[dt.datetime]:
    out: list[dt.datetime] = []
    limit = until if rule.until is None else min(until, rule.until + dt.timedelta(seconds=1))
    start = period = _first_period(first, rule, since)
    while True:
        if rule.freq == "DAILY":
            candidates = [first + dt.timedelta(days=period * rule.interval)]
        elif rule.freq == "WEEKLY":
            week = first + dt.timedelta(weeks=period * rule.interval)
            days = rule.by_day or (first.weekday(),)
            monday = week - dt.timedelta(days=week.weekday())
            candidates = sorted(monday + dt.timedelta(days=d) for d in days)
            candidates = [c for c in candidates if c >= first]
        else:  # MONTHLY
            month = first.month - 1 + period * rule.interval
            year, month = first.year + month // 12, month % 12 + 1
            try:
                candidates = [first.replace(year=year, month=month)]
            except ValueError:  # no such day in that month
                candidates = []
        for c in candidates:
            if c >= limit or (rule.count is not None and len(out) >= rule.count):
                return out
            out.append(c)
        period += 1
        if period - start > 100_000:
            return out


class Agenda:
    """The events of a calendar, asked for the actions whose time it is."""

    def __init__(self, events: list[Event] | None = None) -> None:
        self.events = list(events or [])

    def actions_at(self, when: dt.datetime) -> set[str]:
        """The actions with an event going on at ``when``."""
        when = _naive(when)
        return {e.action for e in self.events if e.active(when)}

    def propositions_at(self, when: dt.datetime) -> set[str]:
        """TIME_<action> for every action whose time it is."""
        return {f"TIME_{a}" for a in self.actions_at(when)}


def _naive(when: dt.datetime) -> dt.datetime:
    if when.tzinfo is not None:
        return when.astimezone(dt.UTC).replace(tzinfo=None)
    return when


def _unfold(text: str) -> list[tuple[int, str]]:
    lines: list[tuple[int, str]] = []
    for number, raw in enumerate(text.replace("\r\n", "\n").split("\n"), start=1):
        if raw.startswith((" ", "\t")) and lines:
            lines[-1] = (lines[-1][0], lines[-1][1] + raw[1:])
        elif raw.strip():
            lines.append((number, raw))
    return lines


def _time(value: str, params: dict[str, str], source: str, number: int) -> tuple[dt.datetime, bool]:
    try:
        if params.get("VALUE") == "DATE" or re.fullmatch(r"\d{8}", value):
            return dt.datetime.strptime(value, "%Y%m%d"), True
        if value.endswith("Z"):
            return dt.datetime.strptime(value[:-1], "%Y%m%dT%H%M%S"), False
        return dt.datetime.strptime(value, "%Y%m%dT%H%M%S"), False
    except ValueError:
        raise FileFormatError(
            f"{source}: line {number}: not an iCalendar date or time: {value!r}"
        ) from None


def _duration(value: str, source: str, number: int) -> dt.timedelta:
    match = DURATION.match(value)
    if not match or value in ("P", "PT"):
        raise FileFormatError(f"{source}: line {number}: not an iCalendar duration: {value!r}")
    parts = {k: int(v) for k, v in match.groupdict().items() if v and k != "sign"}
    delta = dt.timedelta(**parts)
    return -delta if match.group("sign") == "-" else delta


def _rule(value: str, source: str, number: int) -> Rule:
    fields = dict(part.split("=", 1) for part in value.split(";") if "=" in part)
    freq = fields.get("FREQ")
    if freq not in ("DAILY", "WEEKLY", "MONTHLY"):
        raise FileFormatError(
            f"{source}: line {number}: RRULE FREQ={freq} is not supported (DAILY, WEEKLY, MONTHLY)"
        )
    try:
        interval = int(fields.get("INTERVAL", "1"))
        count = int(fields["COUNT"]) if "COUNT" in fields else None
    except ValueError:
        raise FileFormatError(
            f"{source}: line {number}: RRULE INTERVAL and COUNT are integers"
        ) from None
    until = _time(fields["UNTIL"], {}, source, number)[0] if "UNTIL" in fields else None
    days = []
    for day in filter(None, fields.get("BYDAY", "").split(",")):
        if day[-2:] not in WEEKDAYS:
            raise FileFormatError(f"{source}: line {number}: RRULE BYDAY {day!r} is not a weekday")
        days.append(WEEKDAYS[day[-2:]])
    if interval < 1:
        raise FileFormatError(f"{source}: line {number}: RRULE INTERVAL must be >= 1")
    return Rule(freq, interval, count, until, tuple(sorted(days)))


def parse_agenda(text: str, source: str = "<agenda>") -> Agenda:
    """An agenda from iCalendar text (see the module's documentation for the convention).

    Raises:
        FileFormatError: not an iCalendar file, or a bad event (the message names the line).
    """
    lines = _unfold(text)
    if not lines or lines[0][1].strip().upper() != "BEGIN:VCALENDAR":
        raise FileFormatError(
            f"{source}: not an iCalendar file (it must begin with BEGIN:VCALENDAR)"
        )
    events: list[Event] = []
    current: dict[str, tuple[str, dict[str, str], int]] | None = None
    exdates: list[dt.datetime] = []
    begin_line = 0
    for number, line in lines:
        if ":" not in line:
            raise FileFormatError(f"{source}: line {number}: not a property line: {line!r}")
        head, value = line.split(":", 1)
        name, *param_parts = head.split(";")
        name = name.upper()
        params = dict(p.split("=", 1) for p in param_parts if "=" in p)
        if name == "BEGIN" and value.upper() == "VEVENT":
            current, exdates, begin_line = {}, [], number
        elif name == "END" and value.upper() == "VEVENT":
            if current is None:
                raise FileFormatError(f"{source}: line {number}: END:VEVENT without BEGIN:VEVENT")
            event = _event(current, exdates, source, begin_line)
            if event is not None:
                events.append(event)
            current = None
        elif current is not None:
            if name == "EXDATE":
                exdates += [_time(v, params, source, number)[0] for v in value.split(",")]
            else:
                current[name] = (value, params, number)
    if current is not None:
        raise FileFormatError(f"{source}: line {begin_line}: BEGIN:VEVENT is never ended")
    return Agenda(events)


def _event(
    fields: dict[str, tuple[str, dict[str, str], int]],
    exdates: list[dt.datetime],
    source: str,
    line: int,
) -> Event | None:
    summary = fields.get("SUMMARY", ("", {}, line))[0].strip()
    if not ACTION.match(summary):
        return None  # not an action: the agenda ignores it
    if "DTSTART" not in fields:
        raise FileFormatError(f"{source}: line {line}: the event {summary!r} has no DTSTART")
    value, params, number = fields["DTSTART"]
    start, is_date = _time(value, params, source, number)
    if "DTEND" in fields:
        value, params, number = fields["DTEND"]
        end = _time(value, params, source, number)[0]
    elif "DURATION" in fields:
        value, _, number = fields["DURATION"]
        end = start + _duration(value, source, number)
    else:
        end = start + (dt.timedelta(days=1) if is_date else dt.timedelta(0))
    if end < start:
        raise FileFormatError(f"{source}: line {line}: the event {summary!r} ends before it starts")
    rule = None
    if "RRULE" in fields:
        value, _, number = fields["RRULE"]
        rule = _rule(value, source, number)
    return Event(summary.upper(), start, end, rule, frozenset(exdates))


def load_agenda(path: str | Path) -> Agenda:
    """Read an agenda from an ``.ics`` file.

    Raises:
        FileFormatError: unreadable, or not valid (the message names the line).
    """
    text = read_text(path)
    return parse_agenda(text, str(path))
