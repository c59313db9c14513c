"""Days of a simulated user with an agent: wants, suggestions, the screen and its costs.

Each day starts at 08:00 in the profile's start room; each want takes an hour. Before each
want the agent suggests (or not). A suggestion that is the want is accepted (one "Accept
Suggestion") and the wheelchair takes the user to the nearest room where it can be done; a
wrong one costs nothing but is not taken: the user goes through "Go to" (the nearest room
that offers the want, if this one does not) and "Do". Every selection is a brain–computer
interface's (:class:`~triune.assistive.users.BciUser`): right with the profile's accuracy.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from triune._checks import whole
from triune._seeding import derive_rng
from triune.assistive.agent import Moment
from triune.assistive.screen import MenuScreen
from triune.assistive.users._bci import BciUser
from triune.assistive.users._profile import SimulatedUser
from triune.assistive.users._user_agents import UserAgent
from triune.assistive.world import Building

DAY_START = dt.time(8, 0)
"""When a simulated day's first want comes."""
FIRST_DAY = dt.date(2026, 1, 5)
"""The calendar date of day 1 (a Monday), for the agenda."""
LAST_DAYS = 7
"""The days the summary's last accept rate is over."""


@dataclass(frozen=True)
class Day:
    """One simulated day: counts of wants, accepted suggestions, interactions and errors.

    ``periods`` is the sweep periods waited, on a screen in automatic sweep mode (else None);
    ``suggested`` the suggestions shown (``suggested`` − ``accepted`` were wrong).
    """

    day: int
    wants: int
    accepted: int
    interactions: int
    errors: int
    periods: int | None = None
    suggested: int = 0

    @property
    def wrong(self) -> int:
        """The wrong suggestions shown."""
        return self.suggested - self.accepted

    def to_json(self) -> dict[str, int]:
        """The day as ``triune assistive simulate --json`` prints it."""
        out = {
            "day": self.day,
            "wants": self.wants,
            "accepted": self.accepted,
            "interactions": self.interactions,
            "errors": self.errors,
            "suggested": self.suggested,
        }
        if self.periods is not None:
            out["periods"] = self.periods
        return out


class _Place:
    """What the screen sees of the world: the room's actions, the other rooms, a suggestion."""

    def __init__(self, building: Building, room: str, suggestion: str | None) -> None:
        self.building = building
        self.room = room
        self._suggestion = suggestion

    def actions_here(self) -> list[str]:
        return list(self.building.room(self.room).pois)

    def destinations(self) -> list[str]:
        return [r for r in self.building.room_names if r != self.room]

    def suggestion(self) -> str | None:
        return self._suggestion


def place_for(building: Building, room: str, suggestion: str | None) -> _Place:
    """What the screen sees in ``room`` with ``suggestion`` on it (for :class:`MenuScreen`)."""
    return _Place(building, room, suggestion)


def simulate_days(
    profile: SimulatedUser,
    building: Building,
    agent: UserAgent,
    days: int,
    seed: int = 0,
    *,
    sweep: bool = False,
) -> list[Day]:
    """Simulate ``days`` days of ``profile`` with ``agent``; the agent keeps what it learns.

    The user's wants and the interface's errors are drawn from ``seed`` apart, so that every
    agent meets the same wants on the same seed. With ``sweep`` the screen is in automatic
    sweep mode: the user waits for the box instead of moving it, and each day counts the
    periods waited.
    """
    days = whole(days, "simulation", "days", minimum=1)
    wants_rng = derive_rng(seed, "assistive-user", profile.name, "wants")
    bci = BciUser(profile.bci_accuracy, derive_rng(seed, "assistive-user", profile.name, "bci"))
    out = []
    for day in range(1, days + 1):
        wants = profile.day(day, wants_rng)
        out.append(_one_day(profile, building, agent, bci, day, wants, sweep))
    return out


def _one_day(
    profile: SimulatedUser,
    building: Building,
    agent: UserAgent,
    bci: BciUser,
    day: int,
    wants: Sequence[str],
    sweep: bool,
) -> Day:
    room = profile.start
    accepted = interactions = periods = suggested = 0
    errors_before = bci.errors
    date = FIRST_DAY + dt.timedelta(days=day - 1)
    for index, want in enumerate(wants):
        time = dt.datetime.combine(date, DAY_START) + dt.timedelta(hours=index)
        moment = Moment(day, index, room, time, tuple(wants[:index]), want)
        suggestion = agent.suggest(moment)
        place = _Place(building, room, suggestion)
        screen = MenuScreen(place, sweep=sweep)
        taken = suggestion == want
        there = room if want in building.room(room).pois else _nearest(building, room, want)
        if taken:
            bci.choose(screen, ["ACCEPT_SUGGESTION"])
        elif there != room:
            bci.choose(screen, ["GO_TO", there])
        room = place.room = there  # the wheelchair goes there
        if not taken:
            bci.choose(screen, ["DO", want])
        interactions += screen.interactions
        periods += screen.periods
        accepted += taken
        suggested += suggestion is not None
        agent.observe(moment, want, taken)
    errors = bci.errors - errors_before
    periods_waited = periods if sweep else None
    return Day(day, len(wants), accepted, interactions, errors, periods_waited, suggested)


def _nearest(building: Building, room: str, want: str) -> str:
    found = building.nearest_offering(room, [want])
    assert found is not None  # a checked profile wants only what some room offers
    return found


def summary(agent: str, days: Sequence[Day]) -> dict[str, Any]:
    """The last line of ``simulate --json``: the rates over every day and the last seven."""
    wants = sum(d.wants for d in days)
    last = days[-LAST_DAYS:]
    return {
        "agent": agent,
        "days": len(days),
        "accept_rate": sum(d.accepted for d in days) / wants,
        "interactions_per_want": sum(d.interactions for d in days) / wants,
        "accept_rate_last_7_days": sum(d.accepted for d in last) / sum(d.wants for d in last),
    }
