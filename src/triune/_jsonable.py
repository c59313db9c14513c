"""Turning arbitrary memory contents into JSON-compatible values."""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

JSONValue = None | bool | int | float | str | list["JSONValue"] | dict[str, "JSONValue"]


def to_jsonable(value: Any, other: Callable[[Any], JSONValue] = repr) -> JSONValue:
    """Return ``value`` as plain JSON data.

    Numbers, strings, booleans and ``None`` pass through; sequences, sets,
    mappings, dataclasses and numpy values are converted recursively (sets are
    sorted by their ``repr`` so that the result is deterministic). Non-finite
    floats become the strings ``"nan"``, ``"inf"`` and ``"-inf"``. Anything else
    is what ``other`` makes of it: its ``repr`` by default.
    """
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        if math.isfinite(value):
            return value
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, enum.Enum):
        return to_jsonable(value.value, other)
    if isinstance(value, np.generic):
        return to_jsonable(value.item(), other)
    if isinstance(value, np.ndarray):
        return to_jsonable(value.tolist(), other)
    if isinstance(value, Mapping):
        return {str(k): to_jsonable(v, other) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [to_jsonable(v, other) for v in value]
    if isinstance(value, set | frozenset):
        return [to_jsonable(v, other) for v in sorted(value, key=repr)]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: to_jsonable(getattr(value, f.name), other) for f in dataclasses.fields(value)
        }
    return other(value)
