"""The checks every parameter and setting goes through, with messages that name the field.

Each takes the value, the owner (``"mind"``, ``"tracer"``, ``"GLAS"``) and the field, and
returns the value as it is kept, or raises :class:`~triune.errors.ValidationError`:
``tracer: keep must be a whole number >= 1, got 0``.
"""

from __future__ import annotations

import math
import numbers
from typing import Any, TypeGuard
from urllib.parse import urlsplit

from triune._limits import brief
from triune.errors import ValidationError


def is_whole(value: Any) -> TypeGuard[int]:
    """Whether ``value`` is an integer (numpy's too), and not a boolean."""
    return isinstance(value, numbers.Integral) and not isinstance(value, bool)


def is_number(value: Any) -> TypeGuard[float]:
    """Whether ``value`` is a real number (numpy's too), and not a boolean."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def whole(value: Any, owner: str, field: str, minimum: int = 0, maximum: int | None = None) -> int:
    """``value`` as an ``int`` of at least ``minimum`` (and at most ``maximum``, if given)."""
    if not is_whole(value) or value < minimum:
        raise ValidationError(
            f"{owner}: {field} must be a whole number >= {minimum}, got {brief(value)}"
        )
    if maximum is not None and value > maximum:
        raise ValidationError(
            f"{owner}: {field} must be a whole number from {minimum} to {maximum:,}, "
            f"got {brief(value)}"
        )
    return int(value)


def finite(
    value: Any,
    owner: str,
    field: str,
    low: float | None = None,
    high: float | None = None,
    *,
    above: bool = False,
) -> float:
    """``value`` as a finite ``float`` within ``low`` (excluded with ``above``) and ``high``."""
    number = float(value) if is_number(value) else math.nan
    ok = math.isfinite(number)
    if ok and low is not None:
        ok = number > low if above else number >= low
    if ok and high is not None:
        ok = number <= high
    if not ok:
        bounds = []
        if low is not None:
            bounds.append(f"{'>' if above else '>='} {low:g}")
        if high is not None:
            bounds.append(f"<= {high:g}")
        within = f" {' and '.join(bounds)}" if bounds else ""
        raise ValidationError(
            f"{owner}: {field} must be a finite number{within}, got {brief(value)}"
        )
    return number


def unit_interval(value: Any, owner: str, field: str) -> float:
    """``value`` as a ``float`` in [0, 1]."""
    number = float(value) if is_number(value) else math.nan
    if not 0.0 <= number <= 1.0:
        raise ValidationError(f"{owner}: {field} must be a number in [0, 1], got {brief(value)}")
    return number


def non_empty_text(value: Any, owner: str, field: str) -> str:
    """``value`` as a non-empty text with something besides blanks."""
    if not isinstance(value, str) or not value.strip():
        raise ValidationError(f"{owner}: {field} must be a non-empty text, got {brief(value)}")
    return value


def check_origin(text: str) -> str:
    """``text`` as a web origin (``http://localhost:3000``): scheme, host and port, no path.

    Raises:
        ValidationError: not an http or https origin, or ``*`` (never allowed: name each one).
    """
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError:
        parts, port = None, None
    if (
        parts is None
        or parts.scheme not in ("http", "https")
        or not parts.hostname
        or parts.path not in ("", "/")
        or parts.query
        or parts.fragment
        or parts.username is not None
    ):
        raise ValidationError(
            f"--allow-origin: {text[:80]!r} is not an origin: give scheme, host and port, "
            "for example http://localhost:3000 (never *)"
        )
    host = parts.hostname.lower()
    shown = f"[{host}]" if ":" in host else host
    return f"{parts.scheme}://{shown}" + ("" if port is None else f":{port}")
