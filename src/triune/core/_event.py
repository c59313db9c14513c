"""The base of every event of a mind: its place in the mind's order, its time and step."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, fields
from typing import Any, ClassVar

from triune._jsonable import to_jsonable

_OWN_FIELDS: dict[type, tuple[str, ...]] = {}
PLAIN_TYPES = (int, str, bool, type(None))
"""The types whose values are JSON as they are (a float may be NaN)."""
_ENCODE = json.JSONEncoder(separators=(",", ":"), check_circular=False).encode
text_json = json.encoder.encode_basestring
"""A string as JSON text (the C function)."""


def scalar_json(value: Any) -> str:
    """A value as JSON text: spelled out for the common scalars, else through the encoder."""
    kind = type(value)
    if kind is int:
        return str(value)
    if kind is str:
        return str(text_json(value))
    if value is None:
        return "null"
    if kind is float and math.isfinite(value):
        return repr(value)
    return _ENCODE(value if kind in PLAIN_TYPES else to_jsonable(value))


@dataclass(frozen=True)
class Event:
    """Something that happened in a mind.

    Attributes:
        sequence: Its place among the mind's events, from 1.
        time: When, in epoch seconds.
        step: The cycle it belongs to in stepped mode; ``None`` in real time.
    """

    kind: ClassVar[str] = "event"
    subject_field: ClassVar[str | None] = None
    """The field naming what the event is about (a codelet, a memory), which a trace indexes."""
    digest: ClassVar[bool] = False
    """Whether it sums up other events: then only subscribers that name its kind get it."""
    sequence: int
    time: float
    step: int | None

    @property
    def subject(self) -> str | None:
        """What the event is about: a codelet's or memory's name, or ``None``."""
        return None if self.subject_field is None else str(getattr(self, self.subject_field))

    def record(self) -> dict[str, Any]:
        """The event's own fields (all but sequence, time and step) as JSON data."""
        names = _OWN_FIELDS.get(type(self))
        if names is None:
            names = _OWN_FIELDS[type(self)] = tuple(
                f.name for f in fields(self) if f.name not in ("sequence", "time", "step")
            )
        out = {}
        for name in names:
            value = getattr(self, name)
            out[name] = value if type(value) in PLAIN_TYPES else to_jsonable(value)
        return out

    def record_json(self) -> str:
        """:meth:`record` as JSON text (what a trace store writes)."""
        record = self.record()
        return _ENCODE(record) if record else "{}"
