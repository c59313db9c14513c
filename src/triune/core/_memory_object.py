"""MemoryObject: a single named unit of data in a mind (thesis Figure 3.5)."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from operator import attrgetter
from typing import Any, NamedTuple, SupportsFloat

from triune.core._memory import Memory, Observer, check_evaluation, check_name
from triune.core._native import mypyc_attr, read_in_c

_INFO = attrgetter("_info")
_VERSION = attrgetter("_version")

Clock = Callable[[], float]
"""Returns the current time for timestamps: a cycle number in stepped mode, seconds otherwise."""


class Reading(NamedTuple):
    """A consistent view of a memory object: all four fields from the same write."""

    info: Any
    evaluation: float
    version: int
    timestamp: float


@mypyc_attr(allow_interpreted_subclasses=True)
class MemoryObject(Memory):
    """A named unit of data: info, evaluation, timestamp and a version.

    Reads and writes are thread-safe; every write increments :attr:`version`,
    stamps :attr:`timestamp` with the object's clock and then calls each observer
    once, in the writer's thread.

    Args:
        name: The memory's name (the thesis' type T).
        info: The initial information (the thesis' I). Creating is not a write:
            the version starts at 0.
        evaluation: The initial evaluation, a finite number.
        clock: What timestamps come from; a mind passes its own clock
            (cycle numbers in stepped mode). Defaults to :func:`time.time`.

    Examples:
        >>> mo = MemoryObject("temperature", info=20.0)
        >>> mo.set(21.5, evaluation=0.3)
        >>> mo.info, mo.evaluation, mo.version
        (21.5, 0.3, 1)
    """

    __slots__ = ("_clock", "_evaluation", "_info")

    kind = "object"

    def __init__(
        self,
        name: object,
        info: Any = None,
        evaluation: SupportsFloat = 0.0,
        *,
        clock: Clock = time.time,
    ) -> None:
        self._name = check_name(name, "memory object")
        self._info = info
        self._evaluation = check_evaluation(evaluation, self._name)
        self._version = 0
        self._clock = clock
        self._timestamp = clock()
        self._lock = threading.Lock()
        self._observers: tuple[Observer, ...] = ()

    @property
    def info(self) -> Any:
        """The information held; assigning to it is a write (see :meth:`set`)."""
        return self._info

    @info.setter
    def info(self, value: Any) -> None:
        self.set(value)

    @property
    def evaluation(self) -> float:
        """The evaluation; assigning to it is a write that keeps the info."""
        return self._evaluation

    @evaluation.setter
    def evaluation(self, value: SupportsFloat) -> None:
        checked = check_evaluation(value, self._name)
        now = self._clock()
        with self._lock:
            self._evaluation = checked
            self._version += 1
            self._timestamp = now
        self._notify()

    def use_clock(self, clock: Clock) -> None:
        """Stamp the writes from now on with ``clock`` (a mind switches it with its mode)."""
        self._clock = clock

    def set(self, info: Any, evaluation: SupportsFloat | None = None) -> None:
        """Write ``info`` (and ``evaluation`` when given), then notify the observers.

        Raises:
            ValidationError: ``evaluation`` is not a finite number; nothing is written.
        """
        checked = None if evaluation is None else check_evaluation(evaluation, self._name)
        # The clock is read before taking the lock: a thread switch inside the locked
        # region would make every other writer queue behind it (a lock convoy).
        now = self._clock()
        with self._lock:
            self._info = info
            if checked is not None:
                self._evaluation = checked
            self._version += 1
            self._timestamp = now
        for observer in self._observers:  # the commonest write: no call to _notify
            observer(self)

    def restore(self, reading: Reading) -> None:
        """Set info, evaluation, version and timestamp at once, without notifying observers.

        For checkpoints: a memory taken back to a saved :class:`Reading` behaves as if
        the writes that led to it had happened.
        """
        checked = check_evaluation(reading.evaluation, self._name)
        with self._lock:
            self._info = reading.info
            self._evaluation = checked
            self._version = int(reading.version)
            self._timestamp = float(reading.timestamp)

    @staticmethod
    def values_of(objects: Sequence[MemoryObject]) -> tuple[tuple[Any, ...], tuple[int, ...]]:
        """The infos and the versions of ``objects``, in their order.

        Read one after the other without their locks: for a mind nobody else writes
        meanwhile (stepped, between steps); otherwise :meth:`read` each.
        """
        return tuple(map(_INFO, objects)), tuple(map(_VERSION, objects))

    def read(self) -> Reading:
        """Return info, evaluation, version and timestamp from one and the same write."""
        with self._lock:
            return Reading(self._info, self._evaluation, self._version, self._timestamp)


# Interpreted, codelets read info through a C getter, with no frame of the interpreter.
read_in_c(MemoryObject, "info", "_info", __file__)
