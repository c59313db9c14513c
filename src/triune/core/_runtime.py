"""A mind's running part: its store and coderack, run by its schedulers, with its events."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Self

from triune._checks import whole
from triune.core._codelet import Codelet
from triune.core._coderack import Coderack
from triune.core._event_bus import EventBus
from triune.core._failure import CodeletFailure, FailureLog, Phase
from triune.core._memory import Memory
from triune.core._memory_object import Clock
from triune.core._observation import Observation
from triune.core._real_time import RealTimeScheduler
from triune.core._stepped import SteppedScheduler
from triune.core._store import InProcessStore, MemoryStore
from triune.core._turn import TurnTaker


class MindRuntime:
    """What runs a mind: its store and coderack, its two schedulers, its events and failures.

    :class:`~triune.core.Mind` is one, with the means to build it (memories, codelets and
    groups); everything here is what its codelets and schedulers see of it
    (:class:`~triune.core.MindHost`).

    Args:
        seed: Seeds every generator of the mind; ``None`` draws fresh entropy.
        store: Where memories live; in process by default.
        error_log: How many failures :attr:`errors` keeps (the oldest go first).
    """

    def __init__(
        self,
        seed: int | None = 0,
        *,
        store: MemoryStore | None = None,
        error_log: int = 1000,
    ) -> None:
        if seed is not None:
            seed = whole(seed, "mind", "seed (or None)")
        error_log = whole(error_log, "mind", "error_log", 1)
        self._seed = seed
        self._store = store if store is not None else InProcessStore()
        self._rack = Coderack()
        self._writer = threading.local()
        self.events = EventBus(on_change=self._observe)
        """What happens in the mind, as events: ``mind.events.subscribe(callback)``."""
        self._observation = Observation(self.events, self._event_step, self._writer)
        self._real_time = RealTimeScheduler(self, self._observation)
        self._stepper = SteppedScheduler(self, self._rack, self._real_time, self._observation)
        self._failures = FailureLog(error_log)
        self._lock = threading.RLock()
        self._clock: Clock = self._stepper.clock
        """What the memories' writes are stamped with: the cycle, or time in real time."""

    @property
    def seed(self) -> int | None:
        """The seed every generator of the mind derives from."""
        return self._seed

    @property
    def observed_turns(self) -> bool:
        """Whether some subscriber wants turn or write events.

        The schedulers then run the observed turns (nothing else costs anything until someone
        wants it).
        """
        return self._observation.observed_turns

    @property
    def summarized_turns(self) -> bool:
        """Whether some subscriber wants :class:`~triune.core.TurnsTaken`.

        The stepped scheduler then times each turn and notes the memories it writes.
        """
        return self._observation.summarized_turns

    # -- running: stepped cycles (SteppedScheduler) and real time (RealTimeScheduler) -------

    @property
    def step_count(self) -> int:
        """How many cognitive cycles have run in stepped mode."""
        return self._stepper.step_count

    @property
    def is_running(self) -> bool:
        """Whether the mind is in real-time mode."""
        return self._real_time.running

    @property
    def mode(self) -> str:
        """``"stepped"`` or ``"real_time"``."""
        return "real_time" if self._real_time.running else "stepped"

    def now(self) -> float:
        """The mind's clock: the cycle number in stepped mode, epoch seconds in real time."""
        return self._clock()

    def step(self) -> int:
        """Run one cognitive cycle and return its number (1 for the first).

        Raises:
            StateError: the mind is running in real time.
        """
        return self._stepper.step()

    def run(self, steps: int) -> None:
        """Run ``steps`` cognitive cycles.

        Raises:
            ValidationError: ``steps`` is not a non-negative integer.
            StateError: the mind is running in real time.
        """
        self._stepper.run(steps)

    def start(self) -> None:
        """Start real-time mode: every codelet runs in its own thread at its own period.

        Raises:
            StateError: already running, or a codelet is still inside a run that outlasted
                the last :meth:`stop` (starting now would run it twice at once).
        """
        with self._lock:
            self._use_clock(time.time)
            try:
                self._real_time.start(self._rack.order)
            except BaseException:
                self._use_clock(self._stepper.clock)
                raise
        self._observe()  # a digest is of stepped cycles: in real time, no write is noted for one

    def stop(self, timeout: float = 1.0) -> None:
        """Stop real-time mode and join every codelet thread, within ``timeout`` seconds.

        Stopping a mind that is not running only waits for the codelets an earlier stop gave
        up on (see :meth:`start`).

        Raises:
            StopTimeoutError: some codelets were still inside a run when the time
                was up (they stop when that run returns); the mind is stopped anyway.
        """
        try:
            self._real_time.stop(timeout)
        finally:
            with self._lock:
                self._use_clock(self._stepper.clock)
            self._observe()

    @contextmanager
    def running(self, timeout: float = 1.0) -> Iterator[Self]:
        """Run in real time for the duration of a ``with`` block."""
        self.start()
        try:
            yield self
        finally:
            self.stop(timeout)

    # -- failures (FailureLog) --------------------------------------------------------------

    @property
    def errors(self) -> tuple[CodeletFailure, ...]:
        """The recorded failures, oldest first (at most ``error_log`` of them)."""
        return self._failures.entries

    @property
    def failure_count(self) -> int:
        """How many failures were recorded in all (including those the log dropped)."""
        return self._failures.count

    def record_failure(
        self, codelet: TurnTaker, phase: Phase, exc: BaseException, step: int | None
    ) -> CodeletFailure:
        """Record what ``codelet`` raised (a scheduler calls this), on the log and the codelet.

        Args:
            codelet: The codelet that raised.
            phase: Where: ``"calculate_activation"`` or ``"proc"``.
            exc: What it raised.
            step: The cycle, in stepped mode; ``None`` in real time.

        Returns:
            The failure recorded.
        """
        first = codelet.error_count == 0
        failure = self._failures.record(codelet.name, phase, exc, step, first=first)
        codelet.note_failure(failure)
        return failure

    def clear_errors(self) -> None:
        """Empty the failure log (codelets keep their counts and last error)."""
        self._failures.clear()

    # -- memories -------------------------------------------------------------------------------

    @property
    def raw_memory(self) -> MemoryStore:
        """The store holding every memory of the mind."""
        return self._store

    def memory(self, name: str) -> Memory:
        """Return the memory called ``name``.

        Raises:
            WiringError: there is none; the message lists the memories.
        """
        return self._store.memory(name)

    @property
    def memories(self) -> tuple[Memory, ...]:
        """Every memory, in creation order."""
        return tuple(self._store.memory(n) for n in self._store.names())

    # -- codelets -------------------------------------------------------------------------------

    @property
    def coderack(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._rack.order

    @property
    def codelets(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._rack.order

    def codelet(self, name: str) -> Codelet:
        """Return the codelet called ``name``.

        Raises:
            WiringError: there is none; the message lists the codelets.
        """
        return self._rack.get(name)

    def _observe(self) -> None:
        self._observation.update(self.memories, stepped=not self._real_time.running)

    def _use_clock(self, clock: Clock) -> None:
        """Stamp every memory's writes with ``clock`` from now on (time or the cycle)."""
        self._clock = clock
        for memory in self.memories:
            memory.use_clock(clock)

    def _event_step(self) -> int | None:
        return None if self._real_time.running else self._stepper.step_count
