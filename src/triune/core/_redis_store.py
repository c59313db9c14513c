"""A memory store shared through Redis: minds in several processes share memory objects."""

from __future__ import annotations

import itertools
import json
import logging
import threading
import time
from collections.abc import Callable, Collection
from typing import TYPE_CHECKING, Any

from triune.core._memory import check_evaluation
from triune.core._memory_object import Clock, MemoryObject, Reading
from triune.core._store import InProcessStore
from triune.errors import StoreError, ValidationError

if TYPE_CHECKING:
    import redis

log = logging.getLogger(__name__)

# Creating adopts the shared state when another node created the memory first; creating is not
# a write, so the version stays whatever it is.
_CREATE = """
if redis.call('EXISTS', KEYS[1]) == 0 then
  redis.call('HSET', KEYS[1], 'version', 0, 'info', ARGV[1], 'evaluation', ARGV[2])
end
return redis.call('HMGET', KEYS[1], 'version', 'info', 'evaluation')
"""

# One write, atomically: the version counts the writes of every node, and the message carries
# the whole new state, so that a node applies it without asking Redis again. ARGV: has info,
# info, has evaluation, evaluation, writer node.
_WRITE = """
local version = redis.call('HINCRBY', KEYS[1], 'version', 1)
if ARGV[1] == '1' then redis.call('HSET', KEYS[1], 'info', ARGV[2]) end
if ARGV[3] == '1' then redis.call('HSET', KEYS[1], 'evaluation', ARGV[4]) end
local state = redis.call('HMGET', KEYS[1], 'info', 'evaluation')
redis.call('PUBLISH', KEYS[2], cjson.encode({version, state[1], state[2], ARGV[5], 0}))
return {version, state[1], state[2]}
"""

# A checkpoint's reading, put back as the shared state; the last field of the message tells the
# other nodes to take it even though its version may be lower than theirs.
_RESTORE = """
redis.call('HSET', KEYS[1], 'version', ARGV[1], 'info', ARGV[2], 'evaluation', ARGV[3])
redis.call('PUBLISH', KEYS[2], cjson.encode({tonumber(ARGV[1]), ARGV[2], ARGV[3], ARGV[4], 1}))
return 1
"""


def _text(value: bytes | str) -> str:
    return value.decode("utf-8") if isinstance(value, bytes) else value


def _jsonable(value: object) -> object:
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist):
        return tolist()
    raise TypeError(f"{type(value).__name__} is not JSON")


class RedisStore(InProcessStore):
    """Memory objects shared by every mind that uses the same Redis server and namespace.

    Each mind (a *node*) keeps a local copy of every memory object it created; a write goes
    to Redis atomically, takes the next shared version, and is published to the other nodes,
    whose copies follow it (their observers and run-on-change codelets see it as a write).
    Reads are local and cost no round trip. Creating a memory that another node already
    shares adopts its current state. Memory containers stay local to their mind; their
    members may be shared memory objects.

    The info of a shared memory object goes through JSON, on every node alike, the writer's
    included: tuples come back as lists, numpy arrays as lists; anything else that JSON
    cannot hold is refused with a :class:`ValidationError` and nothing is written.

    Args:
        url: Where the Redis server is, for example ``redis://127.0.0.1:6379/0``.
        namespace: Minds that share memories use the same namespace; keys are
            ``triune:<namespace>:memory:<name>``.
        client: An existing ``redis.Redis`` client to use instead of ``url``.
        share: Which memory objects to share: the names, or a test on a name; the others
            stay in this process as plain memory objects. Default: every one.
        timeout: Seconds to wait for Redis before a call fails.

    Raises:
        StoreError: the server cannot be reached.
        ImportError: the ``redis`` package is missing (``pip install 'triune[redis]'``).

    Example::

        with RedisStore("redis://127.0.0.1:6379/0", namespace="lab") as store:
            mind = Mind(store=store)
            temperature = mind.create_memory_object("temperature", 20.0)
            store.sync()  # every write made anywhere before now has reached this mind
    """

    def __init__(
        self,
        url: str = "redis://127.0.0.1:6379/0",
        *,
        namespace: str = "default",
        client: redis.Redis | None = None,
        share: Collection[str] | Callable[[str], bool] | None = None,
        timeout: float = 5.0,
    ) -> None:
        super().__init__()
        try:
            import redis
        except ImportError as exc:
            raise ImportError(
                "RedisStore needs the redis package: pip install 'triune[redis]'"
            ) from exc
        if not isinstance(namespace, str) or not namespace.strip():
            raise ValidationError(
                f"RedisStore: namespace must be a non-empty string, got {namespace!r}"
            )
        self._redis_errors: tuple[type[BaseException], ...] = (redis.RedisError,)
        self._prefix = f"triune:{namespace}"
        self.namespace = namespace
        self.url = url if client is None else repr(client)
        self._client = client or redis.Redis.from_url(
            url, socket_timeout=timeout, socket_connect_timeout=timeout
        )
        self._timeout = timeout
        if share is None or callable(share):
            self._shares = share or (lambda _name: True)
        else:
            names = frozenset(share)
            self._shares = names.__contains__
        self._objects: dict[str, SharedMemoryObject] = {}
        self._sync_tokens = itertools.count(1)
        self._synced = 0
        self._synced_changed = threading.Condition()
        self._stop = threading.Event()
        self.error: BaseException | None = None
        """The exception that stopped this node from following the others, if any."""
        try:
            self.node = int(self._client.incr(f"{self._prefix}:nodes"))
            self._create = self._client.register_script(_CREATE)
            self._write = self._client.register_script(_WRITE)
            self._restore = self._client.register_script(_RESTORE)
            self._pubsub = self._client.pubsub()
            self._pubsub.psubscribe(self._channel("*"))
            self._pubsub.subscribe(self._sync_channel)
            self._await_subscriptions(2)
        except (redis.RedisError, StoreError) as exc:
            self._client.close()
            raise StoreError(f"RedisStore: cannot reach Redis at {self.url}: {exc}") from exc
        self._listener = threading.Thread(
            target=self._listen, name=f"triune-redis-{namespace}-{self.node}", daemon=True
        )
        self._listener.start()

    def _await_subscriptions(self, count: int) -> None:
        # Until Redis confirms them, a write published meanwhile could pass this node by.
        deadline = time.monotonic() + self._timeout
        while count:
            if time.monotonic() > deadline:
                raise StoreError("the subscriptions were not confirmed")
            message = self._pubsub.get_message(timeout=0.05)
            if message is not None and message["type"] in ("subscribe", "psubscribe"):
                count -= 1

    @property
    def _sync_channel(self) -> str:
        return f"{self._prefix}:sync:{self.node}"

    def create_object(self, name: str, info: Any, evaluation: float, clock: Clock) -> MemoryObject:
        """Create the shared memory object ``name``, or adopt its state if it exists in Redis.

        A name this store does not share makes a plain, in-process memory object.
        """
        if not self._shares(name):
            return super().create_object(name, info, evaluation, clock)
        self._check_free(name)
        encoded = self.encode(name, info)
        checked = repr(check_evaluation(evaluation, name))
        memory = SharedMemoryObject(self, name, clock)
        # Followed before it is read, so that no write between the two is missed.
        self._objects[name] = memory
        try:
            state = self._call(
                name, lambda: self._create(keys=[self._key(name)], args=[encoded, checked])
            )
        except StoreError:
            del self._objects[name]
            raise
        memory._adopt(int(state[0]), state[1], state[2])
        self._keep(memory)
        return memory

    def remove(self, name: str) -> None:
        """Forget ``name`` in this mind; it stays in Redis for the other nodes."""
        super().remove(name)
        self._objects.pop(name, None)

    def sync(self, timeout: float | None = None) -> None:
        """Return once every write published before this call has reached this mind.

        Redis delivers a subscriber's messages in the order they were published, so a
        marker this node sends to itself arrives after every earlier write.

        Raises:
            StoreError: the marker did not come back within ``timeout`` seconds (default:
                the store's timeout), or this node stopped following the others.
        """
        token = next(self._sync_tokens)
        self._call("(sync)", lambda: self._client.publish(self._sync_channel, token))
        limit = self._timeout if timeout is None else timeout
        with self._synced_changed:
            arrived = self._synced_changed.wait_for(
                lambda: self._synced >= token or self.error is not None, timeout=limit
            )
        if self.error is not None:
            raise StoreError(f"RedisStore node {self.node} stopped listening: {self.error}")
        if not arrived:
            raise StoreError(f"RedisStore node {self.node}: sync did not complete in {limit} s")

    def shared_names(self) -> list[str]:
        """The names of every memory object shared in this namespace, by any node, sorted."""
        start = len(self._key(""))
        keys = self._call("(names)", lambda: self._client.keys(self._key("*")))
        return sorted(_text(key)[start:] for key in keys)

    def drop(self) -> None:
        """Delete every shared memory of this namespace from Redis; local copies stay as they are.

        The node counter stays, so that a node started later never takes a running one's number
        (it would take that node's writes for its own and ignore them).
        """
        keys = self._call("(drop)", lambda: self._client.keys(self._key("*")))
        if keys:
            self._call("(drop)", lambda: self._client.delete(*keys))

    def close(self) -> None:
        """Stop following the other nodes and close the connections; idempotent."""
        if self._stop.is_set():
            return
        self._stop.set()
        self._listener.join(timeout=self._timeout)
        self._pubsub.close()
        self._client.close()

    def __enter__(self) -> RedisStore:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def encode(self, name: str, info: Any) -> str:
        """Return ``info`` as the JSON text Redis keeps, or raise naming the memory."""
        try:
            return json.dumps(info, default=_jsonable)
        except (TypeError, ValueError) as exc:
            raise ValidationError(
                f"memory {name!r}: a shared memory's info must be JSON ({exc}); got {info!r}"
            ) from None

    def _key(self, name: str) -> str:
        return f"{self._prefix}:memory:{name}"

    def _channel(self, name: str) -> str:
        return f"{self._prefix}:write:{name}"

    def _call(self, name: str, command: Callable[[], Any]) -> Any:
        if self._stop.is_set():
            raise StoreError(f"memory {name!r}: the RedisStore is closed")
        try:
            return command()
        except self._redis_errors as exc:
            raise StoreError(f"memory {name!r}: Redis at {self.url} failed: {exc}") from exc

    def _listen(self) -> None:
        start = len(self._channel(""))
        try:
            while not self._stop.is_set():
                message = self._pubsub.get_message(timeout=0.05)
                if message is not None and message["type"] in ("message", "pmessage"):
                    self._receive(_text(message["channel"]), message["data"], start)
        except Exception as exc:  # the listener must not die silently
            if not self._stop.is_set():
                log.exception("RedisStore node %s stopped listening", self.node)
                with self._synced_changed:
                    self.error = exc
                    self._synced_changed.notify_all()

    def _receive(self, channel: str, data: bytes | str, start: int) -> None:
        if channel == self._sync_channel:
            with self._synced_changed:
                self._synced = max(self._synced, int(data))
                self._synced_changed.notify_all()
            return
        version, info, evaluation, writer, restored = json.loads(data)
        memory = self._objects.get(channel[start:])
        if memory is None or int(writer) == self.node:
            return
        try:
            memory._adopt(int(version), info, evaluation, notify=True, force=bool(restored))
        except Exception:  # an observer that raises must not stop this node following
            log.exception("RedisStore node %s: an observer of %r raised", self.node, memory.name)


class SharedMemoryObject(MemoryObject):
    """A memory object whose writes go through a :class:`RedisStore` to every node.

    Made by :meth:`RedisStore.create_object` (that is, by ``mind.create_memory_object``);
    codelets use it as any memory object.
    """

    __slots__ = ("_store",)

    def __init__(self, store: RedisStore, name: str, clock: Clock) -> None:
        super().__init__(name, None, 0.0, clock=clock)
        self._store = store
        self._version = -1  # below any shared version, until the store adopts the first

    @property
    def evaluation(self) -> float:
        """The evaluation; assigning to it is a write that keeps the info."""
        return self._evaluation

    @evaluation.setter
    def evaluation(self, value: float) -> None:
        self._publish(None, value, info_given=False)

    def set(self, info: Any, evaluation: float | None = None) -> None:
        """Write ``info`` (and ``evaluation``) to every node, then notify the observers.

        Raises:
            ValidationError: ``info`` is not JSON or ``evaluation`` not a finite number;
                nothing is written.
            StoreError: Redis failed; nothing is written.
        """
        self._publish(info, evaluation, info_given=True)

    def restore(self, reading: Reading) -> None:
        """Put a checkpoint's reading back, here and on every node, without notifying here."""
        store = self._store
        encoded = store.encode(self._name, reading.info)
        evaluation = repr(check_evaluation(reading.evaluation, self._name))
        keys = [store._key(self._name), store._channel(self._name)]
        args: list[str | int] = [int(reading.version), encoded, evaluation, store.node]
        with self._lock:
            store._call(self._name, lambda: store._restore(keys=keys, args=args))
            self._set_state(int(reading.version), encoded, evaluation, float(reading.timestamp))

    def _publish(self, info: Any, evaluation: float | None, *, info_given: bool) -> None:
        checked = None if evaluation is None else repr(check_evaluation(evaluation, self._name))
        store = self._store
        keys = [store._key(self._name), store._channel(self._name)]
        args: list[str | int] = [
            int(info_given),
            store.encode(self._name, info) if info_given else "",
            int(checked is not None),
            checked or "",
            store.node,
        ]
        now = self._clock()
        with self._lock:
            state = store._call(self._name, lambda: store._write(keys=keys, args=args))
            if int(state[0]) > self._version:
                self._set_state(int(state[0]), state[1], state[2], now)
        if self._observers:
            self._notify()

    def _adopt(
        self,
        version: int,
        info: bytes | str,
        evaluation: bytes | str,
        *,
        notify: bool = False,
        force: bool = False,
    ) -> None:
        now = self._clock()
        with self._lock:
            if not force and version <= self._version:
                return  # this node already holds that write or a later one
            self._set_state(version, info, evaluation, now)
        if notify and self._observers:
            self._notify()

    def _set_state(
        self, version: int, info: bytes | str, evaluation: bytes | str, now: float
    ) -> None:
        self._info = json.loads(info)
        self._evaluation = float(evaluation)
        self._version = version
        self._timestamp = now
