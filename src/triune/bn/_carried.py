"""What a mode that carries state from step to step keeps in the selection memory."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from triune.bn._dynamics import Selection


@dataclass(frozen=True)
class CarriedSelection:
    """A selection memory's value: who ran, and what the step hands the next one."""

    ran: tuple[str, ...]
    carry: Any = None


class CarriesInSelection:
    """The selection memory of a mode that carries state: :class:`CarriedSelection` values."""

    carries: ClassVar[bool] = True

    def selected_value(self, names: Sequence[str], selection: Selection) -> CarriedSelection:
        return CarriedSelection(tuple(names[x] for x in selection.ran), selection.carry)

    def ran(self, value: Any) -> list[str]:
        return list(value.ran) if isinstance(value, CarriedSelection) else []

    def carried(self, value: Any) -> Any:
        return value.carry if isinstance(value, CarriedSelection) else None
