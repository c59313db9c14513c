"""Where a simulated user is before a want: what every helper of simulated users is asked with."""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass


@dataclass(frozen=True)
class Moment:
    """Where a simulated user is before a want.

    Attributes:
        day: The day, from 1.
        index: The want's place in the day, from 0.
        room: The user's room.
        time: The time of day (08:00 for the first want, an hour later for each next).
        history: The day's wants so far, most recent last.
        want: What the user is about to want: only the oracle reads it.
    """

    day: int
    index: int
    room: str
    time: dt.datetime
    history: tuple[str, ...]
    want: str
