"""Users no one here wrote: seeded profiles whose next want depends on the last K wants.

A generated user of order K wants a few of the building's actions (``wants``, drawn from the
seed). Its routine has a row for the day's start, one for each want, and one for each
history of 2, …, K wants: every history of length up to K that can end a day's wants, so a
day's next want always follows the row of its last K wants (fewer at the day's start). Each
row is drawn from a symmetric Dirichlet distribution of ``concentration``: the lower, the
more one want dominates each row. The rows of different lengths are drawn independently, so
knowing the last K wants tells more than knowing fewer: the user is of order K. No row has a
zero (each is raised to at least :data:`FLOOR` and scaled back to 1), so every history the
profile names can occur. With ``phases`` the routine is drawn anew every ``phase_days`` days.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np

from triune._checks import whole
from triune._seeding import derive_rng
from triune.assistive.agent import START
from triune.assistive.users._profile import PROFILE_VERSION, parse_profile
from triune.assistive.world import Building
from triune.errors import ValidationError

ORDERS = (1, 2, 3)
"""The orders a generated user may have."""
CONCENTRATION = 0.3
"""The Dirichlet concentration of a row, by default."""
WANTS = 5
"""How many of the building's actions a generated user wants, by default."""
WANTS_PER_DAY = 8
BCI_ACCURACY = 0.9
PHASE_DAYS = 15
"""How many days each routine lasts when a user has several."""
FLOOR = 1e-3
"""The least probability of a want in a row (so every history can occur)."""
MAX_USERS = 10_000
"""The most users one call generates."""


def generate_profiles(
    order: int,
    count: int,
    seed: int,
    building: Building,
    *,
    concentration: float = CONCENTRATION,
    wants: int = WANTS,
    wants_per_day: int = WANTS_PER_DAY,
    bci_accuracy: float = BCI_ACCURACY,
    phases: int = 1,
    phase_days: int = PHASE_DAYS,
) -> list[dict[str, Any]]:
    """``count`` profiles of order ``order`` on ``building``, as profile files' JSON data.

    Each is checked as a profile file is (:func:`~triune.assistive.users.parse_profile`). The
    same arguments give the same profiles.

    Raises:
        ValidationError: an order other than 1, 2 or 3, or a value out of its range.
    """
    if order not in ORDERS:
        raise ValidationError(f"users generate: --order must be 1, 2 or 3, got {order!r}")
    count = whole(count, "users generate", "--count", minimum=1)
    if count > MAX_USERS:
        raise ValidationError(f"users generate: --count must be at most {MAX_USERS}, got {count}")
    actions = building.actions()
    wants = whole(wants, "users generate", "--wants", minimum=2)
    if wants > len(actions):
        raise ValidationError(
            f"users generate: --wants must be at most the building's {len(actions)} actions, "
            f"got {wants}"
        )
    if not (math.isfinite(concentration) and 0.0 < concentration <= 1e3):
        raise ValidationError(
            f"users generate: --concentration must be in (0, 1000], got {concentration!r}"
        )
    phases = whole(phases, "users generate", "--phases", minimum=1)
    phase_days = whole(phase_days, "users generate", "--phase-days", minimum=1)
    out = []
    for i in range(count):
        rng = derive_rng(seed, "assistive-users", f"order {order}", f"user {i}")
        chosen = sorted(rng.choice(actions, size=wants, replace=False).tolist())
        routines = [_rows(rng, chosen, order, concentration) for _ in range(phases)]
        data: dict[str, Any] = {
            "version": PROFILE_VERSION,
            "name": f"order{order}-{seed}-{i + 1}",
            "start": str(rng.choice(building.room_names)),
            "bci_accuracy": bci_accuracy,
            "wants_per_day": wants_per_day,
        }
        if phases == 1:
            data["transitions"] = routines[0]
        else:
            data["phases"] = [
                {"from_day": 1 + k * phase_days, "transitions": rows}
                for k, rows in enumerate(routines)
            ]
        parse_profile(data, building, f"<generated user {data['name']}>")
        out.append(data)
    return out


def _rows(
    rng: np.random.Generator, wants: list[str], order: int, concentration: float
) -> dict[str, dict[str, float]]:
    """The day's start, and every history of 1 to ``order`` wants, each a drawn row."""
    rows = {START: _row(rng, wants, concentration)}
    for length in range(1, order + 1):
        for history in itertools.product(wants, repeat=length):
            rows[">".join(history)] = _row(rng, wants, concentration)
    return rows


def _row(rng: np.random.Generator, wants: list[str], concentration: float) -> dict[str, float]:
    """One row: Dirichlet odds over ``wants``, none below :data:`FLOOR`, summing to 1."""
    odds = np.maximum(rng.dirichlet(np.full(len(wants), concentration)), FLOOR)
    odds = odds / odds.sum()
    return {w: float(p) for w, p in zip(wants, odds, strict=True)}
