"""A RedisStore's listener: follows the other nodes, and reconnects when Redis goes away."""

from __future__ import annotations

import itertools
import json
import logging
import threading
import time
from collections.abc import Callable
from typing import Any, Protocol

from triune.errors import StoreError
from triune.stores._redis_keys import RedisKeys

log = logging.getLogger("triune.redis")


def text(value: bytes | str) -> str:
    """Redis's bytes as text."""
    return value.decode("utf-8") if isinstance(value, bytes) else value


class ListenedStore(Protocol):
    """What a :class:`RedisListener` asks of its store: its channels, and where states go."""

    node: int
    url: str
    namespace: str
    keys: RedisKeys

    @property
    def closed(self) -> bool:
        """Whether the store was closed."""
        ...

    def apply(
        self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
    ) -> None:
        """Take a published state of memory ``name`` (or hold it while a cycle runs)."""
        ...

    def restart(self, epoch: int) -> None:
        """The namespace was dropped: every memory starts again from version 0."""
        ...

    def call(self, name: str, command: Callable[[], Any]) -> Any:
        """Run a Redis command; a failure becomes a StoreError naming the memory."""
        ...

    def resynchronize(self) -> None:
        """Put every shared memory back in step with Redis."""
        ...

    def check_namespace(self) -> None:
        """Check that Redis still holds the namespace."""
        ...


class RedisListener:
    """Subscribes to the other nodes' writes, hands each to the store, keeps the link alive.

    When the connection breaks it says so (:attr:`connected`, :attr:`error`), reconnects
    with backoff (``delay`` doubling up to ``most``), subscribes again and has the store
    resynchronize. Every ``check_interval`` seconds it has the store check that Redis still
    holds the namespace.
    """

    def __init__(
        self,
        store: ListenedStore,
        client: Any,
        *,
        timeout: float,
        delay: float,
        most: float,
        check_interval: float,
        errors: tuple[type[Exception], ...],
    ) -> None:
        self.store = store
        self.client = client
        self.timeout = timeout
        self.delay, self.most = delay, most
        self.check_interval = check_interval
        self.errors = errors
        self.connected = threading.Event()
        self.error: BaseException | None = None
        self._synced = 0
        self._sync_tokens = itertools.count(1)
        self._synced_changed = threading.Condition()
        self._stop = threading.Event()
        self._states = store.keys.states_prefix
        self._pubsub = self._subscribe()
        self.connected.set()
        self._thread = threading.Thread(
            target=self._listen,
            name=f"triune-redis-{store.namespace}-{store.node}",
            daemon=True,
        )

    def start(self) -> None:
        """Start following in a thread of its own."""
        self._thread.start()

    def sync(self, limit: float) -> None:
        """Send this node a marker and wait for it: every write published before has arrived.

        Raises:
            StoreError: not connected, the link was lost, or no marker within ``limit`` s.
        """
        store = self.store
        if not self.connected.wait(limit):
            raise StoreError(
                f"RedisStore node {store.node} is not connected to Redis at {store.url}: "
                f"{self.error}"
            )
        token = next(self._sync_tokens)
        store.call("(sync)", lambda: self.client.publish(store.keys.sync_channel, token))
        with self._synced_changed:
            arrived = self._synced_changed.wait_for(
                lambda: self._synced >= token or not self.connected.is_set(), timeout=limit
            )
        if not self.connected.is_set():
            raise StoreError(
                f"RedisStore node {store.node} lost Redis at {store.url}: {self.error}"
            )
        if not arrived:
            raise StoreError(f"RedisStore node {store.node}: sync did not complete in {limit} s")

    def close(self) -> None:
        """Stop following and close the subscription."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=self.timeout + self.most)
        self._pubsub.close()

    def _subscribe(self) -> Any:
        store = self.store
        pubsub = self.client.pubsub()
        try:
            patterns = store.keys.others_states()
            pubsub.psubscribe(*patterns)
            pubsub.subscribe(store.keys.sync_channel, store.keys.control_channel)
            # Until Redis confirms them, a write published meanwhile could pass this node by.
            deadline = time.monotonic() + self.timeout
            count = len(patterns) + 2
            while count:
                if time.monotonic() > deadline:
                    raise StoreError("the subscriptions were not confirmed")
                message = pubsub.get_message(timeout=0.05)
                if message is not None and message["type"] in ("subscribe", "psubscribe"):
                    count -= 1
        except BaseException:
            pubsub.close()
            raise
        return pubsub

    def _listen(self) -> None:
        checked = time.monotonic()
        while not self._stop.is_set():
            try:
                message = self._pubsub.get_message(timeout=0.05)
                if message is not None and message["type"] in ("message", "pmessage"):
                    self._receive(text(message["channel"]), message["data"])
                if time.monotonic() - checked >= self.check_interval:
                    checked = time.monotonic()
                    self.store.check_namespace()
            except (StoreError, self.errors[0]) as exc:
                if self.store.closed:  # closed while a message was being taken: nothing lost
                    return
                self._lost(exc)
            except Exception:  # the listener must not die silently
                log.exception("RedisStore node %s: a message could not be applied", self.store.node)

    def _receive(self, channel: str, data: bytes | str) -> None:
        store = self.store
        if channel.startswith(self._states):
            if not channel[len(self._states) :].isdigit():
                return  # a namespace whose name goes on from this one's, as "lab:states:1x"
            writer, kind, *states = json.loads(data)
            for at in range(0, len(states), 4):
                name, version, info, evaluation = states[at : at + 4]
                store.apply(name, int(version), info, evaluation, int(writer), int(kind))
        elif channel == store.keys.sync_channel:
            with self._synced_changed:
                self._synced = max(self._synced, int(data))
                self._synced_changed.notify_all()
        elif channel == store.keys.control_channel:
            store.restart(int(data))

    def _lost(self, exc: BaseException) -> None:
        """The connection broke: reconnect with backoff, listen again, resynchronize."""
        node, url = self.store.node, self.store.url
        with self._synced_changed:
            self.error = exc
            self.connected.clear()
            self._synced_changed.notify_all()
        log.warning("RedisStore node %s lost Redis at %s: %s; reconnecting", node, url, exc)
        delay = self.delay
        while not self._stop.wait(delay):
            try:
                self._pubsub.close()
                self._pubsub = self._subscribe()
                self.store.resynchronize()
            except (StoreError, self.errors[0]) as again:
                self.error = again
                delay = min(2 * delay, self.most)
                continue
            self.error = None
            self.connected.set()
            log.warning("RedisStore node %s is back in step with Redis at %s", node, url)
            return
