"""What a codelet raised: recorded by its mind, kept by the codelet, never swallowed."""

from __future__ import annotations

import logging
import threading
import time
import traceback
from collections import deque
from dataclasses import dataclass
from typing import Literal

log = logging.getLogger("triune.mind")

Phase = Literal["calculate_activation", "proc"]


@dataclass(frozen=True)
class CodeletFailure:
    """What a codelet raised: kept by the codelet and the mind, never swallowed.

    Attributes:
        codelet: The codelet's name.
        phase: ``"proc"`` or ``"calculate_activation"``, where it was raised.
        type: The exception's class name.
        message: ``str(exception)``.
        traceback: The formatted traceback.
        step: The cognitive cycle it happened in (stepped mode), else ``None``.
        time: Seconds since the epoch when it happened (real-time mode), else ``None``.
    """

    codelet: str
    phase: Phase
    type: str
    message: str
    traceback: str
    step: int | None
    time: float | None

    def __str__(self) -> str:
        when = f"step {self.step}" if self.step is not None else f"time {self.time:.3f}"
        where = f"codelet {self.codelet!r} raised in {self.phase}() at {when}"
        return f"{where}: {self.type}: {self.message}"


class FailureLog:
    """A mind's record of what its codelets raised: the latest ``keep`` failures and a count.

    The first failure of each codelet is logged as a warning on the ``triune.mind`` logger,
    later ones at debug level, so that a codelet failing every cycle does not flood the log.
    """

    def __init__(self, keep: int) -> None:
        self._entries: deque[CodeletFailure] = deque(maxlen=keep)
        self.count = 0
        """How many failures were recorded in all (including those the log dropped)."""
        self._lock = threading.Lock()

    @property
    def entries(self) -> tuple[CodeletFailure, ...]:
        """The failures kept, oldest first."""
        with self._lock:
            return tuple(self._entries)

    def clear(self) -> None:
        """Forget the failures kept (the count stays)."""
        with self._lock:
            self._entries.clear()

    def record(
        self, codelet: str, phase: Phase, exc: BaseException, step: int | None, *, first: bool
    ) -> CodeletFailure:
        """Record what the codelet called ``codelet`` raised; return the record.

        ``first`` says whether it is that codelet's first failure (logged as a warning). The
        traceback starts below the runtime's frame that caught it, at the codelet's own code,
        so that it reads the same whichever path of the runtime ran the turn.
        """
        caught = exc.__traceback__
        below = caught.tb_next if caught is not None and caught.tb_next is not None else caught
        failure = CodeletFailure(
            codelet=codelet,
            phase=phase,
            type=type(exc).__name__,
            message=str(exc),
            traceback="".join(traceback.format_exception(type(exc), exc, below)),
            step=step,
            time=None if step is not None else time.time(),
        )
        with self._lock:
            self._entries.append(failure)
            self.count += 1
        if first:
            log.warning("%s", failure)
        else:
            log.debug("%s", failure)
        return failure
