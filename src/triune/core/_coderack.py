"""The coderack: a mind's codelets in their stepped order, and the coalitions they form."""

from __future__ import annotations

from triune.core._coalition import Coalition, find_coalitions
from triune.core._codelet import Codelet
from triune.errors import WiringError


class Coderack:
    """A mind's codelets by name, in the order stepped mode runs them.

    The coalitions (connected components of the codelet–memory graph) are computed on
    demand, and again only after the wiring changes (:meth:`rewired`).
    """

    def __init__(self) -> None:
        self._by_name: dict[str, Codelet] = {}
        self.order: tuple[Codelet, ...] = ()
        """Every codelet, in insertion order (as placed with ``before``)."""
        self.names: tuple[str, ...] = ()
        """Their names, in the same order."""
        self._version = 0
        self._coalitions: tuple[int, tuple[Coalition, ...]] = (-1, ())

    def __contains__(self, name: object) -> bool:
        return name in self._by_name

    def get(self, name: str) -> Codelet:
        """The codelet called ``name``.

        Raises:
            WiringError: there is none; the message lists the codelets.
        """
        try:
            return self._by_name[name]
        except KeyError:
            known = ", ".join(self._by_name) or "none"
            raise WiringError(f"there is no codelet {name!r}; codelets: {known}") from None

    def add(self, codelet: Codelet, before: Codelet | None = None) -> None:
        """Put ``codelet`` last, or just before ``before``."""
        if before is None:
            self._by_name[codelet.name] = codelet
        else:
            items = list(self._by_name.items())
            at = [name for name, _ in items].index(before.name)
            items.insert(at, (codelet.name, codelet))
            self._by_name = dict(items)
        self.order = tuple(self._by_name.values())
        self.names = tuple(self._by_name)
        self.rewired()

    def remove(self, codelet: Codelet) -> None:
        """Take ``codelet`` out."""
        del self._by_name[codelet.name]
        self.order = tuple(self._by_name.values())
        self.names = tuple(self._by_name)
        self.rewired()

    def rewired(self) -> None:
        """Note that the wiring changed: the coalitions are computed again when next asked."""
        self._version += 1

    def coalitions(self) -> tuple[tuple[Coalition, ...], bool]:
        """The coalitions, and whether they were computed afresh (the wiring changed)."""
        version, cached = self._coalitions
        if version == self._version:
            return cached, False
        result = find_coalitions(self.order)
        self._coalitions = (self._version, result)
        return result, True
