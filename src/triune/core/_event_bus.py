"""A mind's event bus: subscribers by kind, and events built only when someone wants them."""

from __future__ import annotations

import itertools
import logging
import threading
import time
from collections.abc import Callable, Iterable
from typing import Any

from triune.core._event import Event

log = logging.getLogger("triune.mind")

Subscriber = Callable[[Event], None]


class EventBus:
    """A mind's events: subscribe to them, and the runtime publishes them.

    A subscriber of every event gets every kind but the digests (such as
    :class:`TurnsTaken`, which says again what the turn events said): a digest goes only to
    those who name it.

    Args:
        on_change: Called after every subscription and unsubscription (the mind switches
            between its plain and its observed turns there, as :meth:`wants` says).
    """

    def __init__(self, on_change: Callable[[], None] | None = None) -> None:
        self._subscribers: tuple[tuple[Subscriber, frozenset[type[Event]] | None], ...] = ()
        self._lock = threading.Lock()
        self._sequence = itertools.count(1)
        self._on_change = on_change
        self.active = False
        """Whether anyone is subscribed (a plain attribute: the runtime reads it every turn)."""
        self._routes: dict[type[Event], tuple[Subscriber, ...]] = {}

    def subscribe(
        self, subscriber: Subscriber, kinds: Iterable[type[Event]] | None = None
    ) -> Callable[[], None]:
        """Call ``subscriber`` with every event (of ``kinds`` only, when given).

        Subscribers are called in the thread the event happens in, in the order they
        subscribed; one that raises is logged and the others still get the event.

        Returns:
            A function that unsubscribes it (calling it twice does nothing).
        """
        entry = (subscriber, None if kinds is None else frozenset(kinds))
        with self._lock:
            self._subscribers = (*self._subscribers, entry)
            self.active = True
            self._routes = {}
        if self._on_change is not None:
            self._on_change()

        def unsubscribe() -> None:
            with self._lock:
                if entry not in self._subscribers:
                    return
                self._subscribers = tuple(s for s in self._subscribers if s is not entry)
                self.active = bool(self._subscribers)
                self._routes = {}
            if self._on_change is not None:
                self._on_change()

        return unsubscribe

    def wants(self, *kinds: type[Event]) -> bool:
        """Whether some subscriber wants an event of one of ``kinds``."""
        return any(self._route(kind) for kind in kinds)

    def publish(self, kind: type[Event], step: int | None, **fields: Any) -> None:
        """Build an event of ``kind`` and hand it to every subscriber that wants it."""
        targets = self._routes.get(kind)
        if targets is None:
            targets = self._route(kind)
        if not targets:
            return  # nobody wants it: nothing is built
        event = kind(next(self._sequence), time.time(), step, **fields)
        for subscriber in targets:
            try:
                subscriber(event)
            except Exception:  # one subscriber must not silence the others
                log.exception("an event subscriber raised on %s", kind.kind)

    def _route(self, kind: type[Event]) -> tuple[Subscriber, ...]:
        """The subscribers that get events of ``kind``, worked out once per subscription."""
        routes = self._routes
        targets = tuple(
            subscriber
            for subscriber, kinds in self._subscribers
            if (kind in kinds if kinds is not None else not kind.digest)
        )
        routes[kind] = targets
        return targets
