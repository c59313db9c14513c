"""Selection policies."""

from __future__ import annotations

import numpy as np
import pytest

from triune import Policy
from triune.core import choose
from triune.errors import ValidationError


def test_parse_accepts_policies_and_their_names() -> None:
    assert Policy.parse("MAX") is Policy.MAX
    assert Policy.parse("random_proportional") is Policy.RANDOM_PROPORTIONAL
    assert Policy.parse(Policy.MIN) is Policy.MIN


def test_parse_rejects_unknown_names_listing_the_allowed_ones() -> None:
    with pytest.raises(
        ValidationError, match=r"container 'c': unknown policy 'best'; allowed: max, min"
    ):
        Policy.parse("best", "container 'c'")


def test_max_and_min_pick_the_extreme_without_drawing_when_unique() -> None:
    rng = np.random.default_rng(0)
    state = rng.bit_generator.state
    assert choose([0.1, 0.9, 0.5], Policy.MAX, rng) == 1
    assert choose([0.1, 0.9, 0.5], Policy.MIN, rng) == 0
    assert rng.bit_generator.state == state


def test_proportional_never_picks_zero_weights_and_follows_the_weights() -> None:
    rng = np.random.default_rng(1)
    picks = [choose([0.0, 1.0, 3.0, -2.0], Policy.RANDOM_PROPORTIONAL, rng) for _ in range(4000)]
    counts = np.bincount(picks, minlength=4)
    assert counts[0] == 0 and counts[3] == 0
    assert counts[2] / 4000 == pytest.approx(0.75, abs=0.03)


def test_proportional_with_all_zero_weights_is_uniform() -> None:
    rng = np.random.default_rng(2)
    counts = np.bincount([choose([0.0] * 4, Policy.RANDOM_PROPORTIONAL, rng) for _ in range(4000)])
    assert np.all(np.abs(counts / 4000 - 0.25) < 0.03)
