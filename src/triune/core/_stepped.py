"""Stepped mode: the mind run one cognitive cycle at a time, every codelet in turn."""

from __future__ import annotations

import time
from collections.abc import Callable
from functools import partial
from itertools import chain, repeat
from operator import getitem, sub
from typing import cast

from triune._checks import whole
from triune.core._codelet import Codelet
from triune.core._coderack import Coderack
from triune.core._events import StepBegun, StepEnded, TurnsTaken
from triune.core._host import MindHost
from triune.core._memory import Memory
from triune.core._memory_object import Clock
from triune.core._observation import Observation
from triune.core._observed_turn import take_observed_turn
from triune.core._real_time import RealTimeScheduler
from triune.core._turn import NOT_HERE, Outcome
from triune.errors import StateError


class SteppedScheduler:
    """Runs a mind's cognitive cycles, one at a time, in the calling thread.

    In a cycle each codelet of the coderack takes its turn in insertion order, and sees the
    writes of the codelets before it. Codelets inserted or removed during a cycle take part
    from the next one. The cycle number is the mind's clock.

    Args:
        mind: The mind it runs.
        coderack: The mind's codelets.
        real_time: The mind's other scheduler (stepping is refused while it runs).
        observation: What the mind's event subscribers want (which turns to run, and the
            memories written during a summarized cycle).
    """

    def __init__(
        self,
        mind: MindHost,
        coderack: Coderack,
        real_time: RealTimeScheduler,
        observation: Observation,
    ) -> None:
        self.mind = mind
        self._rack = coderack
        self._real_time = real_time
        self._observation = observation
        self._turn_writes = observation.turn_writes
        self._store = mind.raw_memory
        self._count = 0
        self._now = [0.0]
        self.clock = cast(Clock, partial(getitem, self._now, 0))
        """The cycle number as a float: the clock of a stepped mind's memories (a C call)."""

    @property
    def step_count(self) -> int:
        """How many cycles have run (a restored mind takes up its saved count)."""
        return self._count

    @step_count.setter
    def step_count(self, count: int) -> None:
        self._count = count
        self._now[0] = float(count)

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
        self._count = step = self._count + 1
        self._now[0] = float(step)
        store = self._store
        if not (store.batches or mind.events.active):  # the commonest cycle, as plain as it gets
            Codelet.take_turns(self._rack.order, mind, step)
            return step
        if store.batches:
            with store.batch(hold_remote=True):
                observed = self._cycle(mind, step)
        else:
            observed = self._cycle(mind, step)
        if observed:
            mind.events.publish(StepEnded, step)
        return step

    def _cycle(self, mind: MindHost, step: int) -> bool:
        """Every codelet's turn; whether the mind's events were published (StepBegun)."""
        events = mind.events
        if not events.active:
            Codelet.take_turns(self._rack.order, mind, step)
            return False
        events.publish(StepBegun, step)
        observed = self._observation.observed_turns
        if self._observation.summarized_turns:
            self._summarized(take_observed_turn if observed else None, step)
        else:
            turn = take_observed_turn if observed else Codelet.take_turn
            for c in self._rack.order:
                turn(c, mind, step)
        return True

    def _summarized(
        self, turn: Callable[[Codelet, MindHost, int], Outcome] | None, step: int
    ) -> None:
        """Every codelet's turn, timed and with the memories it wrote, then one digest of them.

        ``turn`` takes each turn (``None``: the plain turn, with no event per turn). What
        ``turn_writes`` gained during a turn, that turn wrote.
        """
        mind = self.mind
        written = self._turn_writes
        outside = len(written)
        order, names = self._rack.order, self._rack.names
        clock = time.perf_counter
        start = clock()
        if turn is None:  # no event per turn: the commonest turn taken inside the loop
            outcomes, ends, counts = Codelet.take_timed_turns(order, mind, step, written, clock)
        else:
            outcomes, ends, counts = [], [], []
            for c in order:
                outcomes.append(turn(c, mind, step))
                ends.append(clock())
                counts.append(len(written))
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
        count = whole(steps, "mind.run", "steps")
        mind, rack, now, store = self.mind, self._rack, self._now, self._store
        events, real_time, take_turns = mind.events, self._real_time, Codelet.take_turns
        for _ in range(count):
            if real_time.running or store.batches or events.active:
                self.step()
            else:  # step()'s commonest cycle, without its call
                self._count = step = self._count + 1
                now[0] += 1.0  # exact: the count as a float, to 2**53
                take_turns(rack.order, mind, step)
