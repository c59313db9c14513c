"""A memory store shared through Redis: minds in several processes share memory objects."""

from __future__ import annotations

import itertools
import logging
import math
import threading
from collections.abc import Callable, Collection
from contextlib import AbstractContextManager
from typing import TYPE_CHECKING, Any

import triune.stores._redis_scripts as scripts
from triune._checks import non_empty_text
from triune._closing import Closing
from triune._extras import require
from triune.core import Clock, InProcessStore, MemoryObject, check_evaluation
from triune.errors import StoreError, ValidationError, WiringError
from triune.stores._encoding import encode
from triune.stores._redis_batch import Batcher
from triune.stores._redis_keys import RedisKeys
from triune.stores._redis_listener import RedisListener, text
from triune.stores._redis_outbox import Outbox
from triune.stores._redis_pending import PendingWrite
from triune.stores._redis_recovery import Recovery
from triune.stores._shared_memory import SharedMemoryObject

if TYPE_CHECKING:
    import redis

log = logging.getLogger("triune.redis")


class RedisStore(InProcessStore, Closing):
    """Memory objects shared by every mind that uses the same Redis server and namespace.

    Each mind (a *node*) keeps a local copy of every memory object it created; a write goes
    to Redis atomically, takes the next shared version, and is published to the other nodes,
    whose copies follow it (their observers and run-on-change codelets see it as a write).
    Reads are local and cost no round trip. Creating a memory that another node already
    shares adopts its current state. Memory containers stay local to their mind; their
    members may be shared memory objects. Within a namespace a name is shared by every node
    or by none: creating a memory in process under a name another node shares (or the
    reverse) is refused.

    The info of a shared memory object goes through JSON, on every node alike, the writer's
    included: tuples come back as lists, numpy arrays as lists. Anything JSON cannot give
    back the same (NaN and infinities, mappings with keys other than text, other objects)
    is refused with a :class:`ValidationError` and nothing is written.

    Batches: the writes of a stepped cycle (or of one real-time turn) change this node's copies
    at once and go to Redis together when it ends, in one round trip, each still its own shared
    version in order (unless ``coalesce``); other nodes' writes during a stepped cycle are taken
    when it ends. Faults: the node reconnects with backoff and puts each shared memory back in
    step with Redis, the highest version winning; a write is applied, or raises
    :class:`StoreError` (for a write in a batch, the end of the batch does). The manual's
    chapter on the core (docs/core.md) gives both in full.

    Args:
        url: Where the Redis server is, for example ``redis://127.0.0.1:6379/0``.
        namespace: Minds that share memories use the same namespace; keys are
            ``triune:<namespace>:memory:<name>``.
        client: An existing ``redis.Redis`` client to use instead of ``url``.
        share: Which memory objects to share: the names, or a test on a name; the others
            stay in this process as plain memory objects. Default: every one.
        timeout: Seconds to wait for Redis before a call fails.
        reconnect_delay: Seconds before the first attempt to reconnect; each failed attempt
            doubles it, up to ``reconnect_max``.
        reconnect_max: The longest wait between two attempts to reconnect.
        check_interval: Seconds between two checks that Redis still holds the namespace
            (a flush or a restart without persistence is then noticed without a write).
        batching: Send the writes of a batch (a stepped cycle, a real-time turn) together
            when it ends, in one round trip; with ``False`` each write is sent when made.
        coalesce: Make the writes of one memory in one batch a single shared version (its
            last info and evaluation), so other nodes see only where each batch ended;
            by default every write is its own shared version.
        write_behind: With batching, do not wait for Redis's answer at the end of a batch: a
            thread of the store sends the batches as they gather (several in one call of the
            write script, each write still its own shared version, in order), while the next
            cycle runs. A write's shared version, and a failure, are then known a cycle or
            more later: a failure is raised by the end of a later batch, or by :meth:`sync`,
            which first waits until every queued write has been answered. While a memory has
            writes queued, the states other nodes publish for it are taken once those writes
            have landed (if newer), so this node's copy never goes back to a state Redis
            ordered before its own write.

    Raises:
        StoreError: the server cannot be reached.
        MissingExtraError: the extra ``redis`` is missing (an ImportError).

    Examples:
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
        reconnect_delay: float = 0.1,
        reconnect_max: float = 5.0,
        check_interval: float = 1.0,
        batching: bool = True,
        coalesce: bool = False,
        write_behind: bool = False,
    ) -> None:
        super().__init__()
        self.batcher = Batcher(self, batching=batching, coalesce=coalesce)
        """Groups this store's writes into batches (see :meth:`batch`)."""
        self.batches = batching  # a plain attribute: the schedulers read it every cycle
        require(("redis",), "RedisStore")
        import redis

        non_empty_text(namespace, "RedisStore", "namespace")
        _positive_seconds(
            timeout=timeout,
            reconnect_delay=reconnect_delay,
            reconnect_max=reconnect_max,
            check_interval=check_interval,
        )
        self.redis_errors: tuple[type[Exception], ...] = (redis.RedisError,)
        self.timeout_errors: tuple[type[Exception], ...] = (redis.TimeoutError,)
        self.keys = RedisKeys(f"triune:{namespace}")
        """This node's keys and channels in Redis (its number known once it joined)."""
        self.namespace = namespace
        self.url = url if client is None else repr(client)
        self.client = client or redis.Redis.from_url(
            url, socket_timeout=timeout, socket_connect_timeout=timeout
        )
        self.timeout = timeout
        """Seconds to wait for Redis before a call fails."""
        self._shares = _sharing(share)
        self.shared: dict[str, SharedMemoryObject] = {}
        self.unsettled: set[str] = set()
        """Memories with a write whose answer never came (it may yet be applied)."""
        self._tokens = itertools.count(1)
        self.recovery = Recovery(self)
        """Puts this store back in step with Redis (see :mod:`._redis_recovery`)."""
        self._stop = threading.Event()
        try:
            self.scripts = scripts.register(self.client)
            node, epoch = self.scripts["join"](keys=[self.keys.of("nodes"), self.keys.of("epoch")])
            self.node, self.epoch = int(node), int(epoch)
            self.keys = RedisKeys(self.keys.prefix, self.node)
            if write_behind:
                self.batcher.write_behind(timeout)
            self._listener = RedisListener(
                self,
                self.client,
                timeout=timeout,
                delay=reconnect_delay,
                most=reconnect_max,
                check_interval=check_interval,
                errors=self.redis_errors,
            )
        except (redis.RedisError, StoreError) as exc:
            self.client.close()
            raise StoreError(f"RedisStore: cannot reach Redis at {self.url}: {exc}") from exc
        self._listener.start()

    # -- names -----------------------------------------------------------------------------

    def key(self, name: str) -> str:
        """The Redis key of the memory ``name``."""
        return self.keys.memory(name)

    @property
    def states_channel(self) -> str:
        """The channel this node's writes are published on, a message a batch."""
        return self.keys.states_channel

    @property
    def error(self) -> BaseException | None:
        """Why this node is not following the others right now (``None`` while it is)."""
        return self._listener.error

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called."""
        return self._stop.is_set()

    @property
    def connected(self) -> bool:
        """Whether this node is connected and following the others."""
        return self._listener.connected.is_set()

    # -- memories --------------------------------------------------------------------------

    def create_object(self, name: str, info: Any, evaluation: float, clock: Clock) -> MemoryObject:
        """Create the shared memory object ``name``, or adopt its state if it exists in Redis.

        A name this store does not share makes a plain, in-process memory object.

        Raises:
            WiringError: the name is taken here, or kept in process by this node while
                another shares it (or the reverse).
            StoreError: Redis failed.
        """
        self._check_free(name)
        if not self._shares(name):
            if not self.recovery.claim_local(name):
                raise WiringError(
                    f"memory {name!r}: another node of namespace {self.namespace!r} shares it "
                    "through Redis; share it here too, or pick another name"
                )
            return super().create_object(name, info, evaluation, clock)
        encoded = self.encode(name, info)
        checked = repr(check_evaluation(evaluation, name))
        memory = SharedMemoryObject(self, name, clock)
        # Followed before it is read, so that no write between the two is missed.
        self.shared[name] = memory
        try:
            state = self.recovery.create_shared(name, encoded, checked)
        except (StoreError, WiringError):
            del self.shared[name]
            raise
        memory.adopt(int(state[1]), state[2], state[3])
        self._keep(memory)
        return memory

    def remove(self, name: str) -> None:
        """Forget ``name`` in this mind; it stays in Redis for the other nodes."""
        super().remove(name)
        self.shared.pop(name, None)

    def encode(self, name: str, info: Any) -> str:
        """Return ``info`` as the JSON text Redis keeps, or raise naming the memory.

        Raises:
            ValidationError: JSON would not give ``info`` back the same.
        """
        return encode(name, info)

    def new_token(self) -> str:
        """A mark no other write carries, to tell afterwards whether a write was applied."""
        return f"{self.node}:{next(self._tokens)}"

    def write(self, name: str, args: list[str | int | bool], token: str) -> list[Any]:
        """Run the write script for one write; after a timeout, read back whether it was applied."""
        return self.batcher.write_one(name, args, token)

    # -- keeping in step -------------------------------------------------------------------

    def sync(self, timeout: float | None = None) -> None:
        """Return once every write published before this call has reached this mind.

        Redis delivers a subscriber's messages in the order they were published, so a
        marker this node sends to itself arrives after every earlier write.

        Raises:
            StoreError: the marker did not come back within ``timeout`` seconds (default:
                the store's timeout), or this node is not connected to Redis.
        """
        limit = self.timeout if timeout is None else timeout
        if self.outbox is not None:
            self.outbox.flush(limit)
        self._listener.sync(limit)

    def shared_names(self) -> list[str]:
        """The names of every memory object shared in this namespace, by any node, sorted."""
        start = len(self.key(""))
        keys = self.call("(names)", lambda: self.client.keys(self.key("*")))
        return sorted(text(key)[start:] for key in keys)

    def drop(self) -> None:
        """Start the namespace clean: delete every shared memory and the names from Redis.

        Every node (this one too) then starts again from version 0: each memory it holds
        is created anew, the first node to do so giving its state. The node counter stays,
        so that a node started later never takes a running one's number.
        """
        if self.outbox is not None:
            self.outbox.flush()
        keys = self.call("(drop)", lambda: self.client.keys(self.key("*")))
        names = [self.keys.of("epoch"), self.keys.of("names:shared"), self.keys.of("names:local")]
        epoch = self.call(
            "(drop)",
            lambda: self.scripts["drop"](keys=[*names, *keys], args=[self.keys.control_channel]),
        )
        self.restart(int(epoch))

    def close(self) -> None:
        """Send what write-behind queued, stop following the other nodes, close; idempotent."""
        if self._stop.is_set():
            return
        try:  # a failure of the queued writes is raised once the store is closed
            if self.outbox is not None:
                self.outbox.close()
        finally:
            self._stop.set()
            self._listener.close()
            self.client.close()

    def call(self, name: str, command: Callable[[], Any]) -> Any:
        """Run a Redis command; a failure becomes a :class:`StoreError` naming the memory."""
        if self._stop.is_set():
            raise StoreError(f"memory {name!r}: the RedisStore is closed")
        try:
            return command()
        except self.redis_errors as exc:
            raise StoreError(f"memory {name!r}: Redis at {self.url} failed: {exc}") from exc

    # -- its parts: batches (Batcher) and recovery (Recovery) -------------------------------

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
        return self.batcher.batch(hold_remote)

    def pending(self) -> list[PendingWrite] | None:
        """This thread's open batch, or ``None`` outside one."""
        return self.batcher.pending()

    @property
    def coalesce(self) -> bool:
        """Whether the writes of one memory in one batch become one shared version."""
        return self.batcher.coalesce

    @property
    def outbox(self) -> Outbox | None:
        """With write-behind, the writes not yet sent."""
        return self.batcher.outbox

    def write_args(self, write: PendingWrite, token: str) -> list[str | int | bool]:
        """What the write script takes of ``write``, from its memory's version now."""
        return self.batcher.write_args(write, token)

    def unsettle(self, names: list[str]) -> None:
        """Note that writes of ``names`` got no answer (they may yet be applied)."""
        self.unsettled.update(names)

    def recover(self, name: str, reply: list[Any]) -> None:
        """Act on a write that Redis sent back: a drop happened, or Redis lost data."""
        self.recovery.recover(name, reply)

    def resynchronize(self) -> None:
        """Put every shared memory back in step with Redis: the highest version wins."""
        self.recovery.resynchronize()

    def restart(self, epoch: int) -> None:
        """The namespace was dropped: every memory starts again from version 0."""
        self.recovery.restart(epoch)

    def check_namespace(self) -> None:
        """Check that Redis still holds the namespace; put this node's memories back if not."""
        self.recovery.check_namespace()

    # -- what the listener hands over -------------------------------------------------------

    def apply(
        self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
    ) -> None:
        """Take a published state of memory ``name``, or hold it while a stepped cycle runs."""
        if not self.batcher.publish_held((name, version, info, evaluation, writer, kind)):
            self.take(name, version, info, evaluation, writer, kind)

    def take(
        self, name: str, version: int, info: str, evaluation: str, writer: int, kind: int
    ) -> None:
        """Take a published state of memory ``name`` now (see :meth:`Recovery.take`)."""
        self.recovery.take(name, version, info, evaluation, writer, kind)


def _positive_seconds(**durations: float) -> None:
    """Refuse a duration that is not a finite number of seconds above 0, naming it."""
    for label, value in durations.items():
        if not math.isfinite(value) or value <= 0:
            raise ValidationError(f"RedisStore: {label} must be > 0 seconds, got {value!r}")


def _sharing(share: Collection[str] | Callable[[str], bool] | None) -> Callable[[str], bool]:
    """Which names a store shares: every one, the names given, or those a test passes."""
    if share is None:
        return lambda _name: True
    if callable(share):
        return share
    return frozenset(share).__contains__
