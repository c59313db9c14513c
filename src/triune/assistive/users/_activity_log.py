"""Real users: activity logs in the CASAS text format, as days of wants.

A CASAS log (the Aruba and Kyoto sets of Washington State University's CASAS project, among
others) has one sensor event a line::

    2010-11-04 08:03:50.209589 M003 ON Meal_Preparation begin
    2010-11-04 08:20:11.000000 M003 OFF Meal_Preparation end
    2010-11-04 09:01:02 T001 21.5

(date, time, sensor, value, and on some lines an activity that begins or ends). A mapping
file names the building's want each activity stands for, ``{"Meal_Preparation": "LUNCH",
...}``. Each day, midnight to midnight, is the sequence of mapped activities begun that day,
in time order: the wants of that day. Activities the mapping does not name (other residents'
labels among them, as Kyoto's ``R2_...``) are left out and counted; so are days with no
mapped activity. Lines are read one at a time, so a log of any length takes memory only for
its days' wants.
"""

from __future__ import annotations

import datetime as dt
import re
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from triune._files import parse_json, read_text
from triune._limits import brief, clip, value_kind
from triune.assistive.world import Building
from triune.errors import FileFormatError

MAX_LINE = 4_096
"""The longest line a log may have, in characters."""
LOG_ORDER = 3
"""How many wants back the log's in-sample ceiling looks (backing off to fewer)."""
_DATE = re.compile(r"\d{4}-\d{2}-\d{2}")
_TIME = re.compile(r"\d{1,2}:\d{2}:\d{2}(?:\.\d+)?")


def load_mapping(path: str | Path, building: Building) -> dict[str, str]:
    """A mapping file: each activity's name → the building's want it stands for.

    Raises:
        FileFormatError: not a JSON object of names to the building's actions; the message
            names the file and the activity.
    """
    source = str(path)
    data = parse_json(read_text(path), source)
    if not isinstance(data, Mapping) or not data:
        raise FileFormatError(
            f"{source}: must be a non-empty JSON object of activity → want, got {value_kind(data)}"
        )
    actions = set(building.actions())
    for activity, want in data.items():
        if not activity.strip() or any(c.isspace() for c in activity):
            raise FileFormatError(
                f"{source}: activity {brief(activity)}: a name without spaces, as the log has"
            )
        if not isinstance(want, str) or want not in actions:
            raise FileFormatError(
                f"{source}: activity {brief(activity)}: {value_kind(want)} is not a point of "
                f"interest of the building ({', '.join(sorted(actions))})"
            )
    return {str(k): str(v) for k, v in data.items()}


@dataclass
class ActivityLog:
    """A log's days of wants, and what was left out.

    Attributes:
        name: The log (its file's name).
        dates: Each day with a mapped activity, in order.
        wants: Each of those days' wants, in time order.
        unmapped: How often each activity the mapping does not name began.
        empty_days: Days the log has events on but no mapped activity begun.
        start: The room each day starts in.
        bci_accuracy: The simulated interface's accuracy.
    """

    name: str
    dates: list[dt.date]
    wants: list[list[str]]
    unmapped: Counter[str] = field(default_factory=Counter)
    empty_days: int = 0
    start: str = ""
    bci_accuracy: float = 0.9

    @property
    def wants_per_day(self) -> int:
        """The most wants a day of the log has."""
        return max((len(w) for w in self.wants), default=0)

    def day(self, day: int, rng: np.random.Generator) -> list[str]:
        """The wants of the log's ``day``-th day (from 1); ``rng`` is not drawn from."""
        return list(self.wants[day - 1])

    def odds(self, history: Sequence[str], day: int) -> Mapping[str, float]:
        """The in-sample ceiling: how often each want followed the longest context seen.

        Counted over the whole log (every day, this one's future included): the last
        :data:`LOG_ORDER` wants of ``history`` and the day's start, backing off to fewer.
        """
        tokens = (None, *history)
        for k in range(min(LOG_ORDER, len(tokens)), 0, -1):
            seen = self._followers(tuple(tokens[len(tokens) - k :]))
            if seen:
                total = sum(seen.values())
                return {w: n / total for w, n in seen.items()}
        every = Counter(w for day_wants in self.wants for w in day_wants)
        total = sum(every.values())
        return {w: n / total for w, n in every.items()}

    def _followers(self, context: tuple[str | None, ...]) -> Counter[str]:
        k = len(context)
        out: Counter[str] = Counter()
        for day_wants in self.wants:
            tokens: list[Any] = [None, *day_wants]
            for i in range(max(k, 1), len(tokens)):
                if tuple(tokens[i - k : i]) == context:
                    out[tokens[i]] += 1
        return out


def load_activity_log(
    path: str | Path,
    mapping: Mapping[str, str],
    building: Building,
    *,
    start: str | None = None,
    bci_accuracy: float = 0.9,
) -> ActivityLog:
    """Read a CASAS log (see the module's documentation) through ``mapping``.

    Raises:
        FileFormatError: a line that is not ``date time sensor value [activity begin|end]``,
            too long, not UTF-8, or a log with no mapped activity; the message names the file
            and the line.
    """
    source = str(path)
    begun: dict[dt.date, list[tuple[dt.time, str]]] = {}
    seen_days: set[dt.date] = set()
    unmapped: Counter[str] = Counter()
    try:
        with Path(path).open(encoding="utf-8", newline="") as file:
            for number, line in enumerate(file, 1):
                event = _event(line, source, number)
                if event is None:
                    continue
                date, time, activity = event
                seen_days.add(date)
                if activity is None:
                    continue
                if activity in mapping:
                    begun.setdefault(date, []).append((time, mapping[activity]))
                else:
                    unmapped[activity] += 1
    except OSError as exc:
        raise FileFormatError(f"{source}: cannot read the file: {exc.strerror or exc}") from exc
    except UnicodeDecodeError as exc:
        raise FileFormatError(f"{source}: is not UTF-8 text ({exc.reason})") from None
    if not begun:
        raise FileFormatError(
            f"{source}: no activity the mapping names begins in the log (mapped: "
            f"{clip(', '.join(sorted(mapping)))})"
        )
    dates = sorted(begun)
    wants = [[want for _, want in sorted(begun[d], key=lambda e: e[0])] for d in dates]
    room = start if start is not None else building.room_names[0]
    return ActivityLog(
        Path(path).name,
        dates,
        wants,
        unmapped,
        len(seen_days - set(dates)),
        room,
        bci_accuracy,
    )


def _event(line: str, source: str, number: int) -> tuple[dt.date, dt.time, str | None] | None:
    """A line's date, time and the activity it begins (``None``: none); blank: ``None``."""
    if len(line) > MAX_LINE:
        raise FileFormatError(f"{source}: line {number}: longer than {MAX_LINE:,} characters")
    fields = line.split()
    if not fields:
        return None
    where = f"{source}: line {number}"
    if len(fields) not in (4, 6):
        raise FileFormatError(
            f"{where}: expected 'date time sensor value [activity begin|end]', got "
            f"{len(fields)} fields"
        )
    date_text, time_text = fields[0], fields[1]
    try:
        if not _DATE.fullmatch(date_text):
            raise ValueError
        date = dt.date.fromisoformat(date_text)
    except ValueError:
        raise FileFormatError(f"{where}: the date {brief(date_text)} is not YYYY-MM-DD") from None
    try:
        if not _TIME.fullmatch(time_text):
            raise ValueError
        time = dt.time.fromisoformat(time_text.zfill(len(time_text) + (time_text[1] == ":")))
    except ValueError:
        raise FileFormatError(f"{where}: the time {brief(time_text)} is not HH:MM:SS") from None
    if len(fields) == 4:
        return date, time, None
    activity, mark = fields[4], fields[5]
    if mark not in ("begin", "end"):
        raise FileFormatError(
            f"{where}: an activity must be followed by begin or end, got {brief(mark)}"
        )
    return date, time, activity if mark == "begin" else None
