"""The interface every memory of a mind offers to codelets."""

from __future__ import annotations

import math
import threading
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable
from operator import attrgetter
from typing import Any

from triune._checks import finite
from triune.core._native import mypyc_attr
from triune.errors import ValidationError

Observer = Callable[["Memory"], None]
"""Called with the memory after each write to it, in the writer's thread."""

_NAME = attrgetter("_name")


@mypyc_attr(allow_interpreted_subclasses=True)
class Memory(ABC):
    """What codelets read and write: a memory object or a memory container.

    Codelets only use this interface, so the storage behind a memory (in
    process, or a distributed store) can change without changing codelet code.
    Subclasses set ``_name``, ``_version``, ``_timestamp``, ``_lock`` and
    ``_observers`` and implement :attr:`info` and :attr:`evaluation`.
    """

    __slots__ = ("_lock", "_name", "_observers", "_timestamp", "_version")

    kind: str = "memory"
    _name: str
    _version: int
    _timestamp: float
    _lock: threading.Lock | threading.RLock
    _observers: tuple[Observer, ...]

    @property
    def name(self) -> str:
        """The memory's name, unique within a mind (the thesis' type T)."""
        return self._name

    @property
    @abstractmethod
    def info(self) -> Any:
        """The information held (the thesis' I)."""

    @property
    @abstractmethod
    def evaluation(self) -> float:
        """A number codelets use as an appraisal or to discriminate between memories."""

    @abstractmethod
    def use_clock(self, clock: Callable[[], float]) -> None:
        """Stamp the writes from now on with ``clock`` (a mind switches it with its mode)."""

    @property
    def version(self) -> int:
        """How many writes this memory has seen; 0 until the first write."""
        return self._version

    @property
    def timestamp(self) -> float:
        """When the memory was last written, in its clock's units."""
        return self._timestamp

    def add_observer(self, observer: Observer) -> None:
        """Call ``observer(memory)`` after every write, in the writing thread."""
        with self._lock:
            self._observers = (*self._observers, observer)

    def remove_observer(self, observer: Observer) -> None:
        """Stop calling ``observer`` (every registration of it); a missing one is ignored."""
        with self._lock:
            self._observers = tuple(o for o in self._observers if o != observer)

    @staticmethod
    def names_of(memories: Iterable[Memory]) -> tuple[str, ...]:
        """The names of ``memories``, in their order."""
        return tuple(map(_NAME, memories))

    def _notify(self) -> None:
        for observer in self._observers:
            observer(self)

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name!r} v{self.version} info={self.info!r}>"


def check_name(name: object, what: str) -> str:
    """Return ``name`` if it is a non-empty string, else raise naming ``what``."""
    if not isinstance(name, str) or not name.strip():
        raise ValidationError(f"{what}: a name must be a non-empty string, got {name!r}")
    return name


def check_evaluation(value: object, owner: str) -> float:
    """Return ``value`` as a finite float, else raise naming the memory ``owner``."""
    if type(value) is float and math.isfinite(value):  # every write: no message built for it
        return value
    return finite(value, f"memory {owner!r}", "evaluation")


MemorySpec = str | Memory
"""A memory named by its name, or the memory itself."""
