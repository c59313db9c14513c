"""Turning memory contents into JSON."""

from __future__ import annotations

import dataclasses
import enum
import json

import numpy as np

from triune._jsonable import to_jsonable


class Color(enum.Enum):
    RED = "red"


@dataclasses.dataclass
class Point:
    x: int
    y: float


def test_values_become_plain_json() -> None:
    value = {
        "n": np.int64(3),
        "a": np.arange(3),
        "s": {3, 1, 2},
        "t": (1, "a"),
        "e": Color.RED,
        "p": Point(1, 2.5),
        "nan": float("nan"),
        "inf": float("-inf"),
        "o": object,
    }
    data = to_jsonable(value)
    assert data == {
        "n": 3,
        "a": [0, 1, 2],
        "s": [1, 2, 3],
        "t": [1, "a"],
        "e": "red",
        "p": {"x": 1, "y": 2.5},
        "nan": "nan",
        "inf": "-inf",
        "o": "<class 'object'>",
    }
    json.dumps(data, allow_nan=False)
