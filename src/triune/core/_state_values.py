"""Memory infos and codelet states as JSON data, exactly: tuples and registered types tagged.

JSON data (``None``, booleans, integers, finite floats, strings, lists and objects with
string keys) is kept as it is. A tuple becomes ``{"$tuple": [...]}``; an object of a type
registered with :func:`state_type` becomes ``{"$type": tag, "json": obj.to_json()}``; an
object whose keys begin with ``$`` is wrapped as ``{"$dict": {...}}`` so that it cannot be
taken for a tag. Anything else is refused, with its place named.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol, TypeVar

from triune._limits import MAX_DEPTH, brief
from triune.errors import ValidationError


class Saveable(Protocol):
    """A type whose objects can be saved: ``to_json()`` and a ``from_json`` class method."""

    def to_json(self) -> Any:
        """The object as JSON data."""
        ...  # pragma: no cover


T = TypeVar("T")

_BY_TAG: dict[str, type] = {}
_BY_TYPE: dict[type, str] = {}


def state_type(tag: str) -> Callable[[type[T]], type[T]]:
    """Register a class whose objects a mind's state may hold, under ``tag``.

    The class needs ``to_json()`` (JSON data) and a class method ``from_json(data)``. Only
    registered tags are taken back, so a state file cannot make any other class.

    Examples:
        >>> @state_type("example.point")
        ... class Point:
        ...     def __init__(self, x: int) -> None:
        ...         self.x = x
        ...     def to_json(self) -> int:
        ...         return self.x
        ...     @classmethod
        ...     def from_json(cls, data: int) -> "Point":
        ...         return cls(data)
        >>> decode(encode(Point(3), "p"), "p").x
        3
    """

    def register(cls: type[T]) -> type[T]:
        if not callable(getattr(cls, "to_json", None)) or not callable(
            getattr(cls, "from_json", None)
        ):
            raise TypeError(f"{cls.__qualname__} needs to_json() and from_json() to be saved")
        _BY_TAG[tag] = cls
        _BY_TYPE[cls] = tag
        return cls

    return register


def encode(value: Any, where: str, depth: int = 0) -> Any:
    """``value`` as JSON data that :func:`decode` turns back into an equal value.

    Raises:
        ValidationError: a value JSON cannot hold (a NaN, an object of an unregistered
            type, a key that is not a string, nesting over 32 levels), naming ``where``.
    """
    if depth > MAX_DEPTH:
        raise ValidationError(f"{where}: nested more than {MAX_DEPTH} levels deep")
    kind = type(value)
    if value is None or kind in (bool, int, str):
        return value
    if kind is float:
        if not math.isfinite(value):
            raise ValidationError(f"{where}: {value!r} cannot be saved (JSON holds finite numbers)")
        return value
    if kind is list:
        return [encode(v, f"{where}[{i}]", depth + 1) for i, v in enumerate(value)]
    if kind is tuple:
        return {"$tuple": [encode(v, f"{where}[{i}]", depth + 1) for i, v in enumerate(value)]}
    if kind is dict:
        for key in value:
            if type(key) is not str:
                raise ValidationError(f"{where}: key {brief(key)} cannot be saved (keys are text)")
        items = {k: encode(v, f"{where}.{k}", depth + 1) for k, v in value.items()}
        return {"$dict": items} if any(k.startswith("$") for k in items) else items
    tag = _BY_TYPE.get(kind)
    if tag is not None:
        return {"$type": tag, "json": value.to_json()}
    raise ValidationError(
        f"{where}: a {kind.__module__}.{kind.__qualname__} cannot be saved (a state holds "
        "JSON data, tuples and types registered with triune.core.state_type)"
    )


def decode(data: Any, where: str, depth: int = 0) -> Any:
    """The value :func:`encode` made ``data`` from.

    Raises:
        ValidationError: a tag that is not known or malformed, naming ``where``.
    """
    if depth > MAX_DEPTH:
        raise ValidationError(f"{where}: nested more than {MAX_DEPTH} levels deep")
    if isinstance(data, list):
        return [decode(v, f"{where}[{i}]", depth + 1) for i, v in enumerate(data)]
    if not isinstance(data, dict):
        return data
    tags = [k for k in data if isinstance(k, str) and k.startswith("$")]
    if not tags:
        return {k: decode(v, f"{where}.{k}", depth + 1) for k, v in data.items()}
    if tags == ["$tuple"] and len(data) == 1 and isinstance(data["$tuple"], list):
        return tuple(decode(v, f"{where}[{i}]", depth + 1) for i, v in enumerate(data["$tuple"]))
    if tags == ["$dict"] and len(data) == 1 and isinstance(data["$dict"], dict):
        return {k: decode(v, f"{where}.{k}", depth + 1) for k, v in data["$dict"].items()}
    if tags == ["$type"] and set(data) == {"$type", "json"}:
        cls = _BY_TAG.get(data["$type"]) if isinstance(data["$type"], str) else None
        if cls is None:
            raise ValidationError(f"{where}: {brief(data['$type'])} is not a registered type")
        try:
            return cls.from_json(data["json"])  # type: ignore[attr-defined]
        except (ValueError, TypeError, KeyError, IndexError) as exc:
            raise ValidationError(f"{where}: not a {data['$type']}: {exc}") from None
    raise ValidationError(
        f"{where}: {brief(sorted(data))}: a key beginning with $ must be one of $tuple, $dict, "
        "$type, alone"
    )
