"""The checks every parameter goes through: what they accept, and the one line they raise."""

from __future__ import annotations

import numpy as np
import pytest

from triune._checks import finite, is_number, is_whole, non_empty_text, unit_interval, whole
from triune.errors import ValidationError


def test_whole_numbers_and_numbers_leave_booleans_out() -> None:
    assert is_whole(3) and is_whole(np.int64(3)) and not is_whole(True) and not is_whole(3.0)
    assert is_number(2.5) and is_number(np.float32(1)) and is_number(3) and not is_number(False)
    assert not is_number("1")


def test_whole_keeps_an_int_and_names_the_field() -> None:
    assert whole(np.int64(4), "tracer", "keep", 1) == 4 and type(whole(4, "t", "k")) is int
    with pytest.raises(ValidationError, match=r"^tracer: keep must be a whole number >= 1, got 0$"):
        whole(0, "tracer", "keep", 1)
    with pytest.raises(ValidationError, match=r"got True$"):
        whole(True, "tracer", "keep")


def test_finite_bounds_inclusive_and_exclusive() -> None:
    assert finite(0, "p", "phi", 0.0, 1e6) == 0.0
    with pytest.raises(
        ValidationError, match=r"^p: gamma must be a finite number > 0 and <= 1e\+06"
    ):
        finite(0, "p", "gamma", 0.0, 1e6, above=True)
    for bad in (float("nan"), float("inf"), "1", None):
        with pytest.raises(ValidationError, match="must be a finite number, got"):
            finite(bad, "memory 'x'", "evaluation")


def test_unit_interval_and_names() -> None:
    assert unit_interval(1, "codelet 'c'", "activation") == 1.0
    with pytest.raises(ValidationError, match=r"activation must be a number in \[0, 1\], got 1\.5"):
        unit_interval(1.5, "codelet 'c'", "activation")
    assert non_empty_text("lab", "RedisStore", "namespace") == "lab"
    with pytest.raises(ValidationError, match="namespace must be a non-empty text, got '  '"):
        non_empty_text("  ", "RedisStore", "namespace")
