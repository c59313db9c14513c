"""A memory object whose writes go through a :class:`RedisStore` to every node."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any, Protocol, SupportsFloat

from triune.core import Clock, MemoryObject, Reading, check_evaluation
from triune.errors import StoreError
from triune.stores._redis_outbox import Outbox
from triune.stores._redis_pending import PendingWrite


class SharingStore(Protocol):
    """What a shared memory asks of the store it is shared through (a :class:`RedisStore`)."""

    node: int
    url: str
    scripts: dict[str, Any]

    @property
    def states_channel(self) -> str:
        """The channel this node's writes are published on."""
        ...

    @property
    def outbox(self) -> Outbox | None:
        """With write-behind, the writes not yet sent."""
        ...

    def pending(self) -> list[PendingWrite] | None:
        """This thread's open batch, or ``None`` outside one."""
        ...

    def key(self, name: str) -> str:
        """The Redis key of the memory ``name``."""
        ...

    def encode(self, name: str, info: Any) -> str:
        """``info`` as the JSON text Redis keeps, or raise naming the memory."""
        ...

    def new_token(self) -> str:
        """A mark no other write carries."""
        ...

    def write(self, name: str, args: list[str | int | bool], token: str) -> list[Any]:
        """Run the write script for one write."""
        ...

    def write_args(self, write: PendingWrite, token: str) -> list[str | int | bool]:
        """What the write script takes of ``write``."""
        ...

    def recover(self, name: str, reply: list[Any]) -> None:
        """Act on a write that Redis sent back: a drop happened, or Redis lost data."""
        ...

    def call(self, name: str, command: Callable[[], Any]) -> Any:
        """Run a Redis command; a failure becomes a StoreError naming the memory."""
        ...


_State = tuple[int, bytes | str, bytes | str, float]
"""A shared state: version, info (JSON), evaluation, and when this node took it."""
_ATTEMPTS = 4
"""How often a write is tried when Redis asks the writer to recover first (a drop, lost data)."""


class SharedMemoryObject(MemoryObject):
    """A memory object whose writes go through a :class:`RedisStore` to every node.

    Made by :meth:`RedisStore.create_object` (that is, by ``mind.create_memory_object``);
    codelets use it as any memory object.
    """

    __slots__ = ("_in_flight", "_landed", "_stashed", "_store")

    def __init__(self, store: SharingStore, name: str, clock: Clock) -> None:
        super().__init__(name, None, 0.0, clock=clock)
        self._store = store
        self._version = -1  # below any shared version, until the store adopts the first
        self._in_flight = 0
        """This node's writes a write-behind store has queued and Redis has not answered."""
        self._landed: _State | None = None
        """The newest state Redis gave those writes, taken when the last has landed."""
        self._stashed: _State | None = None
        """The newest state another node published meanwhile, taken then if newer."""

    @property
    def evaluation(self) -> float:
        """The evaluation; assigning to it is a write that keeps the info."""
        return self._evaluation

    @evaluation.setter
    def evaluation(self, value: SupportsFloat) -> None:
        self._publish(None, value, info_given=False)

    def set(self, info: Any, evaluation: SupportsFloat | None = None) -> None:
        """Write ``info`` (and ``evaluation``) to every node, then notify the observers.

        Raises:
            ValidationError: ``info`` is not JSON that comes back the same, or
                ``evaluation`` is not a finite number; nothing is written.
            StoreError: Redis failed and the write was not applied, or Redis did not
                answer in time (the message says which); the local copy then follows
                whatever Redis holds once it answers again.
        """
        self._publish(info, evaluation, info_given=True)

    def restore(self, reading: Reading) -> None:
        """Put a checkpoint's reading back, here and on every node, without notifying here."""
        store = self._store
        encoded = store.encode(self._name, reading.info)
        evaluation = repr(check_evaluation(reading.evaluation, self._name))
        keys = [store.key(self._name), store.states_channel]
        args: list[str | int] = [int(reading.version), encoded, evaluation, store.node, self._name]
        if store.outbox is not None:  # after this node's queued writes, not before them
            store.outbox.flush()
        with self._lock:
            store.call(self._name, lambda: store.scripts["restore"](keys=keys, args=args))
            self._set_state(int(reading.version), encoded, evaluation, float(reading.timestamp))

    def state(self) -> tuple[int, str, str]:
        """Version, info (JSON) and evaluation, as this node holds them."""
        with self._lock:
            return self._version, json.dumps(self._info), repr(self._evaluation)

    def _publish(self, info: Any, evaluation: SupportsFloat | None, *, info_given: bool) -> None:
        checked = None if evaluation is None else repr(check_evaluation(evaluation, self._name))
        store = self._store
        encoded = store.encode(self._name, info) if info_given else ""
        now = self._clock()
        pending = store.pending()
        outbox = store.outbox
        if pending is None and outbox is None:
            self._send(info_given, encoded, checked, now)
        else:  # this copy changes now; Redis gets the write when the batch ends
            with self._lock:
                self._set_state(
                    self._version,
                    encoded if info_given else json.dumps(self._info),
                    checked or repr(self._evaluation),
                    now,
                )
                if outbox is not None:  # out until Redis answers (landed)
                    self._in_flight += 1
            write = PendingWrite(self, info_given, encoded, checked, now)
            if pending is not None:
                pending.append(write)
            elif outbox is not None:  # outside a batch: a batch of one, after the others
                outbox.put([write])
        if self._observers:
            self._notify()

    def send_alone(self, write: PendingWrite) -> None:
        """Send a write of a batch on its own, recovering first when Redis asks to."""
        self._send(write.info_given, write.encoded, write.evaluation, write.timestamp)

    def settle(
        self, version: int, info: bytes | str, evaluation: bytes | str, timestamp: float
    ) -> None:
        """Take the version (and state) Redis gave a write of this node's sent in a batch."""
        with self._lock:
            self._settle_locked(version, info, evaluation, timestamp)

    def _settle_locked(
        self, version: int, info: bytes | str, evaluation: bytes | str, timestamp: float
    ) -> None:
        if self._in_flight:  # this copy holds a later write of this node's: the version only
            if self._landed is None or version > self._landed[0]:
                self._landed = (version, info, evaluation, timestamp)
            self._version = max(self._version, version)
        elif version > self._version:
            self._set_state(version, info, evaluation, timestamp)

    def landed(self, writes: int = 1) -> None:
        """Redis answered (or failed) ``writes`` queued writes; after the last, take the newest.

        A write-behind store's write is out from the moment it is made here until then.
        """
        notify = False
        with self._lock:
            self._in_flight -= writes
            if self._in_flight:
                return
            landed, stashed = self._landed, self._stashed
            self._landed = self._stashed = None
            if stashed is not None and stashed[0] > self._version:  # newer than its own
                self._set_state(*stashed)
                notify = True
            elif landed is not None and landed[0] >= self._version:
                self._set_state(*landed)
        if notify and self._observers:
            self._notify()

    def _send(self, info_given: bool, encoded: str, checked: str | None, now: float) -> None:
        store = self._store
        for _ in range(_ATTEMPTS):
            token = store.new_token()
            with self._lock:
                write = PendingWrite(self, info_given, encoded, checked, now)
                reply = store.write(self._name, store.write_args(write, token), token)
                if reply[0] == b"ok":
                    self._settle_locked(int(reply[1]), reply[2], reply[3], now)
                    return
            store.recover(self._name, reply)
        raise StoreError(
            f"memory {self._name!r}: Redis at {store.url} kept refusing the write "
            f"({reply[0]!r} {_ATTEMPTS} times)"
        )

    def adopt(
        self,
        version: int,
        info: bytes | str,
        evaluation: bytes | str,
        *,
        notify: bool = False,
        force: bool = False,
    ) -> None:
        """Take a state another node wrote (or Redis holds), if it is newer than this one's."""
        now = self._clock()
        with self._lock:
            if not force and version <= self._version:
                return  # this node already holds that write or a later one
            if not force and self._in_flight:  # taken once this node's own writes landed
                if self._stashed is None or version > self._stashed[0]:
                    self._stashed = (version, info, evaluation, now)
                return
            self._set_state(version, info, evaluation, now)
        if notify and self._observers:
            self._notify()

    def forget_version(self) -> None:
        """Start again below version 0 (after a drop): the next shared state is taken."""
        with self._lock:
            self._version = -1

    def _set_state(
        self, version: int, info: bytes | str, evaluation: bytes | str, now: float
    ) -> None:
        self._info = json.loads(info)
        self._evaluation = float(evaluation)
        self._version = version
        self._timestamp = now
