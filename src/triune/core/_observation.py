"""What a mind's event subscribers want, kept up to date: which turns its schedulers run."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable

from triune.core._event_bus import EventBus
from triune.core._events import (
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    MemoryWritten,
    TurnsTaken,
)
from triune.core._memory import Memory, Observer
from triune.core._memory_container import written_value


class Observation:
    """Which turns a mind's schedulers run, and the observers its memories call, for its events.

    Nothing costs anything until someone subscribes: then the schedulers run the observed
    turns (:attr:`observed_turns`), the stepped scheduler times each turn and notes the
    memories it writes (:attr:`summarized_turns`, :attr:`turn_writes`), and every memory
    publishes its writes.

    Args:
        events: The mind's event bus.
        event_step: The step an event belongs to now (``None`` in real time).
        writer: Per thread, the name of the codelet whose ``proc()`` is running.
    """

    def __init__(
        self, events: EventBus, event_step: Callable[[], int | None], writer: threading.local
    ) -> None:
        self._events = events
        self._event_step = event_step
        self.writer = writer
        """Per thread, the codelet whose turn is being taken (the writer of a write)."""
        self.observed_turns = False
        """Whether some subscriber wants turn or write events."""
        self.summarized_turns = False
        """Whether some subscriber wants :class:`~triune.core.TurnsTaken`."""
        self.turn_writes: list[Memory] = []
        """The memories written during a summarized cycle, in order, each once per write."""
        self._observers: tuple[Observer, ...] = ()

    def update(self, memories: Iterable[Memory], stepped: bool) -> None:
        """Follow what the subscribers want now, for ``memories`` (call after any change).

        ``stepped``: whether the mind is stepped (a digest is of stepped cycles only).
        """
        events = self._events
        writes = events.wants(MemoryWritten)
        self.observed_turns = writes or events.wants(CodeletRan, CodeletSkipped, CodeletFailed)
        self.summarized_turns = events.wants(TurnsTaken)
        noting = self.summarized_turns and stepped
        observers = ((self._written,) if writes else ()) + (
            (self.turn_writes.append,) if noting else ()
        )
        if not noting:
            self.turn_writes.clear()
        if observers == self._observers:
            return
        for memory in memories:
            for observer in self._observers:
                memory.remove_observer(observer)
            for observer in observers:
                memory.add_observer(observer)
        self._observers = observers

    def watch(self, memory: Memory) -> None:
        """Give a new memory the observers the others have."""
        for observer in self._observers:
            memory.add_observer(observer)

    def _written(self, memory: Memory) -> None:
        info, version = written_value(memory)
        self._events.publish(
            MemoryWritten,
            self._event_step(),
            memory=memory.name,
            version=version,
            writer=getattr(self.writer, "codelet", None),
            value=info,
        )
