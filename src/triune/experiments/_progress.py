"""A small progress display for long runs, written to standard error."""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import TextIO

_WIDTH = 24
_MIN_INTERVAL = 0.1
"""Seconds between redraws on a terminal."""


class Task:
    """One bar: ``advance()`` it as work is done; closing it prints the final line.

    On a terminal the bar redraws in place (at most ten times a second);
    elsewhere (a log file, CI) only a line at the start and one at the end
    are written, so logs stay short.
    """

    def __init__(self, progress: Progress, label: str, total: int | None) -> None:
        self._progress = progress
        self.label = label
        self.total = total
        self.done = 0
        self._start = time.monotonic()
        self._drawn = 0.0
        self._closed = False
        if progress.enabled and not progress.interactive:
            progress.write(f"{label} ...")
        self._draw(force=True)

    def advance(self, amount: int = 1) -> None:
        """Count ``amount`` more units of work as done."""
        self.done += amount
        self._draw()

    def close(self) -> None:
        """Finish the bar with its total time."""
        if self._closed:
            return
        self._closed = True
        elapsed = time.monotonic() - self._start
        if not self._progress.enabled:
            return
        if self._progress.interactive:
            self._progress.stream.write("\r" + self._line(elapsed) + "\n")
            self._progress.stream.flush()
        else:
            self._progress.write(f"{self.label} done in {elapsed:.1f} s")

    def __enter__(self) -> Task:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def _line(self, elapsed: float) -> str:
        if self.total:
            share = min(1.0, self.done / self.total)
            filled = round(share * _WIDTH)
            bar = "#" * filled + "-" * (_WIDTH - filled)
            return (
                f"{self.label:<24} [{bar}] {share:4.0%} {self.done}/{self.total} {elapsed:6.1f} s"
            )
        return f"{self.label:<24} {self.done} done {elapsed:6.1f} s"

    def _draw(self, force: bool = False) -> None:
        progress = self._progress
        if not (progress.enabled and progress.interactive) or self._closed:
            return
        now = time.monotonic()
        if not force and now - self._drawn < _MIN_INTERVAL:
            return
        self._drawn = now
        progress.stream.write("\r" + self._line(now - self._start))
        progress.stream.flush()


class Progress:
    """Where progress bars go: standard error by default; ``enabled=False`` is silent.

    Args:
        stream: The text stream to write to.
        enabled: Whether to write anything at all.
        interactive: Redraw bars in place; defaults to whether ``stream`` is a terminal.
    """

    def __init__(
        self,
        stream: TextIO | None = None,
        *,
        enabled: bool = True,
        interactive: bool | None = None,
    ) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        if interactive is None:
            isatty = getattr(self.stream, "isatty", None)
            interactive = bool(isatty and isatty())
        self.interactive = interactive

    def task(self, label: str, total: int | None = None) -> Task:
        """Start a bar for ``total`` units of work (``None`` when unknown)."""
        return Task(self, label, total)

    def write(self, message: str) -> None:
        """Write a line of its own (nothing when disabled)."""
        if self.enabled:
            self.stream.write(message + "\n")
            self.stream.flush()
