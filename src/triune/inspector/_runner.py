"""Stepping a mind for the inspector: run, pause, one step, and the speed, from the page."""

from __future__ import annotations

import threading

from triune._checks import finite
from triune.core import Mind
from triune.errors import StateError


class Runner:
    """Steps a stepped mind in a thread of its own, at a set speed, until paused.

    Every step, and every read of the mind the inspector makes, holds :attr:`lock`, so the
    page never sees a step half done.

    Args:
        mind: The mind (stepped).
        speed: Steps a second while running (0: as fast as it goes).
        limit: Stop after this many steps in all (``None``: never).
    """

    def __init__(self, mind: Mind, speed: float = 10.0, limit: int | None = None) -> None:
        self.mind = mind
        self.speed = finite(speed, "inspector", "speed", 0.0, 1e6)
        self.limit = limit
        self.lock = threading.RLock()
        self._running = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="triune:inspector", daemon=True)
        self._thread.start()

    @property
    def running(self) -> bool:
        """Whether it steps the mind now."""
        return self._running.is_set()

    def run(self) -> None:
        """Step on, at :attr:`speed`."""
        self._running.set()

    def pause(self) -> None:
        """Stop stepping; returns once the step under way has finished."""
        self._running.clear()
        with self.lock:  # the loop holds it for the whole of a step
            pass

    def step(self) -> int:
        """Run one step now (pausing first); return its number."""
        self.pause()
        with self.lock:
            return self.mind.step()

    def set_speed(self, speed: float) -> None:
        """Steps a second while running (0: as fast as it goes)."""
        self.speed = finite(speed, "inspector", "speed", 0.0, 1e6)

    def close(self) -> None:
        """Stop the thread."""
        self._stop.set()
        self._running.set()
        self._thread.join()

    def _loop(self) -> None:
        while not self._stop.is_set():
            self._running.wait()
            if self._stop.is_set():
                return
            if self.limit is not None and self.mind.step_count >= self.limit:
                self._running.clear()
                continue
            with self.lock:
                self.mind.step()
            if self.speed > 0:
                self._stop.wait(1.0 / self.speed)


class RealTimeRunner:
    """Starts and stops a mind in real time for the inspector (every codelet in its thread).

    It has the stepped runner's controls where they mean something: run starts the mind,
    pause stops it; a real-time mind has no single steps and no speed of its own.

    Args:
        mind: The mind.
    """

    speed = 0.0
    """A real-time mind's codelets keep their own periods: there is no speed to set."""

    def __init__(self, mind: Mind) -> None:
        self.mind = mind
        self.lock = threading.RLock()

    @property
    def running(self) -> bool:
        """Whether the mind runs now."""
        return self.mind.mode == "real_time"

    def run(self) -> None:
        """Start the mind (nothing happens if it runs)."""
        with self.lock:
            if not self.running:
                self.mind.start()

    def pause(self) -> None:
        """Stop the mind, joining every codelet thread."""
        with self.lock:
            self.mind.stop()

    def step(self) -> int:
        """Refused: a real-time mind has no single steps.

        Raises:
            StateError: always, saying what to do instead.
        """
        raise StateError("a mind in real time has no single steps: run it, or pause it")

    def set_speed(self, speed: float) -> None:
        """Refused: a real-time mind's codelets keep their own periods.

        Raises:
            StateError: always.
        """
        raise StateError("a mind in real time runs at its codelets' own periods: no speed to set")

    def close(self) -> None:
        """Stop the mind if it runs."""
        self.pause()
