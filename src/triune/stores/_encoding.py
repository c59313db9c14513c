"""What a shared memory's info becomes in Redis: JSON that gives the same value back."""

from __future__ import annotations

import json
from typing import Any

from triune.errors import ValidationError

_MAX_INFO_DEPTH = 100


def _jsonable(value: object) -> object:
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist):
        return tolist()
    raise TypeError(f"{type(value).__name__} is not JSON")


def _check_keys(info: Any, name: str) -> None:
    """Refuse mappings whose keys are not text: JSON would turn them into text silently."""
    stack = [(info, 0)]
    while stack:
        value, depth = stack.pop()
        if depth > _MAX_INFO_DEPTH:
            raise ValidationError(f"memory {name!r}: info nests deeper than {_MAX_INFO_DEPTH}")
        if isinstance(value, dict):
            for key, item in value.items():
                if not isinstance(key, str):
                    raise ValidationError(
                        f"memory {name!r}: a shared memory's mappings need text keys (JSON "
                        f"would give {key!r} back as {json.dumps(str(key))}); got {key!r}"
                    )
                stack.append((item, depth + 1))
        elif isinstance(value, list | tuple):
            stack.extend((item, depth + 1) for item in value)


def encode(name: str, info: Any) -> str:
    """``info`` as JSON text, or raise naming the memory ``name``.

    Tuples and numpy arrays become lists (as on every node alike); NaN, infinities,
    mappings with keys other than text and other objects are refused.

    Raises:
        ValidationError: JSON would not give ``info`` back the same.
    """
    _check_keys(info, name)
    try:
        return json.dumps(info, default=_jsonable, allow_nan=False)
    except (TypeError, ValueError, RecursionError) as exc:
        shown = repr(info)
        raise ValidationError(
            f"memory {name!r}: a shared memory's info must be JSON with finite numbers "
            f"({exc}); got {shown[:80] + '…' if len(shown) > 80 else shown}"
        ) from None
