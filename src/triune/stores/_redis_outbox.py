"""Write-behind for a :class:`~triune.core.RedisStore`: batches sent by a thread, not awaited.

With ``write_behind=True`` the end of a batch hands its writes to this outbox and returns at
once; a sender thread takes the batches that have gathered (whole batches, up to
:data:`CALL_LIMIT` writes unless one batch alone has more) and makes them one call of the write
script, in the order the writes were made, so the next cycle runs while Redis answers. Every
write still takes its own shared version, in order, and no other node's write comes between
the writes of a batch. What changes: a
write's shared version (and any failure) is known once its answer comes, a cycle or more
later; a failure is raised by the end of a later batch, or by :meth:`Outbox.flush`, which
:meth:`~triune.core.RedisStore.sync`, ``drop()`` and ``close()`` call. While a memory has
writes in the outbox, what other nodes publish for it is held and taken when they have landed,
if it is newer, so that the writer's copy never goes back to a state Redis ordered before its
own write.
"""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable
from typing import TYPE_CHECKING

from triune.errors import StoreError

if TYPE_CHECKING:
    from triune.stores._redis_pending import PendingWrite

CALL_LIMIT = 512
"""The most writes one call of the write script takes, unless a single batch has more."""
OUTBOX_LIMIT = 4096
"""Writes waiting beyond this make the end of a batch wait: the writers cannot run away."""


class Outbox:
    """The writes a write-behind store has not yet sent, and the thread that sends them.

    Args:
        send: Sends writes in one call of the write script and takes the versions back.
        name: The sender thread's name.
        timeout: The longest :meth:`flush` waits unless told otherwise, in seconds.
    """

    def __init__(
        self, send: Callable[[list[PendingWrite]], None], name: str, timeout: float
    ) -> None:
        self._send = send
        self._name = name
        self._timeout = timeout
        self._waiting: deque[list[PendingWrite]] = deque()  # batches, in the order they ended
        self._queued = 0
        self._sending = 0
        self._failure: StoreError | None = None
        self._changed = threading.Condition()
        self._closed = False
        self._thread: threading.Thread | None = None

    def put(self, writes: list[PendingWrite]) -> None:
        """Queue ``writes`` to be sent, in order; raise the failure of an earlier send, if any.

        Waits while more than :data:`OUTBOX_LIMIT` writes wait.
        """
        with self._changed:
            if self._closed:
                for write in writes:
                    write.memory.landed(write.made)
                raise StoreError(f"{self._name}: the RedisStore is closed")
            self._waiting.append(writes)
            self._queued += len(writes)
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name=self._name, daemon=True)
                self._thread.start()
            self._changed.notify_all()
            while self._queued > OUTBOX_LIMIT:
                self._changed.wait()
            self._raise_failure()

    def flush(self, timeout: float | None = None) -> None:
        """Return once every queued write has been answered; raise a failure of their sending.

        Raises:
            StoreError: a send failed (the writes it held may not have reached Redis), or the
                writes were not answered within ``timeout`` seconds (by default, the store's
                timeout; a send that fails waits for the socket's timeout first).
        """
        limit = self._timeout if timeout is None else timeout
        with self._changed:
            done = self._changed.wait_for(lambda: not self._waiting and not self._sending, limit)
            if not done:
                raise StoreError(f"{self._name}: the queued writes were not answered in time")
            self._raise_failure()

    def close(self) -> None:
        """Send what is queued (waiting as :meth:`flush` does), then stop the thread."""
        try:
            self.flush()
        finally:
            with self._changed:
                self._closed = True
                self._changed.notify_all()

    def _raise_failure(self) -> None:
        failure, self._failure = self._failure, None
        if failure is not None:
            raise failure

    def _run(self) -> None:
        while True:
            with self._changed:
                self._changed.wait_for(lambda: self._waiting or self._closed)
                if not self._waiting:
                    return
                writes = list(self._waiting.popleft())
                while self._waiting and len(writes) + len(self._waiting[0]) <= CALL_LIMIT:
                    writes += self._waiting.popleft()
                self._queued -= len(writes)
                self._sending += 1
                self._changed.notify_all()
            failure = None
            try:
                self._send(writes)
            except StoreError as exc:
                failure = exc
            except Exception as exc:  # the thread must go on, and the writer must hear of it
                failure = StoreError(f"{self._name}: sending writes failed: {exc!r}")
            finally:
                for write in writes:
                    write.memory.landed(write.made)
                with self._changed:
                    self._sending -= 1
                    if failure is not None and self._failure is None:
                        self._failure = failure
                    self._changed.notify_all()
