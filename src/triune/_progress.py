"""A small progress display for long runs, written to standard error.

On a terminal a bar redraws in place, as work is done and at least once a second while a
unit of work runs (its elapsed time moves). Elsewhere (a log file, a pipe, CI) a task writes
a line when it starts, a line at least every ``heartbeat`` seconds while it runs, and a line
when it ends. Both clocks run in a background thread, so that a long unit of work cannot
silence them.

It is written here rather than taken from a progress-bar library because those redraw with
carriage returns, which a log keeps as one endless line, and stay silent on a pipe; a log
needs whole lines at a steady pace, and a numpy-only install needs no other package.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from types import TracebackType
from typing import TextIO

from triune._limits import clip

_WIDTH = 24
_MIN_INTERVAL = 0.1
"""The fewest seconds between two redraws on a terminal."""
TICK = 1.0
"""The most seconds between two redraws on a terminal."""
DEFAULT_COLUMNS = 100
"""A row's characters when the stream tells none."""
UNIT_LENGTH = 40
"""The most characters the line gives the unit under way."""
HEARTBEAT = 30.0
"""Seconds between progress lines on a log, by default."""


class Task:
    """One bar: ``advance()`` it as work is done; closing it prints the final line.

    On a terminal the bar redraws in place (at most ten times a second, at least once a
    second); elsewhere a line at the start, one every ``progress.heartbeat`` seconds while
    the task is open, and one at the end (see the module's documentation).
    """

    def __init__(self, progress: Progress, label: str, total: int | None) -> None:
        self._progress = progress
        self.label = label
        self.total = total
        self.done = 0
        self.unit: str | None = None
        """The unit of work under way, as the line names it (``None``: not named)."""
        self._start = time.monotonic()
        self._drawn = 0.0
        self._closed = threading.Event()
        self._clock: threading.Thread | None = None
        clock = None
        if progress.enabled and progress.interactive:
            clock = self._tick
        elif progress.enabled:
            progress.write(f"{label} ...")
            if progress.heartbeat > 0:
                clock = self._beat
        self._draw(force=True)
        if clock is not None:
            self._clock = threading.Thread(
                target=clock, name=f"triune:progress:{label}", daemon=True
            )
            self._clock.start()

    def advance(self, amount: int = 1) -> None:
        """Count ``amount`` more units of work as done."""
        self.done += amount
        self._draw()

    def under_way(self, unit: str | None) -> None:
        """Name the unit of work under way on the line (``None``: name none)."""
        self.unit = None if unit is None else clip(unit, UNIT_LENGTH)
        self._draw()

    def close(self) -> None:
        """Finish the bar with its total time."""
        if self._closed.is_set():
            return
        self._closed.set()
        if self._clock is not None:
            self._clock.join()
        elapsed = time.monotonic() - self._start
        if not self._progress.enabled:
            return
        if self._progress.interactive:
            self._progress.write("\r" + self._line(elapsed))
        else:
            self._progress.write(f"{self.label}: {self._count()} done in {elapsed:.1f} s")

    def __enter__(self) -> Task:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def _count(self) -> str:
        if self.total:
            return f"{self.done}/{self.total} ({min(1.0, self.done / self.total):.0%})"
        return f"{self.done}"

    def _beat(self) -> None:
        while not self._closed.wait(self._progress.heartbeat):
            elapsed = time.monotonic() - self._start
            at = f", at {self.unit}" if self.unit else ""
            self._progress.write(f"{self.label}: {self._count()} after {elapsed:.0f} s{at}")

    def _tick(self) -> None:
        while not self._closed.wait(self._progress.tick):
            self._draw(force=True)

    def _line(self, elapsed: float) -> str:
        """The bar as one terminal row, padded over the row drawn before.

        Where the row is short the label is cut first, then the bar narrows, then goes; the
        count, the elapsed time and the run under way stay as long as they fit.
        """
        at = f"  {self.unit}" if self.unit and not self._closed.is_set() else ""
        row = self._progress.columns() - 1  # a full row would wrap, and \r redraws one row
        tail = f"{self.done} done {elapsed:6.1f} s{at}"
        total = self.total or 0
        for width in (_WIDTH, _WIDTH // 2, 0) if total else ():
            share = min(1.0, self.done / total)
            filled = round(share * width)
            bar = f"[{'#' * filled}{'-' * (width - filled)}] " if width else ""
            tail = f"{bar}{share:4.0%} {self.done}/{total} {elapsed:6.1f} s{at}"
            if len(tail) + 9 <= row:
                break
        room = max(8, row - len(tail) - 1)
        label = clip(self.label, room)
        return clip(f"{label:<{min(24, room)}} {tail}", row).ljust(row)

    def _draw(self, force: bool = False) -> None:
        progress = self._progress
        if not (progress.enabled and progress.interactive) or self._closed.is_set():
            return
        now = time.monotonic()
        if not force and now - self._drawn < _MIN_INTERVAL:
            return
        self._drawn = now
        progress.write("\r" + self._line(now - self._start), end="")


class Progress:
    """Where progress bars go: standard error by default; ``enabled=False`` is silent.

    Args:
        stream: The text stream to write to.
        enabled: Whether to write anything at all.
        interactive: Redraw bars in place; defaults to whether ``stream`` is a terminal.
        heartbeat: On a log, the most seconds between two lines of an open task
            (0 for none but the first and the last).
        tick: On a terminal, the most seconds between two redraws of an open task.
        columns: On a terminal, the characters of a row; defaults to the terminal's width
            (100 when the stream has none).
    """

    def __init__(
        self,
        stream: TextIO | None = None,
        *,
        enabled: bool = True,
        interactive: bool | None = None,
        heartbeat: float = HEARTBEAT,
        tick: float = TICK,
        columns: int | None = None,
    ) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        if interactive is None:
            isatty = getattr(self.stream, "isatty", None)
            interactive = bool(isatty and isatty())
        self.interactive = interactive
        self.heartbeat = heartbeat
        self.tick = tick
        self._columns = columns
        self._lock = threading.Lock()

    def columns(self) -> int:
        """The characters of a terminal row (asked of the terminal at each redraw)."""
        if self._columns is not None:
            return max(20, self._columns)
        try:
            return max(20, os.get_terminal_size(self.stream.fileno()).columns)
        except (AttributeError, OSError, ValueError):
            return DEFAULT_COLUMNS

    def task(self, label: str, total: int | None = None) -> Task:
        """Start a bar for ``total`` units of work (``None`` when unknown)."""
        return Task(self, label, total)

    def write(self, message: str, end: str = "\n") -> None:
        """Write a line of its own (nothing when disabled); safe from any thread."""
        if self.enabled:
            with self._lock:
                self.stream.write(message + end)
                self.stream.flush()
