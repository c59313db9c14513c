"""Seeded random generators derived from a seed and names, stable across runs and machines."""

from __future__ import annotations

import zlib

import numpy as np


def derive_rng(seed: int | None, *keys: str) -> np.random.Generator:
    """Return a generator determined by ``seed`` and the ``keys`` (names, not positions).

    Python's ``hash`` of a string changes between processes, so keys are turned
    into numbers with CRC-32, which does not. ``seed=None`` draws fresh entropy
    from the operating system.
    """
    if seed is None:
        return np.random.default_rng()
    entropy = [int(seed) & 0xFFFFFFFFFFFFFFFF, *(zlib.crc32(key.encode("utf-8")) for key in keys)]
    return np.random.default_rng(np.random.SeedSequence(entropy))
