"""Hostile inputs for every file format: any bytes, and mutations of a valid file."""

from __future__ import annotations

import json
from typing import Any

from hypothesis import strategies as st

EXTREMES: list[Any] = [
    None,
    True,
    "",
    "x" * 5000,
    [],
    {},
    -1,
    0,
    2**63,
    -(2**63) - 1,
    10**400,
    1e308,
    -1e308,
    float("nan"),
    float("inf"),
    float("-inf"),
    [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]],
    {"unknown": 1},
]


def paths(data: Any, here: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every place in nested JSON-like data, the root included."""
    out = [here]
    if isinstance(data, dict):
        for key, value in data.items():
            out += paths(value, (*here, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            out += paths(value, (*here, index))
    return out


def _replace(data: Any, path: tuple[Any, ...], value: Any, *, delete: bool) -> Any:
    if not path:
        return value
    head, rest = path[0], path[1:]
    copy = dict(data) if isinstance(data, dict) else list(data)
    if delete and not rest:
        del copy[head]
    else:
        copy[head] = _replace(data[head], rest, value, delete=delete)
    return copy


@st.composite
def mutated_data(draw: st.DrawFn, data: Any) -> Any:
    """``data`` with one to three places swapped for an extreme value, or removed."""
    for _ in range(draw(st.integers(1, 3))):
        places = paths(data)
        place = draw(st.sampled_from(places))
        delete = bool(place) and draw(st.booleans())
        value = draw(st.sampled_from(EXTREMES))
        data = _replace(data, place, value, delete=delete)
    return data


def json_text(data: Any) -> str:
    """JSON text, with NaN and infinities written as JavaScript writes them."""
    return json.dumps(data)


@st.composite
def mutated_bytes(draw: st.DrawFn, valid: bytes) -> bytes:
    """``valid`` truncated, with bytes flipped, or with a slice repeated."""
    kind = draw(st.sampled_from(["truncate", "flip", "repeat", "insert"]))
    if kind == "truncate":
        return valid[: draw(st.integers(0, len(valid)))]
    if kind == "repeat":
        start = draw(st.integers(0, len(valid)))
        end = draw(st.integers(start, min(len(valid), start + 200)))
        return valid[:end] + valid[start:end] * draw(st.integers(1, 50)) + valid[end:]
    if kind == "insert":
        at = draw(st.integers(0, len(valid)))
        return valid[:at] + draw(st.binary(min_size=1, max_size=40)) + valid[at:]
    out = bytearray(valid)
    for _ in range(draw(st.integers(1, 8))):
        if out:
            out[draw(st.integers(0, len(out) - 1))] = draw(st.integers(0, 255))
    return bytes(out)
