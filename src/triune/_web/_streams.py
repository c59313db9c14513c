"""Server-sent event streams: woken from any thread, bounded in number, never holding a thread.

A stream is an asynchronous generator on the server's event loop. It waits on the server's
:class:`Broadcast`, which any thread notifies when something new is published, so an open
stream costs no thread of a pool, and a request for a control always finds one free.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import AsyncGenerator, Callable
from typing import Any


class Broadcast:
    """Wakes the event streams on the server's loop when a thread publishes something new.

    :attr:`generation` counts the notifications; a stream reads it, looks at the state,
    then waits for a generation beyond the one it read, so no notification is missed.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._waiters: list[tuple[asyncio.AbstractEventLoop, asyncio.Event]] = []
        self.generation = 0

    @property
    def waiting(self) -> int:
        """How many streams wait for news now."""
        with self._lock:
            return len(self._waiters)

    def notify(self) -> None:
        """Wake every stream (callable from any thread; cheap when none waits)."""
        with self._lock:
            self.generation += 1
            waiters, self._waiters = self._waiters, []
        for loop, event in waiters:  # each waiter is woken once
            loop.call_soon_threadsafe(event.set)

    async def wait(self, after: int, timeout: float) -> bool:
        """Wait until the generation passes ``after``; False after ``timeout`` seconds."""
        event = asyncio.Event()
        waiter = (asyncio.get_running_loop(), event)
        with self._lock:
            if self.generation > after:
                return True
            self._waiters.append(waiter)
        try:
            await asyncio.wait_for(event.wait(), timeout)
            return True
        except TimeoutError:
            return False
        finally:  # a stream waiting on an idle server must not pile up waiters
            with self._lock:
                if waiter in self._waiters:
                    self._waiters.remove(waiter)


class Stream:
    """What a stream's generator asks while it runs: whether to go on, and to wait for news.

    It is open until the server stops or :meth:`WebServer.end_streams` ends every stream.
    """

    def __init__(self, broadcast: Broadcast, is_open: Callable[[], bool]) -> None:
        self.broadcast = broadcast
        self._is_open = is_open

    @property
    def open(self) -> bool:
        """Whether the stream should go on."""
        return self._is_open()

    async def wait(self, after: int, timeout: float) -> bool:
        """Wait for news after broadcast generation ``after`` (False on timeout or when ended)."""
        woken = await self.broadcast.wait(after, timeout)
        return woken and self.open


Messages = Callable[[Stream], AsyncGenerator[bytes, None]]
"""What a stream sends: given its :class:`Stream`, the encoded events, until it closes."""


def event_stream_response(
    messages: AsyncGenerator[bytes, None], release: Callable[[], None]
) -> Any:
    """A streaming response of server-sent events that calls ``release`` however it ends.

    Whether the stream runs to its end, the client leaves, or the server cancels it,
    ``release`` runs once (a generator that never started would not run its ``finally``).
    """
    from starlette.responses import StreamingResponse

    class EventStreamResponse(StreamingResponse):
        async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
            try:
                await super().__call__(scope, receive, send)
            finally:
                release()
                await messages.aclose()

    return EventStreamResponse(
        messages, media_type="text/event-stream", headers={"Cache-Control": "no-cache"}
    )
