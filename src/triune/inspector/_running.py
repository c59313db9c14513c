"""How an inspected mind runs when its page says run: stepped at a speed, or in real time."""

from __future__ import annotations

from dataclasses import dataclass

from triune.inspector._tick_log import TICK


@dataclass(frozen=True)
class Running:
    """How the inspector runs its mind.

    Attributes:
        speed: Steps a second when the page says run (0: as fast as it goes).
        limit: Stop running after this many steps in all (``None``: no limit).
        real_time: Run the mind in real time (run starts it, pause stops it; no single steps
            and no speed): what happens is grouped into ticks of ``tick`` seconds, and the
            page goes back by tick and time.
        tick: The length of a tick in real time, in seconds.
    """

    speed: float = 10.0
    limit: int | None = None
    real_time: bool = False
    tick: float = TICK
