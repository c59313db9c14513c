"""A write waiting in a batch of a :class:`~triune.stores.RedisStore`, and what it is of."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

Published = tuple[str, int, str, str, int, int]
"""A state another node published: name, version, info, evaluation, writer, kind."""


class WaitingMemory(Protocol):
    """What a batch asks of the shared memory a waiting write is of."""

    @property
    def name(self) -> str:
        """The memory's name."""
        ...

    @property
    def version(self) -> int:
        """The last shared version this node holds."""
        ...

    def settle(
        self, version: int, info: bytes | str, evaluation: bytes | str, timestamp: float
    ) -> None:
        """Take the version (and state) Redis gave a write of this node's sent in a batch."""
        ...

    def send_alone(self, write: PendingWrite) -> None:
        """Send a write of a batch on its own, recovering first when Redis asks to."""
        ...

    def landed(self, writes: int = 1) -> None:
        """Redis answered (or failed) ``writes`` queued writes of this memory."""
        ...


@dataclass
class PendingWrite:
    """A write made in a batch, not yet sent."""

    memory: WaitingMemory
    info_given: bool
    encoded: str
    evaluation: str | None
    timestamp: float
    made: int = 1
    """The writes of the memory it stands for (more than one once coalesced)."""
