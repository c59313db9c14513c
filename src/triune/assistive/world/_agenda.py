"""The agenda: TIME_<action> from a standard iCalendar (.ics) file (RFC 5545).

The thesis read the user's agenda from Google Calendar; any calendar application
exports iCalendar, so an ``.ics`` file works offline. Reading it takes the extra
``agenda`` (``pip install 'triune[agenda]'``: icalendar and recurring-ical-events).

Convention: every VEVENT whose SUMMARY names an action (letters, digits and
underscores, in any case: ``Lunch`` is the action LUNCH) makes TIME_<ACTION> true
from DTSTART (included) to DTEND (excluded), or for DURATION; without either, for
the whole day if DTSTART is a date, otherwise never (an instant has no time in it).
Everything else of the standard holds: time zones (TZID and UTC), all-day events,
RRULE with every part, RDATE, EXDATE and changed occurrences (RECURRENCE-ID).

Times: an event's time with a zone is in that zone; a "floating" time (no zone) and a
date are the machine's local time, as is a query time without a zone. So a query is
compared with every event in the event's own zone.
"""

from __future__ import annotations

import datetime as dt
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from triune._extras import require
from triune._files import read_text
from triune._limits import clip
from triune.errors import FileFormatError, ValidationError

ACTION = re.compile(r"^[A-Za-z0-9_]+$")
_TICK = dt.timedelta(microseconds=1)


@dataclass(frozen=True)
class Event:
    """One VEVENT of the agenda that names an action (its first occurrence).

    Attributes:
        action: The action, in capitals.
        uid: The event's UID (empty when it has none).
        start: DTSTART as written (a date, or a datetime with or without a zone).
        end: DTEND, or DTSTART + DURATION (for an all-day event without either, the next day).
        recurring: Whether RRULE or RDATE repeats it.
    """

    action: str
    uid: str
    start: dt.date | dt.datetime
    end: dt.date | dt.datetime
    recurring: bool


class Agenda:
    """The events of a calendar, asked for the actions whose time it is.

    Args:
        calendar: A parsed ``icalendar.Calendar`` (``None``: an empty agenda).
        source: Where it came from, for messages.

    Build one with :func:`parse_agenda` or :func:`load_agenda`, which check every event.
    """

    def __init__(self, calendar: Any = None, source: str = "<agenda>") -> None:
        self.source = source
        self.events: list[Event] = []
        self._query: Any = None
        if calendar is not None:
            import recurring_ical_events

            self.events = _events(calendar, source)
            kept = _only_actions(calendar)
            self._query = recurring_ical_events.of(kept)

    def actions_at(self, when: dt.datetime) -> set[str]:
        """The actions with an event going on at ``when`` (no zone: the machine's local time).

        Raises:
            ValidationError: the occurrences near ``when`` cannot be computed (they lie
                beyond year 9999).
        """
        if self._query is None:
            return set()
        moment = when if when.tzinfo is not None else when.astimezone()
        try:
            found = self._query.between(moment, moment + _TICK)
            out = set()
            for component in found:
                start, end = _local(component.start), _local(component.end)
                if start <= moment < end:
                    out.add(str(component["SUMMARY"]).strip().upper())
        except MemoryError:
            raise
        except Exception as exc:  # see parse_agenda: a problem of the file
            raise ValidationError(
                f"{self.source}: the agenda's events at {when.isoformat()} cannot be "
                f"computed: {clip(str(exc), 160)}"
            ) from None
        return out

    def propositions_at(self, when: dt.datetime) -> set[str]:
        """TIME_<action> for every action whose time it is."""
        return {f"TIME_{a}" for a in self.actions_at(when)}


def _local(value: dt.date | dt.datetime) -> dt.datetime:
    if not isinstance(value, dt.datetime):
        value = dt.datetime.combine(value, dt.time())
    return value if value.tzinfo is not None else value.astimezone()


def _is_action(component: Any) -> bool:
    return bool(ACTION.match(str(component.get("SUMMARY", "")).strip()))


def _only_actions(calendar: Any) -> Any:
    """A copy of the calendar without the events that name no action (they cannot matter)."""
    import icalendar

    kept = icalendar.Calendar()
    for key, value in calendar.items():
        kept[key] = value
    for component in calendar.subcomponents:
        if component.name != "VEVENT" or _is_action(component):
            kept.add_component(component)
    return kept


def _events(calendar: Any, source: str) -> list[Event]:
    """Every action's VEVENT, each checked whole: start, end, and its rules."""
    import recurring_ical_events

    events = []
    by_uid: dict[str, list[Any]] = {}
    for component in calendar.walk("VEVENT"):
        if _is_action(component):
            by_uid.setdefault(str(component.get("UID", "")), []).append(component)
    for uid, components in by_uid.items():
        for component in components:
            events.append(_event(component, uid, source))
        alone = _calendar_of(components)
        try:
            recurring_ical_events.of(alone)
        except (ValueError, OverflowError, TypeError) as exc:
            raise FileFormatError(
                f"{source}: {_name(components[0], uid)}: {clip(str(exc), 160)}"
            ) from None
    return events


def _calendar_of(components: Iterable[Any]) -> Any:
    import icalendar

    calendar = icalendar.Calendar()
    for component in components:
        calendar.add_component(component)
    return calendar


def _name(component: Any, uid: str) -> str:
    summary = clip(str(component.get("SUMMARY", "")).strip())
    return f"the event {summary!r}" + (f" (UID {clip(uid)})" if uid else "")


def _event(component: Any, uid: str, source: str) -> Event:
    name = _name(component, uid)
    for prop, problem in component.errors:
        raise FileFormatError(f"{source}: {name}: {prop} cannot be read: {clip(str(problem))}")
    if "DTSTART" not in component:
        raise FileFormatError(f"{source}: {name} has no DTSTART")
    start = component.decoded("DTSTART")
    if not isinstance(start, dt.date):
        raise FileFormatError(f"{source}: {name}: DTSTART must be a date or a time")
    try:
        if "DTEND" in component:
            end = component.decoded("DTEND")
        elif "DURATION" in component:
            length = component.decoded("DURATION")
            if not isinstance(length, dt.timedelta):
                raise FileFormatError(f"{source}: {name}: DURATION must be a duration")
            end = start + length
        elif isinstance(start, dt.datetime):
            end = start
        else:
            end = start + dt.timedelta(days=1)
        if not isinstance(end, dt.date):
            raise FileFormatError(f"{source}: {name}: DTEND must be a date or a time")
        if isinstance(start, dt.datetime) != isinstance(end, dt.datetime):
            raise FileFormatError(
                f"{source}: {name}: DTSTART and DTEND must both be dates or both times"
            )
        backwards = _local(end) < _local(start)
    except OverflowError:
        raise FileFormatError(f"{source}: {name} lies outside the years 1 to 9999") from None
    if backwards:
        raise FileFormatError(f"{source}: {name} ends before it starts")
    rules = component.get("RRULE", [])
    for rule in rules if isinstance(rules, list) else [rules]:
        for part in ("COUNT", "INTERVAL"):
            for value in rule.get(part, []):
                if not isinstance(value, int) or value < 1:
                    raise FileFormatError(
                        f"{source}: {name}: RRULE {part} must be a whole number >= 1, "
                        f"got {clip(str(value))}"
                    )
    recurring = "RRULE" in component or "RDATE" in component
    return Event(str(component["SUMMARY"]).strip().upper(), uid, start, end, recurring)


def _require_agenda(source: str) -> None:
    require(("agenda",), f"{source}: reading an agenda")


def parse_agenda(text: str, source: str = "<agenda>") -> Agenda:
    """An agenda from iCalendar text (see the module's documentation for the convention).

    Raises:
        MissingExtraError: the extra ``agenda`` is missing.
        FileFormatError: the text is not an iCalendar file, or an event cannot be read;
            the message names the source and the event.
    """
    _require_agenda(source)
    import icalendar

    if not text.lstrip().upper().startswith("BEGIN:VCALENDAR"):
        raise FileFormatError(
            f"{source}: not an iCalendar file (it must begin with BEGIN:VCALENDAR)"
        )
    try:
        calendars = icalendar.Calendar.from_ical(text, multiple=True)
    except MemoryError:
        raise
    except Exception as exc:  # see below: a problem of the file
        raise FileFormatError(
            f"{source}: not a valid iCalendar file: {clip(str(exc), 160)}"
        ) from None
    if len(calendars) != 1:
        raise FileFormatError(
            f"{source}: holds {len(calendars)} complete calendars (BEGIN:VCALENDAR to "
            "END:VCALENDAR, each BEGIN with its END); an agenda is one"
        )
    try:
        return Agenda(calendars[0], source)
    except (FileFormatError, MemoryError):
        raise
    except Exception as exc:
        # icalendar and recurring-ical-events raise many kinds of error on a malformed file
        # (ValueError, KeyError, their own InvalidCalendar, zoneinfo's errors...); each is a
        # problem of the file.
        raise FileFormatError(
            f"{source}: not a valid iCalendar file: {type(exc).__name__}: {clip(str(exc), 160)}"
        ) from None


def load_agenda(path: str | Path) -> Agenda:
    """Read an agenda from an ``.ics`` file.

    Raises:
        FileFormatError: unreadable, or not valid (the message names the file and the event).
    """
    _require_agenda(str(path))
    return parse_agenda(read_text(path), str(path))
