"""Real-time mode: every codelet in a thread of its own, at its own period."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable

from triune.core._codelet import Codelet
from triune.core._host import MindHost
from triune.core._observation import Observation
from triune.core._observed_turn import take_observed_turn
from triune.errors import StateError, StopTimeoutError, StoreError

_CHANGE_POLL = 0.25
"""Longest wait of an on-change codelet before it looks at its stop signal again (seconds)."""


class _Stop:
    """A thread's stop signal: a flag its loop reads each turn, and an event its waits end on."""

    __slots__ = ("event", "requested")

    def __init__(self) -> None:
        self.requested = False
        self.event = threading.Event()

    def signal(self) -> None:
        self.requested = True
        self.event.set()


class RealTimeScheduler:
    """Runs a mind's codelets concurrently, each at its own period, like CST's timers.

    A codelet with period ``p`` runs at times ``t0, t0 + p, t0 + 2p, ...``; when
    a run overruns, the schedule restarts from the end of that run instead of
    bursting to catch up. Period 0 runs continuously. An on-change codelet
    waits for a write to one of its inputs. Waits are on events, so
    :meth:`stop` wakes every thread at once. Timestamps are epoch seconds.

    Args:
        mind: The mind it runs.
        observation: What the mind's event subscribers want (which turns to run).
    """

    def __init__(self, mind: MindHost, observation: Observation) -> None:
        self._mind = mind
        self._observation = observation
        self._threads: dict[Codelet, tuple[threading.Thread, _Stop]] = {}
        self._lock = threading.Lock()
        self.running = False
        """Whether it runs the mind now (a plain attribute: stepping reads it every cycle)."""
        self.lingering: list[tuple[Codelet, threading.Thread]] = []
        """Codelets still inside a run when :meth:`stop` gave up on them, with their threads."""

    def start(self, codelets: Iterable[Codelet]) -> None:
        """Start a thread for each codelet.

        Raises:
            StateError: already running, or a codelet is still inside a run that outlasted
                the last :meth:`stop` (starting now would run it twice at once).
        """
        if self.running:
            raise StateError("the mind is already running in real time")
        self.lingering = [(c, t) for c, t in self.lingering if t.is_alive()]
        if self.lingering:
            names = ", ".join(c.name for c, _ in self.lingering)
            raise StateError(
                f"cannot start: {names} still inside the run that outlasted the last stop(); "
                "call stop() again to wait for it"
            )
        self.running = True
        for c in codelets:
            self.add(c)

    def add(self, codelet: Codelet) -> None:
        """Start running ``codelet`` in a thread of its own."""
        stop = _Stop()
        thread = threading.Thread(
            target=self._loop, args=(codelet, stop), name=f"triune:{codelet.name}", daemon=True
        )
        with self._lock:
            self._threads[codelet] = (thread, stop)
        thread.start()

    def remove(self, codelet: Codelet, timeout: float = 1.0) -> None:
        """Stop ``codelet``'s thread and wait for it (unless called from that very thread)."""
        with self._lock:
            entry = self._threads.pop(codelet, None)
        if entry is None:
            return
        thread, stop = entry
        stop.signal()
        _wake(codelet)
        if thread is not threading.current_thread():
            thread.join(timeout)

    def stop(self, timeout: float = 1.0) -> None:
        """Signal every thread, then join them all within ``timeout`` seconds in total.

        When not running, only wait for the codelets an earlier stop gave up on.

        Raises:
            StopTimeoutError: some codelets were still inside a run when the time
                was up; they stop as soon as that run returns.
        """
        with self._lock:
            entries = list(self._threads.items())
            self._threads.clear()
        for c, (_, stop) in entries:
            stop.signal()
            _wake(c)
        deadline = time.monotonic() + timeout
        current = threading.current_thread()
        waiting = [(c, thread) for c, (thread, _) in entries] + self.lingering
        try:
            for _, thread in waiting:
                if thread is not current:
                    thread.join(max(0.0, deadline - time.monotonic()))
        finally:
            self.running = False  # after the joins: a last run still reads real time
        self.lingering = [(c, t) for c, t in waiting if t.is_alive() and t is not current]
        stuck = [c.name for c, _ in self.lingering]
        if stuck:
            raise StopTimeoutError(
                f"real-time mode: after {timeout:g} s these codelets were still inside a run: "
                f"{', '.join(stuck)}; each stops when its current run returns"
            )

    def _loop(self, codelet: Codelet, stop: _Stop) -> None:
        mind = self._mind
        binding = codelet.binding
        if binding is None:  # removed before its thread began
            return
        changed = binding.changed
        on_change = codelet.on_change
        store = mind.raw_memory
        take_turn = codelet.take_turn
        observation = self._observation
        due = time.monotonic()
        while not stop.requested:
            if on_change and not changed.is_set():
                changed.wait(_CHANGE_POLL)
                continue
            if store.batches:
                try:
                    with store.batch():  # the turn's writes go out together
                        _turn(codelet, mind, observation)
                except StoreError as exc:
                    mind.record_failure(codelet, "proc", exc, None)
            elif observation.observed_turns:
                take_observed_turn(codelet, mind, None)
            else:
                take_turn(mind, None)
            period = codelet.period
            if period > 0.0:
                due += period
                delay = due - time.monotonic()
                if delay > 0.0:
                    stop.event.wait(delay)
                else:
                    due = time.monotonic()


def _turn(codelet: Codelet, mind: MindHost, observation: Observation) -> None:
    if observation.observed_turns:
        take_observed_turn(codelet, mind, None)
    else:
        codelet.take_turn(mind, None)


def _wake(codelet: Codelet) -> None:
    binding = codelet.binding
    if binding is not None:
        binding.changed.set()
