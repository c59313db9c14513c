"""A memory object kept in an SQLite file: it outlives the process, and processes share it."""

from __future__ import annotations

import json
from typing import Any, Protocol, SupportsFloat

from triune.core import Clock, MemoryObject, Reading, check_evaluation


class MemoryFile(Protocol):
    """What a persistent memory asks of the file that keeps it (a :class:`SqliteStore`)."""

    def encode(self, name: str, info: Any) -> str:
        """``info`` as the JSON text the file keeps, or raise naming the memory."""
        ...

    def write(
        self, name: str, info: str | None, evaluation: float | None
    ) -> tuple[int, str, float]:
        """Write the next version of ``name`` (``None`` keeps that part); return it."""
        ...

    def put(self, name: str, version: int, info: str, evaluation: float) -> None:
        """Store ``name`` at exactly this version."""
        ...


class PersistentMemoryObject(MemoryObject):
    """A memory object whose every write goes to its file (a :class:`SqliteStore`) first.

    Made by :meth:`SqliteStore.create_object` (that is, by ``mind.create_memory_object``);
    codelets use it as any memory object. Its info goes through JSON, the writer's copy
    included, so that every process (and the next run) reads the same value.
    """

    __slots__ = ("_store",)

    def __init__(
        self, store: MemoryFile, name: str, state: tuple[int, str, float], clock: Clock
    ) -> None:
        super().__init__(name, None, 0.0, clock=clock)
        self._store = store
        version, info, evaluation = state
        self._set_state(version, info, evaluation, clock())

    @property
    def evaluation(self) -> float:
        """The evaluation; assigning to it is a write that keeps the info."""
        return self._evaluation

    @evaluation.setter
    def evaluation(self, value: SupportsFloat) -> None:
        self._write(None, check_evaluation(value, self._name))

    def set(self, info: Any, evaluation: SupportsFloat | None = None) -> None:
        """Write ``info`` (and ``evaluation``) to the file, then here, then notify the observers.

        Raises:
            ValidationError: ``info`` is not JSON that comes back the same, or
                ``evaluation`` is not a finite number; nothing is written.
            StoreError: the file could not be written (another process held it too long).
        """
        checked = None if evaluation is None else check_evaluation(evaluation, self._name)
        self._write(self._store.encode(self._name, info), checked)

    def restore(self, reading: Reading) -> None:
        """Put a saved reading back, in the file and here, without notifying."""
        encoded = self._store.encode(self._name, reading.info)
        evaluation = check_evaluation(reading.evaluation, self._name)
        with self._lock:
            self._store.put(self._name, int(reading.version), encoded, evaluation)
            self._set_state(int(reading.version), encoded, evaluation, float(reading.timestamp))

    def adopt(self, version: int, info: str, evaluation: float) -> None:
        """Take a state another process wrote to the file, if it is newer than this one's."""
        now = self._clock()
        with self._lock:
            if version <= self._version:
                return
            self._set_state(version, info, evaluation, now)
        if self._observers:
            self._notify()

    def _write(self, encoded: str | None, evaluation: float | None) -> None:
        now = self._clock()
        with self._lock:
            version, info, stored = self._store.write(self._name, encoded, evaluation)
            self._set_state(version, info, stored, now)
        if self._observers:
            self._notify()

    def _set_state(self, version: int, info: str, evaluation: float, now: float) -> None:
        self._info = json.loads(info)
        self._evaluation = float(evaluation)
        self._version = version
        self._timestamp = now
