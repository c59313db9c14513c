"""How a Redis store recovers: Redis lost data, restarted empty, or the namespace was dropped.

In every case the highest version wins: a memory Redis lost, or holds at a lower version, is
put back from the node; one Redis holds at a higher version is taken from Redis. After a
drop, every memory starts again from version 0.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from triune.errors import StoreError
from triune.stores._shared_memory import SharedMemoryObject

log = logging.getLogger("triune.redis")


class Recovery:
    """The part of :class:`~triune.core.RedisStore` that puts it back in step with Redis."""

    node: int
    epoch: int
    url: str
    namespace: str
    scripts: dict[str, Any]
    _client: Any
    _objects: dict[str, SharedMemoryObject]
    _unsettled: set[str]
    _recovering: threading.RLock

    if TYPE_CHECKING:  # the store's own, documented there

        def _keys(self, what: str) -> str: ...

        def key(self, name: str) -> str: ...

        @property
        def states_channel(self) -> str: ...

        def names(self) -> list[str]: ...

        def call(self, name: str, command: Callable[[], Any]) -> Any: ...

        def _claim_local(self, name: str) -> bool: ...

        def _create(self, name: str, encoded: str, evaluation: str) -> list[Any]: ...

    def recover(self, name: str, reply: list[Any]) -> None:
        """Act on a write that Redis sent back: a drop happened, or Redis lost data."""
        kind = reply[0]
        if kind == b"dropped":
            self.restart(int(reply[1]))
        elif kind in (b"lost", b"behind"):
            log.warning(
                "RedisStore node %s: Redis holds less than this node of %r (its data was lost "
                "or flushed): putting this node's memories back",
                self.node,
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
        with self._recovering:
            self.call(
                "(resync)",
                lambda: self.scripts["floor"](keys=[self._keys("nodes")], args=[self.node]),
            )
            for name in self.names():
                if name not in self._objects:
                    self._claim_local(name)
            for name, memory in list(self._objects.items()):
                self._republish(name, memory)
                self._unsettled.discard(name)

    def _republish(self, name: str, memory: SharedMemoryObject) -> None:
        keys = [
            self.key(name),
            self.states_channel,
            self._keys("epoch"),
            self._keys("names:shared"),
        ]
        version, info, evaluation = memory.state()
        reply = self.call(
            name,
            lambda: self.scripts["republish"](
                keys=keys, args=[version, info, evaluation, self.node, self.epoch, name]
            ),
        )
        if reply[0] == b"dropped":
            self.restart(int(reply[1]))
            return
        held = int(reply[1])
        if int(reply[4]):
            log.warning(
                "RedisStore node %s: put memory %r back at version %s", self.node, name, held
            )
        memory.adopt(held, reply[2], reply[3], notify=held > version, force=held >= version)

    def restart(self, epoch: int) -> None:
        """The namespace was dropped: every memory starts again from version 0."""
        with self._recovering:
            if epoch <= self.epoch:
                return
            log.info("RedisStore node %s: the namespace was dropped; starting again", self.node)
            self.epoch = epoch
            for name, memory in list(self._objects.items()):
                memory.forget_version()
                _, info, evaluation = memory.state()
                state = self._create(name, info, evaluation)
                memory.adopt(int(state[1]), state[2], state[3], notify=True)

    def check_namespace(self) -> None:
        """Check that Redis still holds the namespace; put this node's memories back if not.

        A memory with a write whose answer never came takes what Redis holds now (the
        write applied after all, or not).
        """
        with self._recovering:
            for name in sorted(self._unsettled):
                memory = self._objects.get(name)
                if memory is not None:
                    self._republish(name, memory)
                self._unsettled.discard(name)
        epoch, nodes = self._client.mget(self._keys("epoch"), self._keys("nodes"))
        if nodes is None or int(nodes) < self.node:  # lost: a new node could take this number
            self.scripts["floor"](keys=[self._keys("nodes")], args=[self.node])
        if self._objects and epoch is None:
            log.warning(
                "RedisStore node %s: Redis at %s lost the namespace %r (flushed, or restarted "
                "without persistence): putting this node's memories back",
                self.node,
                self.url,
                self.namespace,
            )
            self.resynchronize()
