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
import logging
import threading
from collections.abc import Callable
from contextlib import AbstractContextManager
from types import TracebackType
from typing import Any, Protocol

from triune.errors import StoreError
from triune.stores._redis_keys import RedisKeys
from triune.stores._redis_listener import text
from triune.stores._redis_outbox import Outbox
from triune.stores._redis_pending import PendingWrite, Published

log = logging.getLogger("triune.redis")


class BatchTarget(Protocol):
    """What a :class:`Batcher` asks of its store: where and how a batch's writes go."""

    node: int
    epoch: int
    url: str
    scripts: dict[str, Any]
    redis_errors: tuple[type[Exception], ...]
    timeout_errors: tuple[type[Exception], ...]
    timeout: float
    client: Any
    keys: RedisKeys

    @property
    def states_channel(self) -> str:
        """The channel this node's writes are published on."""
        ...

    def key(self, name: str) -> str:
        """The Redis key of the memory ``name``."""
        ...

    def new_token(self) -> str:
        """A mark no other write carries."""
        ...

    def unsettle(self, names: list[str]) -> None:
        """Note that writes of ``names`` got no answer (they may yet be applied)."""
        ...

    def call(self, name: str, command: Callable[[], Any]) -> Any:
        """Run a Redis command; a failure becomes a StoreError naming the memory."""
        ...

    def take(
        self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
    ) -> None:
        """Take a published state of memory ``name`` now."""
        ...


class Batcher:
    """Groups a store's writes into batches and holds other nodes' writes while a cycle runs.

    Args:
        target: The store the writes go through.
        batching: Whether writes are grouped at all (else each is sent when made).
        coalesce: Whether the writes of one memory in one batch become one.
    """

    def __init__(self, target: BatchTarget, *, batching: bool, coalesce: bool) -> None:
        self._target = target
        self.batching = batching
        self.coalesce = coalesce
        self._local = threading.local()
        self._held: list[Published] | None = None
        self._held_lock = threading.Lock()
        self.outbox: Outbox | None = None
        """With write-behind, the writes not yet sent (see :mod:`._redis_outbox`)."""

    def write_behind(self, timeout: float) -> None:
        """Send batches from a thread of their own, without waiting for Redis's answer."""
        if self.batching:
            name = f"RedisStore node {self._target.node} write-behind"
            self.outbox = Outbox(self.send_in_order, name, timeout)

    def batch(self, hold_remote: bool = False) -> AbstractContextManager[None]:
        """Group this thread's writes until the block ends (see ``RedisStore.batch``)."""
        return _Batch(self, hold_remote)

    def pending(self) -> list[PendingWrite] | None:
        """This thread's open batch, or ``None`` outside one."""
        return getattr(self._local, "pending", None) if self.batching else None

    def open(self, hold_remote: bool) -> bool:
        """Open a batch for this thread; False when one is open already (or none groups)."""
        if not self.batching or getattr(self._local, "pending", None) is not None:
            return False
        self._local.pending = []
        if hold_remote:
            with self._held_lock:
                if self._held is None:
                    self._held = []
        return True

    def close(self, hold_remote: bool) -> None:
        """Close this thread's batch: send its writes (or queue them), then take what was held."""
        writes: list[PendingWrite] = self._local.pending
        self._local.pending = None
        try:  # also when the block raised: its writes are made here
            if self.outbox is None:
                self.send(writes)
            elif writes:  # coalesced batch by batch, though several may go in one call
                self.outbox.put(_coalesced(writes) if self.coalesce else writes)
        finally:
            if hold_remote:
                self._release()

    def publish_held(self, state: Published) -> bool:
        """Hold a state another node published, while a cycle runs; False if none runs."""
        with self._held_lock:
            if self._held is None:
                return False
            self._held.append(state)
            return True

    def _release(self) -> None:
        while True:
            with self._held_lock:
                held = self._held
                if not held:
                    self._held = None
                    return
                self._held = []
            for state in held:
                self._target.take(*state)

    def send(self, writes: list[PendingWrite]) -> None:
        """Send a batch's writes in one run of the write script (coalesced, if the store is)."""
        self.send_in_order(_coalesced(writes) if self.coalesce else writes)

    def send_in_order(self, writes: list[PendingWrite]) -> None:
        """Send ``writes`` in one run of the write script; take the versions Redis gives back."""
        if not writes:
            return
        target = self._target
        names = [w.memory.name for w in writes]
        try:
            reply = self.run_write(names, [self.write_args(w, target.new_token()) for w in writes])
        except target.redis_errors as exc:
            target.unsettle(names)
            shown = ", ".join(map(repr, sorted(set(names))))
            raise StoreError(
                f"RedisStore node {target.node}: Redis at {target.url} failed while taking "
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

    def write_one(self, name: str, args: list[str | int | bool], token: str) -> list[Any]:
        """Run the write script for one write; after a timeout, read back whether it was applied."""
        target = self._target
        try:
            return list(target.call(name, lambda: self.run_write([name], [args])))
        except StoreError as exc:
            if not isinstance(exc.__cause__, target.timeout_errors):
                raise
        try:
            held = target.client.hmget(target.key(name), "version", "info", "evaluation", "token")
        except target.redis_errors as exc:
            target.unsettle([name])
            raise StoreError(
                f"memory {name!r}: Redis at {target.url} did not answer within {target.timeout} s; "
                "the write may still be applied: this node takes whatever Redis holds once "
                f"it answers again ({exc})"
            ) from exc
        if held[3] is not None and text(held[3]) == token:
            log.warning("memory %r: the write was applied though Redis answered late", name)
            return [b"ok", held[0], held[1], held[2]]
        raise StoreError(
            f"memory {name!r}: Redis at {target.url} timed out and the write was not applied"
        )

    def run_write(self, names: list[str], each: list[list[str | int | bool]]) -> Any:
        """Run the write script on the writes ``each`` (of the memories ``names``), in order."""
        target = self._target
        keys = [target.keys.of("epoch"), target.states_channel, *map(target.key, names)]
        return target.scripts["write"](
            keys=keys, args=[target.node, target.epoch, json.dumps(each)]
        )

    @staticmethod
    def write_args(write: PendingWrite, token: str) -> list[str | int | bool]:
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
    __slots__ = ("_batcher", "_hold_remote", "_outer")

    def __init__(self, batcher: Batcher, hold_remote: bool) -> None:
        self._batcher = batcher
        self._hold_remote = hold_remote
        self._outer = False

    def __enter__(self) -> None:
        self._outer = self._batcher.open(self._hold_remote)

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if self._outer:
            self._batcher.close(self._hold_remote)
