"""Simulated users' profiles: how accurately they select, and the routine their wants follow.

A profile file is JSON::

    {"version": 1, "name": "ana", "start": "ROOM3", "bci_accuracy": 0.9, "wants_per_day": 8,
     "transitions": {"START": {"COFFEE": 0.7, "WATER": 0.3},
                     "COFFEE": {"WATER": 0.6, "RADIO": 0.4},
                     "WATER": {"COFFEE": 1.0},
                     "WATER>COFFEE": {"RADIO": 0.9, "OJ": 0.1}},
     "agenda": "ana.ics"}

Each day the user has ``wants_per_day`` wants. The first follows the row ``START``; each next
one follows the row whose key is the longest end of the day's previous wants, most recent
last, joined by ``>`` (``START`` is not part of that history). Every want that can occur has
a row of its own, so some key always matches. ``phases`` instead of ``transitions`` changes
the routine on given days: ``[{"from_day": 1, "transitions": {...}}, {"from_day": 16, ...}]``.
``agenda`` is an iCalendar file, relative to the profile. Everything is checked whole before
anything is built: an error names the file and the field.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from triune._checks import is_number, is_whole
from triune._files import parse_json, read_text
from triune._limits import brief, clip, value_kind
from triune.assistive.agent import START
from triune.assistive.world import Building
from triune.errors import FileFormatError, ValidationError

PROFILE_VERSION = 1
"""The version of the profile format this triune reads."""
TOP_KEYS = (
    "version",
    "name",
    "start",
    "bci_accuracy",
    "wants_per_day",
    "transitions",
    "phases",
    "agenda",
)
PHASE_KEYS = ("from_day", "transitions")
"""The key of the row that gives a day's first want."""
MAX_WANTS = 1_000
"""The most wants a day may have."""
MAX_DAYS = 100_000
"""The latest day a phase may start on."""
SUM_TOLERANCE = 1e-9
"""How far a row's probabilities may sum from 1."""


@dataclass(frozen=True)
class Phase:
    """A routine, from a day on: each history key (wants, most recent last) → next-want odds.

    The key ``()`` is the row ``START``.
    """

    from_day: int
    rows: Mapping[tuple[str, ...], Mapping[str, float]]

    def row(self, history: Sequence[str]) -> tuple[tuple[str, ...], Mapping[str, float]]:
        """The row for ``history``: the longest key that matches its end (``START`` if empty)."""
        if not history:
            return (), self.rows[()]
        for length in range(len(history), 0, -1):
            key = tuple(history[-length:])
            if key in self.rows:
                return key, self.rows[key]
        raise KeyError(history[-1])  # a checked profile has a row for every want


class SimulatedUser(Protocol):
    """What a simulation reads of a user: a profile, or a real activity log."""

    @property
    def name(self) -> str: ...

    @property
    def start(self) -> str: ...

    @property
    def bci_accuracy(self) -> float: ...

    def day(self, day: int, rng: np.random.Generator) -> list[str]:
        """The wants of ``day`` (from 1)."""
        ...

    def odds(self, history: Sequence[str], day: int) -> Mapping[str, float]:
        """The odds of each next want after ``history`` on ``day`` (for the ceiling)."""
        ...


@dataclass(frozen=True)
class UserProfile:
    """A simulated user.

    Attributes:
        name: Who.
        start: The room each day starts in.
        bci_accuracy: The probability that a selection (or a cancel) is what the user meant.
        wants_per_day: How many wants a day has.
        phases: The routines, by the day each starts on (the first on day 1).
        agenda: The agenda file, if the profile names one.
        source: The file it was read from.
    """

    name: str
    start: str
    bci_accuracy: float
    wants_per_day: int
    phases: tuple[Phase, ...]
    agenda: Path | None = None
    source: str = "<profile>"

    def phase(self, day: int) -> Phase:
        """The routine of ``day`` (from 1): the last phase that has started."""
        current = self.phases[0]
        for phase in self.phases:
            if phase.from_day <= day:
                current = phase
        return current

    def odds(self, history: Sequence[str], day: int) -> Mapping[str, float]:
        """The odds of each next want after ``history`` (that day's wants so far) on ``day``."""
        return self.phase(day).row(history)[1]

    def next_want(self, history: Sequence[str], day: int, rng: np.random.Generator) -> str:
        """Draw the next want after ``history`` on ``day``."""
        row = self.odds(history, day)
        wants = list(row)
        return wants[int(rng.choice(len(wants), p=np.asarray([row[w] for w in wants])))]

    def day(self, day: int, rng: np.random.Generator) -> list[str]:
        """Draw a whole day's wants."""
        wants: list[str] = []
        for _ in range(self.wants_per_day):
            wants.append(self.next_want(wants, day, rng))
        return wants


def load_profile(path: str | Path, building: Building) -> UserProfile:
    """Load and check a profile file against ``building``.

    Raises:
        FileFormatError: the file cannot be read or parsed, or breaks a rule; the message
            names the file and the field.
    """
    source = str(path)
    return parse_profile(parse_json(read_text(path), source), building, source, Path(path).parent)


SHIPPED_PROFILES = ("first-order", "two-history", "routine-change")
"""The profiles that come with triune: a first-order routine, one whose wants depend on the two
wants before, and one whose routine changes on day 16."""


def shipped_profile(name: str, building: Building) -> UserProfile:
    """One of :data:`SHIPPED_PROFILES`, checked against ``building``.

    Raises:
        ValidationError: an unknown name.
    """
    if name not in SHIPPED_PROFILES:
        raise ValidationError(
            f"user profile: no shipped profile {brief(name)}; "
            f"shipped: {', '.join(SHIPPED_PROFILES)}"
        )
    source = f"users/{name}.json"
    text = resources.files("triune.data").joinpath(source).read_text("utf-8")
    return parse_profile(parse_json(text, source), building, source)


def parse_profile(
    data: Any, building: Building, source: str = "<profile>", folder: Path | None = None
) -> UserProfile:
    """Check parsed profile data against ``building`` (see the module's documentation).

    Args:
        data: The parsed JSON.
        building: The building whose rooms and points of interest the profile names.
        source: Named in errors.
        folder: What a relative ``agenda`` path is relative to.
    """
    fail = _Fail(source)
    if not isinstance(data, Mapping):
        raise fail("the file", f"must be a JSON object, got {value_kind(data)}")
    for key in data:
        if key not in TOP_KEYS:
            raise fail("the file", f"unknown key {brief(key)}; allowed: {', '.join(TOP_KEYS)}")
    version = data.get("version", PROFILE_VERSION)
    if not is_whole(version) or version < 1:
        raise fail("field 'version'", f"must be a whole number >= 1, got {value_kind(version)}")
    if version > PROFILE_VERSION:
        raise fail(
            "field 'version'",
            f"profile version {version} is newer than this triune reads ({PROFILE_VERSION})",
        )
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not name.strip():
        raise fail("field 'name'", f"must be a non-empty text, got {value_kind(name)}")
    start = data.get("start")
    if start not in building.room_names:
        rooms = ", ".join(building.room_names)
        raise fail(
            "field 'start'", f"must be a room of the building ({rooms}), got {value_kind(start)}"
        )
    accuracy = data.get("bci_accuracy")
    if not is_number(accuracy) or not 0.0 < accuracy <= 1.0:
        raise fail(
            "field 'bci_accuracy'", f"must be a probability in (0, 1], got {value_kind(accuracy)}"
        )
    wants = data.get("wants_per_day")
    if not is_whole(wants) or not 1 <= wants <= MAX_WANTS:
        raise fail(
            "field 'wants_per_day'",
            f"must be a whole number from 1 to {MAX_WANTS}, got {value_kind(wants)}",
        )
    phases = _phases(fail, data, building)
    agenda = _agenda(fail, data.get("agenda"), folder)
    return UserProfile(str(name), str(start), float(accuracy), int(wants), phases, agenda, source)


class _Fail:
    def __init__(self, source: str) -> None:
        self.source = source

    def __call__(self, where: str, problem: str) -> FileFormatError:
        return FileFormatError(f"{self.source}: {where}: {problem}")


def _phases(fail: _Fail, data: Mapping[str, Any], building: Building) -> tuple[Phase, ...]:
    if ("transitions" in data) == ("phases" in data):
        raise fail("the file", "needs exactly one of 'transitions' and 'phases'")
    if "transitions" in data:
        return (Phase(1, _rows(fail, data["transitions"], "field 'transitions'", building)),)
    raw = data["phases"]
    if not isinstance(raw, list) or not raw:
        raise fail("field 'phases'", f"must be a non-empty list, got {value_kind(raw)}")
    phases: list[Phase] = []
    for i, entry in enumerate(raw):
        where = f"phases[{i}]"
        if not isinstance(entry, Mapping):
            raise fail(where, f"must be an object, got {value_kind(entry)}")
        for key in entry:
            if key not in PHASE_KEYS:
                raise fail(where, f"unknown key {brief(key)}; allowed: {', '.join(PHASE_KEYS)}")
        day = entry.get("from_day")
        first = 1 if i == 0 else phases[-1].from_day + 1
        if not is_whole(day) or not first <= day <= MAX_DAYS or (i == 0 and day != 1):
            rule = "1 (the first phase starts the first day)" if i == 0 else (
                f"a whole number from {first} to {MAX_DAYS} (after the phase before)"
            )  # fmt: skip
            raise fail(f"{where}: field 'from_day'", f"must be {rule}, got {value_kind(day)}")
        transitions = entry.get("transitions")
        rows = _rows(fail, transitions, f"{where}: field 'transitions'", building)
        phases.append(Phase(int(day), rows))
    return tuple(phases)


def _rows(
    fail: _Fail, value: Any, where: str, building: Building
) -> dict[tuple[str, ...], dict[str, float]]:
    if not isinstance(value, Mapping) or not value:
        raise fail(where, f"must be a non-empty object of rows, got {value_kind(value)}")
    actions = set(building.actions())
    rows: dict[tuple[str, ...], dict[str, float]] = {}
    for key, row in value.items():
        at = f"{where}: row {brief(key)}"
        if not isinstance(key, str) or not key.strip():
            raise fail(
                where, f"a row's key must be START or wants joined by '>', got {value_kind(key)}"
            )
        history = () if key == START else tuple(key.split(">"))
        for want in history:
            if want not in actions:
                raise fail(
                    at, f"{brief(want)} in the key is not a point of interest of the building"
                )
        if not isinstance(row, Mapping) or not row:
            raise fail(
                at, f"must be a non-empty object of wants and probabilities, got {value_kind(row)}"
            )
        odds = {}
        for want, p in row.items():
            if want not in actions:
                raise fail(at, f"{brief(want)} is not a point of interest of the building")
            if not is_number(p) or not 0.0 <= p <= 1.0:
                raise fail(
                    at, f"the probability of {clip(want)} must be in [0, 1], got {value_kind(p)}"
                )
            odds[want] = float(p)
        total = math.fsum(odds.values())
        if abs(total - 1.0) > SUM_TOLERANCE:
            raise fail(at, f"the probabilities sum to {total:g}, not 1")
        rows[history] = {w: p for w, p in odds.items() if p > 0.0}
    if () not in rows:
        raise fail(where, "has no row START (a day's first want)")
    possible = {w for row in rows.values() for w in row}
    missing = sorted(w for w in possible if (w,) not in rows)
    if missing:
        raise fail(
            where,
            f"{', '.join(missing)} can occur but has no row of its own, so no key would match "
            "the history after it",
        )
    return rows


def _agenda(fail: _Fail, value: Any, folder: Path | None) -> Path | None:
    if value is None:
        return None
    if not isinstance(value, str) or not value.strip():
        raise fail("field 'agenda'", f"must be a path to an .ics file, got {value_kind(value)}")
    path = Path(value)
    if not path.is_absolute() and folder is not None:
        path = folder / path
    try:
        found = path.is_file()
    except (OSError, ValueError):  # a name too long, or with a NUL in it
        found = False
    if not found:
        raise fail("field 'agenda'", f"no file {brief(str(path))}")
    return path
