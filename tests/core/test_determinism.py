"""Stepped runs with the same seed are identical, step by step."""

from __future__ import annotations

from typing import Any

from triune.demo import Demo


def snapshots(seed: int, steps: int) -> list[dict[str, Any]]:
    demo = Demo(seed)
    out = []
    for _ in range(steps):
        demo.step()
        snap = demo.mind.snapshot()
        snap["room"] = (demo.room.temperature, demo.room.heater)
        out.append(snap)
    return out


def test_the_same_seed_gives_identical_snapshots_at_every_step() -> None:
    first, second = snapshots(11, 60), snapshots(11, 60)
    for a, b in zip(first, second, strict=True):
        assert a == b


def test_a_different_seed_gives_a_different_run() -> None:
    assert snapshots(11, 30) != snapshots(12, 30)
