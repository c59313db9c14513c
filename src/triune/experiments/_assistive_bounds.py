"""The two checks every study of simulated users makes, the bounds of its accept rates.

The oracle accepts every want, and without an agent nothing is accepted.
"""

from __future__ import annotations

from collections.abc import Sequence

from triune.experiments._registry import Check


def bounds_checks(oracle: Sequence[float], none: Sequence[float], each: str) -> list[Check]:
    """The oracle's accept rates all 1, and those without an agent all 0.

    ``each`` names what the rates are of, in the checks' names ("profile", "order").
    """
    return [
        Check(
            f"the oracle's accept rate, every {each}",
            1.0,
            ", ".join(f"{v:.3f}" for v in oracle),
            all(v == 1.0 for v in oracle),
            "the simulation takes every right suggestion",
            reference_source="ours",
        ),
        Check(
            f"the accept rate without an agent, every {each}",
            0.0,
            ", ".join(f"{v:.3f}" for v in none),
            all(v == 0.0 for v in none),
            reference_source="ours",
        ),
    ]
