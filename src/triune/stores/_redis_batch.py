"""How a :class:`~triune.core.RedisStore` sends a batch's writes: one script call, one message.

A write made inside a batch (a stepped cycle, a real-time turn) changes the writer's copy at
once and waits in the batch; when the batch ends, every waiting write goes to Redis in one
call of the write script, which makes them one after another, so each takes its own shared
version in the order it was made, and no other node's write comes between them; one message
carries them all to the other nodes. With coalescing, the writes of one memory in one batch
become a single write of its last info and last evaluation. When Redis refuses a write (a
drop, lost data), it and the writes after it are made again alone, in order, through the path
that recovers first.

While a stepped cycle runs, the writes other nodes publish are held and taken when it ends,
after its own writes are sent: every codelet of a cycle sees the same state of the others.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass
from types import TracebackType
from typing import TYPE_CHECKING, Any

from triune.errors import StoreError
from triune.stores._redis_outbox import Outbox

if TYPE_CHECKING:
    from triune.stores._shared_memory import SharedMemoryObject

Published = tuple[str, int, str, str, int, int]
"""A state another node published: name, version, info, evaluation, writer, kind."""


@dataclass
class PendingWrite:
    """A write made in a batch, not yet sent."""

    memory: SharedMemoryObject
    info_given: bool
    encoded: str
    evaluation: str | None
    timestamp: float
    made: int = 1
    """The writes of the memory it stands for (more than one once coalesced)."""


class Batching:
    """The part of :class:`~triune.core.RedisStore` that groups writes and holds remote ones."""

    node: int
    epoch: int
    url: str
    scripts: dict[str, Any]
    coalesce: bool
    batches: bool
    _client: Any
    _timeout: float
    _redis_errors: tuple[type[Exception], ...]
    _unsettled: set[str]

    if TYPE_CHECKING:  # the store's own, documented there

        def key(self, name: str) -> str: ...

        @property
        def states_channel(self) -> str: ...

        def _keys(self, what: str) -> str: ...

        def new_token(self) -> str: ...

        def call(self, name: str, command: Callable[[], Any]) -> Any: ...

        def take(
            self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
        ) -> None: ...

    def _start_batching(self, batching: bool) -> None:
        self.batches = batching
        self._local = threading.local()
        self._held: list[Published] | None = None
        self._held_lock = threading.Lock()
        self.outbox: Outbox | None = None
        """With write-behind, the writes not yet sent (see :mod:`._redis_outbox`)."""

    def _write_behind(self) -> None:
        """Send batches from a thread of their own, without waiting for Redis's answer."""
        if self.batches:
            name = f"RedisStore node {self.node} write-behind"
            self.outbox = Outbox(self.send_in_order, name, self._timeout)

    def batch(self, hold_remote: bool = False) -> AbstractContextManager[None]:
        """Group this thread's writes until the block ends; send them in one round trip then.

        With ``hold_remote`` the writes of other nodes are also held until then. A batch
        inside a batch of the same thread belongs to the outer one. Made with
        ``batching=False``, a store sends each write when it is made, and a batch changes
        nothing.

        Raises:
            StoreError: when the block ends, Redis failed: the writes may not have reached
                it, and this node takes whatever Redis holds for those memories once it
                answers again.
        """
        return _Batch(self, hold_remote)

    def pending(self) -> list[PendingWrite] | None:
        """This thread's open batch, or ``None`` outside one."""
        return getattr(self._local, "pending", None) if self.batches else None

    def publish_held(self, state: Published) -> bool:
        """Hold a state another node published, while a cycle runs; False if none runs."""
        with self._held_lock:
            if self._held is None:
                return False
            self._held.append(state)
            return True

    def _hold(self) -> None:
        with self._held_lock:
            if self._held is None:
                self._held = []

    def _release(self) -> None:
        while True:
            with self._held_lock:
                held = self._held
                if not held:
                    self._held = None
                    return
                self._held = []
            for state in held:
                self.take(*state)

    def send(self, writes: list[PendingWrite]) -> None:
        """Send a batch's writes in one run of the write script (coalesced, if the store is)."""
        self.send_in_order(_coalesced(writes) if self.coalesce else writes)

    def send_in_order(self, writes: list[PendingWrite]) -> None:
        """Send ``writes`` in one run of the write script; take the versions Redis gives back."""
        if not writes:
            return
        names = [w.memory.name for w in writes]
        try:
            reply = self.run_write(names, [self.write_args(w, self.new_token()) for w in writes])
        except self._redis_errors as exc:
            self._unsettled.update(names)
            shown = ", ".join(map(repr, sorted(set(names))))
            raise StoreError(
                f"RedisStore node {self.node}: Redis at {self.url} failed while taking "
                f"{len(writes)} writes of {shown}: they may not have "
                f"reached it, and this node takes whatever Redis holds for them once it "
                f"answers again ({exc})"
            ) from exc
        kind = reply[0]
        states = reply[1:] if kind == b"ok" else reply[2:] if kind == b"behind" else []
        made = len(states) // 3
        for w, at in zip(writes, range(0, len(states), 3), strict=False):
            w.memory.settle(int(states[at]), states[at + 1], states[at + 2], w.timestamp)
        for w in writes[made:]:  # a drop, lost data: each recovers first, in order
            w.memory.send_alone(w)

    def run_write(self, names: list[str], each: list[list[str | int | bool]]) -> Any:
        """Run the write script on the writes ``each`` (of the memories ``names``), in order."""
        keys = [self._keys("epoch"), self.states_channel, *map(self.key, names)]
        return self.scripts["write"](keys=keys, args=[self.node, self.epoch, json.dumps(each)])

    def write_args(self, write: PendingWrite, token: str) -> list[str | int | bool]:
        """What the write script takes of ``write``, from its memory's version now."""
        return [
            write.memory.name,
            write.encoded if write.info_given else False,
            False if write.evaluation is None else write.evaluation,
            write.memory.version,
            token,
        ]


def _coalesced(writes: list[PendingWrite]) -> list[PendingWrite]:
    """One write per memory, at the place of its last: its last info and last evaluation."""
    merged: dict[str, PendingWrite] = {}
    for w in writes:
        before = merged.pop(w.memory.name, None)
        if before is not None:
            w = PendingWrite(
                w.memory,
                w.info_given or before.info_given,
                w.encoded if w.info_given else before.encoded,
                w.evaluation if w.evaluation is not None else before.evaluation,
                w.timestamp,
                before.made + w.made,
            )
        merged[w.memory.name] = w
    return list(merged.values())


class _Batch(AbstractContextManager[None]):
    __slots__ = ("_hold_remote", "_outer", "_store")

    def __init__(self, store: Batching, hold_remote: bool) -> None:
        self._store = store
        self._hold_remote = hold_remote
        self._outer = False

    def __enter__(self) -> None:
        store = self._store
        if not store.batches or getattr(store._local, "pending", None) is not None:
            return
        self._outer = True
        store._local.pending = []
        if self._hold_remote:
            store._hold()

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if not self._outer:
            return
        store = self._store
        writes: list[PendingWrite] = store._local.pending
        store._local.pending = None
        try:  # also when the block raised: its writes are made here
            if store.outbox is None:
                store.send(writes)
            elif writes:  # coalesced batch by batch, though several may go in one call
                store.outbox.put(_coalesced(writes) if store.coalesce else writes)
        finally:
            if self._hold_remote:
                store._release()
