"""Stepped mode: the mind run one cognitive cycle at a time, every codelet in turn."""

from __future__ import annotations

from typing import TYPE_CHECKING

from triune._checks import whole
from triune.core._codelet import Codelet
from triune.core._coderack import Coderack
from triune.core._events import StepBegun, StepEnded
from triune.core._real_time import RealTimeScheduler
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
        coderack: The mind's codelets.
        real_time: The mind's other scheduler (stepping is refused while it runs).
    """

    def __init__(self, mind: Mind, coderack: Coderack, real_time: RealTimeScheduler) -> None:
        self.mind = mind
        self._rack = coderack
        self._real_time = real_time
        self.step_count = 0
        """How many cycles have run (a restored mind takes up its saved count)."""

    def step(self) -> int:
        """Run one cycle and return its number (1 for the first).

        Raises:
            StateError: the mind is running in real time.
        """
        if self._real_time.running:
            raise StateError("the mind is running in real time; stop() it before stepping")
        mind = self.mind
        self.step_count += 1
        step = self.step_count
        events = mind.events
        if not events.active:
            turn = Codelet.take_turn
            for c in self._rack.order:
                turn(c, mind, step)
            return step
        events.publish(StepBegun, step)
        turn = Codelet.take_observed_turn if mind.observed_turns else Codelet.take_turn
        for c in self._rack.order:
            turn(c, mind, step)
        events.publish(StepEnded, step)
        return step

    def run(self, steps: int) -> None:
        """Run ``steps`` cycles.

        Raises:
            ValidationError: ``steps`` is not a non-negative integer.
            StateError: the mind is running in real time.
        """
        step = self.step
        for _ in range(whole(steps, "mind.run", "steps")):
            step()
