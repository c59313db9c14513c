"""Selection policies shared by memory containers and the global workspace."""

from __future__ import annotations

import enum
from collections.abc import Sequence

import numpy as np

from triune.errors import ValidationError


class Policy(enum.Enum):
    """How one element is picked among several by their evaluations (or activations)."""

    MAX = "max"
    """The element with the highest value; ties are broken at random, by a seeded generator."""
    MIN = "min"
    """The element with the lowest value; ties are broken at random, by a seeded generator."""
    RANDOM_FLAT = "random_flat"
    """Any element, uniformly at random."""
    RANDOM_PROPORTIONAL = "random_proportional"
    """An element drawn with probability proportional to its value (negative values count as 0;
    when every value is 0 the draw is uniform)."""
    ITERATE = "iterate"
    """Each pick takes the next element in order, wrapping around."""

    @classmethod
    def parse(cls, value: Policy | str, where: str = "policy") -> Policy:
        """Return ``value`` as a :class:`Policy`, accepting its string value (``"max"``...).

        Raises:
            ValidationError: the string names no policy; the message lists the allowed ones.
        """
        if isinstance(value, Policy):
            return value
        try:
            return cls(str(value).lower())
        except ValueError:
            allowed = ", ".join(p.value for p in cls)
            raise ValidationError(
                f"{where}: unknown policy {value!r}; allowed: {allowed}"
            ) from None


def choose(values: Sequence[float], policy: Policy, rng: np.random.Generator) -> int:
    """Return the index picked by ``policy`` among ``values`` (which must not be empty).

    :attr:`Policy.ITERATE` keeps a position between picks, so its callers handle it;
    here it picks the first element.
    """
    n = len(values)
    if n == 1 or policy is Policy.ITERATE:
        return 0
    if policy is Policy.MAX or policy is Policy.MIN:
        best = max(values) if policy is Policy.MAX else min(values)
        tied = [i for i, v in enumerate(values) if v == best]
        return tied[0] if len(tied) == 1 else tied[int(rng.integers(len(tied)))]
    if policy is Policy.RANDOM_FLAT:
        return int(rng.integers(n))
    weights = np.clip(np.asarray(values, dtype=float), 0.0, None)
    total = float(weights.sum())
    if total <= 0.0:
        return int(rng.integers(n))
    return int(rng.choice(n, p=weights / total))
