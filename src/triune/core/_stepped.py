"""Stepped mode: the mind run one cognitive cycle at a time, every codelet in turn."""

from __future__ import annotations

from typing import TYPE_CHECKING

from triune.core._codelet import Codelet
from triune.core._events import StepBegun, StepEnded
from triune.errors import StateError

if TYPE_CHECKING:
    from triune.core._mind import Mind


class SteppedScheduler:
    """Runs a mind's cognitive cycles, one at a time, in the calling thread.

    In a cycle each codelet of the coderack takes its turn in insertion order, and sees the
    writes of the codelets before it. Codelets inserted or removed during a cycle take part
    from the next one. The cycle number is the mind's clock.

    Args:
        mind: The mind it runs.
    """

    def __init__(self, mind: Mind) -> None:
        self.mind = mind
        self.step_count = 0
        """How many cycles have run (a restored mind takes up its saved count)."""

    def step(self) -> int:
        """Run one cycle and return its number (1 for the first).

        Raises:
            StateError: the mind is running in real time.
        """
        mind = self.mind
        if mind.is_running:
            raise StateError("the mind is running in real time; stop() it before stepping")
        self.step_count += 1
        step = self.step_count
        events = mind.events
        if events.active:
            events.publish(StepBegun, step)
            for c in mind.coderack:
                c.take_observed_turn(mind, step)
            events.publish(StepEnded, step)
        else:
            turn = Codelet.take_turn
            for c in mind.coderack:
                turn(c, mind, step)
        return step
