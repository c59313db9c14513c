"""Coalitions: codelets that read or write the same memories."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from triune.core._codelet import Codelet
from triune.core._memory import Memory


@dataclass(frozen=True, eq=False)
class Coalition:
    """A connected component of the codelet–memory graph.

    Two codelets are in the same coalition when a chain of shared input or
    output memories links them (broadcast lists do not link). A codelet with no
    memories is a coalition of its own.

    Attributes:
        codelets: Its codelets, in the mind's order.
        memories: The memories they read or write, in order of first use.
    """

    codelets: tuple[Codelet, ...]
    memories: tuple[Memory, ...]

    @property
    def activation(self) -> float:
        """The highest activation among its codelets, now."""
        return max(c.activation for c in self.codelets)

    @property
    def outputs(self) -> tuple[Memory, ...]:
        """The memories its codelets write, in order of first mention."""
        seen: dict[int, Memory] = {}
        for c in self.codelets:
            for m in c.outputs:
                seen.setdefault(id(m), m)
        return tuple(seen.values())

    @property
    def names(self) -> tuple[str, ...]:
        """Its codelets' names."""
        return tuple(c.name for c in self.codelets)

    def __contains__(self, codelet: object) -> bool:
        return any(c is codelet for c in self.codelets)


def find_coalitions(codelets: Iterable[Codelet]) -> tuple[Coalition, ...]:
    """Return the coalitions of ``codelets``, ordered by their first codelet.

    Union–find over the codelet–memory graph: time proportional to the number
    of links.
    """
    ordered = list(codelets)
    parent = list(range(len(ordered)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[int, int] = {}
    for index, c in enumerate(ordered):
        for m in (*c.inputs, *c.outputs):
            first = owner.setdefault(id(m), index)
            a, b = root(first), root(index)
            if a != b:
                parent[max(a, b)] = min(a, b)

    groups: dict[int, list[Codelet]] = {}
    for index, c in enumerate(ordered):
        groups.setdefault(root(index), []).append(c)

    result = []
    for members in groups.values():
        memories: dict[int, Memory] = {}
        for c in members:
            for m in (*c.inputs, *c.outputs):
                memories.setdefault(id(m), m)
        result.append(Coalition(tuple(members), tuple(memories.values())))
    return tuple(result)
