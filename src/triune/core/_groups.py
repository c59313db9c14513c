"""The groups of a mind: the modules of the thesis' Figure 3.4, and the user's own."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from triune.core._codelet import Codelet
from triune.core._memory import Memory, check_name
from triune.errors import ValidationError, WiringError


class Group(enum.StrEnum):
    """The standard groups, one per module of the architecture (thesis Figure 3.4)."""

    BODY_INTERFACE = "body_interface"
    PERCEPTION = "perception"
    MEMORY = "memory"
    CONSCIOUSNESS = "consciousness"
    CENTRAL_EXECUTIVE = "central_executive"
    LANGUAGE = "language"


@dataclass(frozen=True)
class GroupContents:
    """What a group holds, in insertion order."""

    name: str
    codelets: tuple[Codelet, ...]
    memories: tuple[Memory, ...]


class Groups:
    """Which group each codelet and memory of a mind is in (a mind keeps one of these)."""

    def __init__(self) -> None:
        self._codelets: dict[str, list[Codelet]] = {g.value: [] for g in Group}
        self._memories: dict[str, list[Memory]] = {g.value: [] for g in Group}
        self._memory_group: dict[str, str | None] = {}

    @property
    def names(self) -> tuple[str, ...]:
        """The standard groups, then the user's, in creation order."""
        return tuple(self._codelets)

    def create(self, name: str) -> None:
        """Add a user-defined group.

        Raises:
            WiringError: the group exists.
        """
        check_name(name, "group")
        if name in self._codelets:
            raise WiringError(f"group {name!r} already exists")
        self._codelets[name] = []
        self._memories[name] = []

    def check(self, group: str | None, owner: str) -> None:
        """Refuse a group that does not exist, naming ``owner``.

        Raises:
            ValidationError: there is no group ``group``; the message lists the groups.
        """
        if group is not None and group not in self._codelets:
            known = ", ".join(self._codelets)
            raise ValidationError(
                f"{owner}: there is no group {group!r}; groups: {known} "
                "(create your own with Mind.create_group)"
            )

    def contents(self, name: str) -> GroupContents:
        """The codelets and memories of group ``name``, in insertion order."""
        self.check(name, "group lookup")
        return GroupContents(name, tuple(self._codelets[name]), tuple(self._memories[name]))

    def of_memory(self, name: str) -> str | None:
        """The group of the memory called ``name`` (``None``: none)."""
        return self._memory_group.get(name)

    def add_memory(self, memory: Memory, group: str | None) -> None:
        """File ``memory`` under ``group`` (``None``: under none)."""
        self._memory_group[memory.name] = group
        if group is not None:
            self._memories[group].append(memory)

    def remove_memory(self, memory: Memory) -> None:
        """Take ``memory`` out of its group."""
        group = self._memory_group.pop(memory.name, None)
        if group is not None:
            self._memories[group].remove(memory)

    def add_codelet(self, codelet: Codelet) -> None:
        """File ``codelet`` under its own ``group`` (if any)."""
        if codelet.group is not None:
            self._codelets[codelet.group].append(codelet)

    def remove_codelet(self, codelet: Codelet) -> None:
        """Take ``codelet`` out of its group."""
        if codelet.group is not None:
            self._codelets[codelet.group].remove(codelet)
