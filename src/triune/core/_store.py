"""Where a mind's memories live: a small storage interface, in process by default."""

from __future__ import annotations

import threading
from abc import ABC, abstractmethod
from collections.abc import Callable
from contextlib import AbstractContextManager, nullcontext
from typing import Any

import numpy as np

from triune.core._memory import Memory, Observer
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import Clock, MemoryObject
from triune.core._policy import Policy
from triune.errors import WiringError

Unsubscribe = Callable[[], None]

_NO_BATCH: AbstractContextManager[None] = nullcontext()


class MemoryStore(ABC):
    """The raw memory of a mind: every memory, by name.

    Codelets never talk to a store; they read and write the :class:`Memory`
    handles it creates. A store that keeps its data elsewhere (for example in
    Redis, shared by several processes) implements :meth:`create_object` and
    :meth:`create_container` with memories of its own, and codelet code stays
    the same. :meth:`get`, :meth:`set` and :meth:`subscribe` are the by-name
    view of the same data, for code outside the mind.
    """

    @abstractmethod
    def create_object(self, name: str, info: Any, evaluation: float, clock: Clock) -> MemoryObject:
        """Create and keep a memory object called ``name`` (a subclass may store it elsewhere)."""

    @abstractmethod
    def create_container(
        self, name: str, policy: Policy, rng: np.random.Generator, clock: Clock
    ) -> MemoryContainer:
        """Create and keep a memory container called ``name``."""

    @abstractmethod
    def memory(self, name: str) -> Memory:
        """Return the memory called ``name``; raise :class:`WiringError` if there is none."""

    @abstractmethod
    def remove(self, name: str) -> None:
        """Forget the memory called ``name``; raise :class:`WiringError` if there is none."""

    @abstractmethod
    def names(self) -> list[str]:
        """The names of every memory, in creation order."""

    def __contains__(self, name: object) -> bool:
        return name in self.names()

    def get(self, name: str) -> Any:
        """Return the info of the memory called ``name``."""
        return self.memory(name).info

    def set(self, name: str, info: Any, evaluation: float | None = None) -> None:
        """Write ``info`` (and ``evaluation``) to the memory object called ``name``.

        Raises:
            WiringError: there is no such memory, or it is a container.
        """
        memory = self.memory(name)
        if not isinstance(memory, MemoryObject):
            raise WiringError(f"memory {name!r} is a {memory.kind}; set() writes memory objects")
        memory.set(info, evaluation)

    batches: bool = False
    """Whether :meth:`batch` groups anything (the schedulers open none otherwise)."""

    def batch(self, hold_remote: bool = False) -> AbstractContextManager[None]:
        """Group the writes this thread makes until the block ends (the schedulers use it).

        The stepped scheduler opens one batch for each cycle, with ``hold_remote``: what
        other processes write meanwhile is taken when the cycle ends. The real-time
        scheduler opens one for each codelet's turn. A store that sends writes elsewhere
        (:class:`~triune.stores.RedisStore`) sends a batch's writes together when it ends;
        in process there is nothing to group, and a batch changes nothing.
        """
        return _NO_BATCH

    def subscribe(self, name: str, observer: Observer) -> Unsubscribe:
        """Call ``observer(memory)`` after every write to ``name``; return what stops it."""
        memory = self.memory(name)
        memory.add_observer(observer)
        return lambda: memory.remove_observer(observer)


class InProcessStore(MemoryStore):
    """The default store: memories are Python objects in this process."""

    def __init__(self) -> None:
        self._memories: dict[str, Memory] = {}
        self._lock = threading.Lock()

    def create_object(self, name: str, info: Any, evaluation: float, clock: Clock) -> MemoryObject:
        """Create and keep a :class:`MemoryObject`."""
        memory = MemoryObject(name, info, evaluation, clock=clock)
        self._keep(memory)
        return memory

    def create_container(
        self, name: str, policy: Policy, rng: np.random.Generator, clock: Clock
    ) -> MemoryContainer:
        """Create and keep a :class:`MemoryContainer`."""
        container = MemoryContainer(name, policy, rng=rng, clock=clock)
        self._keep(container)
        return container

    def memory(self, name: str) -> Memory:
        """Return the memory called ``name``."""
        try:
            return self._memories[name]
        except KeyError:
            known = ", ".join(self._memories) or "none"
            raise WiringError(f"there is no memory {name!r}; memories: {known}") from None

    def remove(self, name: str) -> None:
        """Forget the memory called ``name``."""
        with self._lock:
            self.memory(name)
            del self._memories[name]

    def names(self) -> list[str]:
        """The names of every memory, in creation order."""
        return list(self._memories)

    def __contains__(self, name: object) -> bool:
        return name in self._memories

    def _check_free(self, name: str) -> None:
        if name in self._memories:
            raise WiringError(f"a memory called {name!r} already exists")

    def _keep(self, memory: Memory) -> None:
        with self._lock:
            self._check_free(memory.name)
            self._memories[memory.name] = memory
