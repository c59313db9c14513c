"""Where a :class:`~triune.stores.RedisStore` keeps things in Redis: its keys and channels."""

from __future__ import annotations

from dataclasses import dataclass


def glob_escaped(text: str) -> str:
    """``text`` matched literally by a Redis glob pattern."""
    return "".join(f"\\{c}" if c in "\\*?[]^" else c for c in text)


def others(prefix: str, number: str) -> list[str]:
    """Glob patterns that together match ``prefix`` followed by any number but ``number``.

    A number that differs first at some digit, one that is a part of ``number`` from its
    start, and one that begins with ``number`` and goes on: each matches exactly one.
    """
    patterns = [f"{prefix}{number[:i]}[^{number[i]}]*" for i in range(len(number))]
    patterns += [f"{prefix}{number[:i]}" for i in range(1, len(number))]
    return [*patterns, f"{prefix}{number}?*"]


@dataclass(frozen=True)
class RedisKeys:
    """The keys and channels of one node (``node``) of a namespace (keys start ``prefix``)."""

    prefix: str
    node: int = 0

    def of(self, what: str) -> str:
        """The Redis key of the namespace's ``what`` (its nodes, epoch, names)."""
        return f"{self.prefix}:{what}"

    def memory(self, name: str) -> str:
        """The Redis key of the memory ``name``."""
        return f"{self.prefix}:memory:{name}"

    @property
    def states_prefix(self) -> str:
        """What every node's states channel starts with; the node's number follows."""
        return f"{self.prefix}:states:"

    @property
    def states_channel(self) -> str:
        """The channel this node's writes are published on, a message a batch."""
        return f"{self.states_prefix}{self.node}"

    def others_states(self) -> list[str]:
        """Glob patterns matching every other node's states channel, and not this node's.

        A node does not need its own writes back (it took them from Redis's answer), and
        waking its listener for each costs more than the rest of a write.
        """
        return others(glob_escaped(self.states_prefix), str(self.node))

    @property
    def sync_channel(self) -> str:
        """The channel this node's sync markers come back on."""
        return f"{self.prefix}:sync:{self.node}"

    @property
    def control_channel(self) -> str:
        """The channel drops are announced on."""
        return f"{self.prefix}:control"
