"""How a Redis store recovers: Redis lost data, restarted empty, or the namespace was dropped.

In every case the highest version wins: a memory Redis lost, or holds at a lower version, is
put back from the node; one Redis holds at a higher version is taken from Redis. After a
drop, every memory starts again from version 0.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from typing import Any, Protocol

from triune.errors import StoreError, WiringError
from triune.stores._redis_keys import RedisKeys
from triune.stores._shared_memory import SharedMemoryObject

log = logging.getLogger("triune.redis")


class RecoveringStore(Protocol):
    """What :class:`Recovery` asks of its store: its Redis, its shared memories, its keys."""

    node: int
    epoch: int
    url: str
    namespace: str
    scripts: dict[str, Any]
    client: Any
    shared: dict[str, SharedMemoryObject]
    unsettled: set[str]
    keys: RedisKeys

    @property
    def states_channel(self) -> str:
        """The channel this node's writes are published on."""
        ...

    def key(self, name: str) -> str:
        """The Redis key of the memory ``name``."""
        ...

    def names(self) -> list[str]:
        """Every memory of this node."""
        ...

    def call(self, name: str, command: Callable[[], Any]) -> Any:
        """Run a Redis command; a failure becomes a StoreError naming the memory."""
        ...


class Recovery:
    """Puts a :class:`~triune.stores.RedisStore` back in step with Redis (see the module).

    Args:
        store: The store it recovers.
    """

    def __init__(self, store: RecoveringStore) -> None:
        self._store = store
        self._recovering = threading.RLock()

    def recover(self, name: str, reply: list[Any]) -> None:
        """Act on a write that Redis sent back: a drop happened, or Redis lost data."""
        store = self._store
        kind = reply[0]
        if kind == b"dropped":
            self.restart(int(reply[1]))
        elif kind in (b"lost", b"behind"):
            log.warning(
                "RedisStore node %s: Redis holds less than this node of %r (its data was lost "
                "or flushed): putting this node's memories back",
                store.node,
                name,
            )
            self.resynchronize()
        else:
            raise StoreError(f"memory {name!r}: Redis answered {kind!r} to a write")

    def resynchronize(self) -> None:
        """Put every shared memory back in step with Redis: the highest version wins.

        A memory Redis lost (or holds at a lower version) is put back from this node; one
        Redis holds at a higher version is taken from Redis.
        """
        store = self._store
        with self._recovering:
            store.call(
                "(resync)",
                lambda: store.scripts["floor"](keys=[store.keys.of("nodes")], args=[store.node]),
            )
            for name in store.names():
                if name not in store.shared:
                    self.claim_local(name)
            for name, memory in list(store.shared.items()):
                self._republish(name, memory)
                store.unsettled.discard(name)

    def _republish(self, name: str, memory: SharedMemoryObject) -> None:
        store = self._store
        keys = [
            store.key(name),
            store.states_channel,
            store.keys.of("epoch"),
            store.keys.of("names:shared"),
        ]
        version, info, evaluation = memory.state()
        reply = store.call(
            name,
            lambda: store.scripts["republish"](
                keys=keys, args=[version, info, evaluation, store.node, store.epoch, name]
            ),
        )
        if reply[0] == b"dropped":
            self.restart(int(reply[1]))
            return
        held = int(reply[1])
        if int(reply[4]):
            log.warning(
                "RedisStore node %s: put memory %r back at version %s", store.node, name, held
            )
        memory.adopt(held, reply[2], reply[3], notify=held > version, force=held >= version)

    def restart(self, epoch: int) -> None:
        """The namespace was dropped: every memory starts again from version 0."""
        store = self._store
        with self._recovering:
            if epoch <= store.epoch:
                return
            log.info("RedisStore node %s: the namespace was dropped; starting again", store.node)
            store.epoch = epoch
            for name, memory in list(store.shared.items()):
                memory.forget_version()
                _, info, evaluation = memory.state()
                state = self.create_shared(name, info, evaluation)
                memory.adopt(int(state[1]), state[2], state[3], notify=True)

    def check_namespace(self) -> None:
        """Check that Redis still holds the namespace; put this node's memories back if not.

        A memory with a write whose answer never came takes what Redis holds now (the
        write applied after all, or not).
        """
        store = self._store
        with self._recovering:
            for name in sorted(store.unsettled):
                memory = store.shared.get(name)
                if memory is not None:
                    self._republish(name, memory)
                store.unsettled.discard(name)
        epoch, nodes = store.client.mget(store.keys.of("epoch"), store.keys.of("nodes"))
        if nodes is None or int(nodes) < store.node:  # lost: a new node could take this number
            store.scripts["floor"](keys=[store.keys.of("nodes")], args=[store.node])
        if store.shared and epoch is None:
            log.warning(
                "RedisStore node %s: Redis at %s lost the namespace %r (flushed, or restarted "
                "without persistence): putting this node's memories back",
                store.node,
                store.url,
                store.namespace,
            )
            self.resynchronize()

    def claim_local(self, name: str) -> bool:
        """Mark ``name`` as kept in process; False when another node shares it."""
        store = self._store
        keys = [store.keys.of("names:shared"), store.keys.of("names:local")]
        return bool(
            int(store.call(name, lambda: store.scripts["claim_local"](keys=keys, args=[name])))
        )

    def create_shared(self, name: str, encoded: str, evaluation: str) -> list[Any]:
        """Create ``name`` in Redis (or find it there); its state, as the create script gives it."""
        store = self._store
        keys = [
            store.key(name),
            store.keys.of("names:shared"),
            store.keys.of("names:local"),
            store.keys.of("epoch"),
        ]
        for _ in range(3):
            state = store.call(
                name,
                lambda: store.scripts["create"](
                    keys=keys, args=[encoded, evaluation, name, store.epoch]
                ),
            )
            if state[0] == b"local":
                raise WiringError(
                    f"memory {name!r}: another node of namespace {store.namespace!r} keeps it "
                    "in its own process; share it there too, or pick another name"
                )
            if state[0] == b"ok":
                return list(state)
            self.restart(int(state[1]))
        raise StoreError(f"memory {name!r}: the namespace kept being dropped while creating it")

    def take(
        self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
    ) -> None:
        """Take a published state of memory ``name`` now.

        A write (kind 0), a checkpoint put back (1, taken as it is) or a state a node put back (2,
        which wins a tie when its node number is lower).
        """
        store = self._store
        memory = store.shared.get(name)
        if memory is None:
            return
        try:
            put_back = kind == 1 and writer != store.node  # a checkpoint, taken as it is
            won_tie = kind == 2 and writer < store.node and version == memory.version
            if put_back or won_tie:
                memory.adopt(version, info, evaluation, notify=True, force=True)
            elif writer != store.node:
                memory.adopt(version, info, evaluation, notify=True)
        except Exception:  # an observer that raises must not stop this node following
            log.exception("RedisStore node %s: an observer of %r raised", store.node, name)
