"""The mind as its codelets and schedulers see it: what they may ask of the mind they run in."""

from __future__ import annotations

from typing import Protocol

from triune.core._event_bus import EventBus
from triune.core._memory import Memory
from triune.core._store import MemoryStore
from triune.core._turn import TurnHost


class MindHost(TurnHost, Protocol):
    """What a codelet (its :attr:`~triune.core.Codelet.mind`) and a scheduler see of a mind.

    :class:`~triune.core.Mind` is one; the rest of its interface (wiring, groups, saving) is
    for whoever builds the mind, not for the codelets in it.
    """

    events: EventBus
    """What happens in the mind, as events."""

    @property
    def seed(self) -> int | None:
        """The seed every generator of the mind derives from."""
        ...

    @property
    def raw_memory(self) -> MemoryStore:
        """The store holding every memory of the mind."""
        ...

    @property
    def step_count(self) -> int:
        """How many cognitive cycles have run in stepped mode."""
        ...

    @property
    def is_running(self) -> bool:
        """Whether the mind is in real-time mode."""
        ...

    @property
    def mode(self) -> str:
        """``"stepped"`` or ``"real_time"``."""
        ...

    def now(self) -> float:
        """The mind's clock: the cycle number in stepped mode, epoch seconds in real time."""
        ...

    def memory(self, name: str) -> Memory:
        """The memory called ``name``."""
        ...
