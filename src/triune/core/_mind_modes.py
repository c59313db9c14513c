"""The two ways a mind runs: stepped cycles and real time, each a scheduler of its own."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Self

from triune.core._coderack import Coderack
from triune.core._real_time import RealTimeScheduler
from triune.core._stepped import SteppedScheduler


class RunsInModes:
    """The part of :class:`~triune.core.Mind` that runs it, through its two schedulers."""

    _stepper: SteppedScheduler
    _real_time: RealTimeScheduler
    _rack: Coderack

    if TYPE_CHECKING:  # the mind's own, documented there

        def _observe(self) -> None: ...

    _lock: threading.RLock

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
        return time.time() if self._real_time.running else float(self._stepper.step_count)

    # -- stepped mode ---------------------------------------------------------------------------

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

    # -- real-time mode -------------------------------------------------------------------------

    def start(self) -> None:
        """Start real-time mode: every codelet runs in its own thread at its own period.

        Raises:
            StateError: already running, or a codelet is still inside a run that outlasted
                the last :meth:`stop` (starting now would run it twice at once).
        """
        with self._lock:
            self._real_time.start(self._rack.order)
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
            self._observe()

    @contextmanager
    def running(self, timeout: float = 1.0) -> Iterator[Self]:
        """Run in real time for the duration of a ``with`` block."""
        self.start()
        try:
            yield self
        finally:
            self.stop(timeout)
