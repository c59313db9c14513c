"""What a network file's parts must be: the checks that name the file, the entry and the field."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from triune._checks import is_number
from triune._limits import brief, value_kind
from triune.bn._modes import NetworkMode, modes, network_mode
from triune.errors import FileFormatError, ValidationError


class FieldChecks:
    """Builds messages that name the file, the entry and the field."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.mode: NetworkMode = network_mode("spbn")

    def only(self, feature: str) -> str:
        """Which modes' files may say ``feature`` (a :class:`FileSyntax` field)."""
        names = [name for name, mode in modes().items() if getattr(mode.syntax, feature)]
        return f"for {' or '.join(names)} networks only (add 'mode: {names[0]}' to the file)"

    def error(self, where: str, problem: str) -> FileFormatError:
        return FileFormatError(f"{self.source}: {where}: {problem}")

    def mapping(self, value: Any, where: str, allowed: Sequence[str]) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            raise self.error(where, f"must be a mapping, got {value_kind(value)}")
        for key in value:
            if key not in allowed:
                raise self.error(where, f"unknown key {brief(key)}; allowed: {', '.join(allowed)}")
        return dict(value)

    def names(self, value: Any, where: str) -> list[str]:
        if not isinstance(value, list):
            raise self.error(where, f"must be a list of proposition names, got {value_kind(value)}")
        for item in value:
            if not isinstance(item, str) or not item.strip():
                raise self.error(where, f"must hold non-empty proposition names, got {brief(item)}")
        return list(value)

    def truth(self, value: Any, where: str) -> list[str] | dict[str, float]:
        """A list of true propositions, or (where the mode reads them) truth values."""
        return self.weighted(value, where, "truth_values", "the truth")

    def weighted(
        self, value: Any, where: str, feature: str, each: str
    ) -> list[str] | dict[str, float]:
        """Names, or (where the mode's ``feature`` allows) a mapping name → a number in [0, 1]."""
        if not isinstance(value, Mapping):
            return self.names(value, where)
        if value and not getattr(self.mode.syntax, feature):
            plural = feature.replace("_", " ")
            raise self.error(where, f"{plural} are {self.only(feature)}")
        self.names(list(value), where)
        for key, item in value.items():
            if not is_number(item) or not 0.0 <= item <= 1.0:
                problem = f"{each} of {brief(key)} must be in [0, 1], got {value_kind(item)}"
                raise self.error(where, problem)
        return {key: float(item) for key, item in value.items()}

    def optional_text(self, value: Any, where: str) -> str | None:
        if value is not None and not isinstance(value, str):
            raise self.error(where, f"must be text, got {value_kind(value)}")
        return value


def after_field(exc: ValidationError) -> str:
    """A check's message without its owner and field (the file's message names them)."""
    text = str(exc)
    return text.split(": ", 2)[-1] if text.count(": ") >= 2 else text


def is_name(value: Any) -> bool:
    return isinstance(value, str) and bool(value.strip())
