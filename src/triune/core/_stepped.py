"""Stepped mode: the mind run one cognitive cycle at a time, every codelet in turn."""

from __future__ import annotations

import time
from collections.abc import Callable
from itertools import chain, repeat
from operator import sub
from typing import TYPE_CHECKING

from triune._checks import whole
from triune.core._codelet import Codelet
from triune.core._coderack import Coderack
from triune.core._events import StepBegun, StepEnded, TurnsTaken
from triune.core._memory import Memory
from triune.core._real_time import RealTimeScheduler
from triune.core._turn import NOT_HERE, Outcome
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
        turn_writes: The list each memory appends itself to when written, while someone
            wants :class:`~triune.core.TurnsTaken` (the mind registers its ``append``).
    """

    def __init__(
        self,
        mind: Mind,
        coderack: Coderack,
        real_time: RealTimeScheduler,
        turn_writes: list[Memory],
    ) -> None:
        self.mind = mind
        self._rack = coderack
        self._real_time = real_time
        self._turn_writes = turn_writes
        self.step_count = 0
        """How many cycles have run (a restored mind takes up its saved count)."""

    def step(self) -> int:
        """Run one cycle and return its number (1 for the first).

        Writes to a store that sends them elsewhere go out together when the cycle ends
        (:meth:`~triune.core.MemoryStore.batch`).

        Raises:
            StateError: the mind is running in real time.
            StoreError: the store could not send the cycle's writes.
        """
        if self._real_time.running:
            raise StateError("the mind is running in real time; stop() it before stepping")
        mind = self.mind
        self.step_count += 1
        step = self.step_count
        store = mind.raw_memory
        if store.batches:
            with store.batch(hold_remote=True):
                observed = self._cycle(mind, step)
        else:
            observed = self._cycle(mind, step)
        if observed:
            mind.events.publish(StepEnded, step)
        return step

    def _cycle(self, mind: Mind, step: int) -> bool:
        """Every codelet's turn; whether the mind's events were published (StepBegun)."""
        events = mind.events
        if not events.active:
            turn = Codelet.take_turn
            for c in self._rack.order:
                turn(c, mind, step)
            return False
        events.publish(StepBegun, step)
        turn = Codelet.take_observed_turn if mind.observed_turns else Codelet.take_turn
        if mind.summarized_turns:
            self._summarized(turn, step)
        else:
            for c in self._rack.order:
                turn(c, mind, step)
        return True

    def _summarized(self, turn: Callable[[Codelet, Mind, int], Outcome], step: int) -> None:
        """Every codelet's turn, timed and with the memories it wrote, then one digest of them.

        What ``turn_writes`` gained during a turn, that turn wrote.
        """
        mind = self.mind
        written = self._turn_writes
        outside = len(written)
        order, names = self._rack.order, self._rack.names
        outcomes: list[Outcome] = []
        ends: list[float] = []
        counts: list[int] = []
        add_outcome, add_end, add_count = outcomes.append, ends.append, counts.append
        clock = time.perf_counter
        start = clock()
        for c in order:
            add_outcome(turn(c, mind, step))
            add_end(clock())
            add_count(len(written))
        # Each turn's writes, and how long it took, as differences of what was noted after
        # each turn: worked out by map and chain, not a loop of the interpreter's.
        wrote = map(sub, counts, [outside, *counts[:-1]])
        writers = tuple(
            chain(repeat(None, outside), chain.from_iterable(map(repeat, names, wrote)))
        )
        seconds = list(map(sub, ends, [start, *ends[:-1]]))
        memories = Memory.names_of(written)
        written.clear()
        if NOT_HERE in outcomes:  # removed earlier in the cycle: no turn to report
            here = [i for i, o in enumerate(outcomes) if o is not NOT_HERE]
            order = tuple(order[i] for i in here)
            names = tuple(names[i] for i in here)
            outcomes = [outcomes[i] for i in here]
            seconds = [seconds[i] for i in here]
        activations, thresholds = Codelet.levels_of(order)
        mind.events.publish(
            TurnsTaken,
            step,
            codelets=names,
            outcomes=tuple(outcomes),
            seconds=tuple(seconds),
            activations=activations,
            thresholds=thresholds,
            written=memories,
            writers=writers,
        )

    def run(self, steps: int) -> None:
        """Run ``steps`` cycles.

        Raises:
            ValidationError: ``steps`` is not a non-negative integer.
            StateError: the mind is running in real time.
        """
        step = self.step
        for _ in range(whole(steps, "mind.run", "steps")):
            step()
