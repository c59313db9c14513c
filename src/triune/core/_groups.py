"""The groups of a mind: the modules of the thesis' Figure 3.4, and the user's own."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from triune.core._codelet import Codelet
from triune.core._memory import Memory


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
