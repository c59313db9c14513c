"""A continuous explorer's world: hunger and energy as degrees, for extended networks.

The explorer of the thesis' Tables 4.1 and 4.2 with its hunger no longer cut into hungry or
not, and with energy that exploring and foraging spend and resting restores. The world speaks
in truth values (:meth:`ForagerWorld.truth`): ``hungry`` is the hunger, ``not_hungry`` one
minus it, ``energetic`` the energy and ``tired`` one minus it; ``foundFood`` and ``exploring``
are 0 or 1. A network that reads only true and false sees each proposition true when its
value is at least 0.5 (:meth:`ForagerWorld.propositions`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from triune._seeding import derive_rng
from triune.errors import ValidationError

FORAGER_ACTIONS = ("EXPLORE", "FORAGE", "EAT", "REST")
HUNGRY_AT = 0.5
"""The hunger from which the forager counts as hungry (and a proposition as true)."""


FORAGING_EFFORT = 1.5
"""Foraging spends this many times the energy exploring does."""


@dataclass
class ForagerWorld:
    """A seeded world of hunger, energy and food.

    Each tick every behavior that runs acts (an extended network may run several; one chance
    is drawn per tick, before any acts), then hunger grows by ``hunger_rate`` (up to 1):

    - ``EXPLORE``: the forager is exploring and finds food with probability
      ``find_exploring``; it spends ``effort`` energy;
    - ``FORAGE``: it stops exploring, finds food with probability ``find_foraging`` and
      spends 1.5 × ``effort``;
    - ``EAT``: if it holds food, hunger drops to 0 and the food is gone;
    - ``REST``: it stops exploring and regains ``rest`` energy (up to 1).

    Exploring and foraging need some energy left; without it they do nothing.

    Args:
        seed: Seeds the world's chances.
        hunger_rate: Hunger added each tick.
        effort: Energy exploring spends.
        rest: Energy a rest restores.
        find_exploring: Chance that exploring finds food.
        find_foraging: Chance that foraging finds food.
    """

    seed: int = 0
    hunger_rate: float = 0.05
    effort: float = 0.08
    rest: float = 0.25
    find_exploring: float = 0.15
    find_foraging: float = 0.5
    hunger: float = 0.0
    energy: float = 1.0
    food: bool = False
    exploring: bool = False
    tick: int = 0
    meals: list[tuple[int, float]] = field(default_factory=list)
    """(tick, hunger) of each meal."""
    hungry_ticks: int = 0
    idle_ticks: int = 0
    rng: np.random.Generator = field(init=False, repr=False)

    def __post_init__(self) -> None:
        for name in ("hunger_rate", "effort", "rest", "find_exploring", "find_foraging"):
            value = getattr(self, name)
            if not 0.0 <= float(value) <= 1.0:
                raise ValidationError(f"forager world: {name} must be in [0, 1], got {value!r}")
        self.rng = derive_rng(self.seed, "forager-world")

    def truth(self) -> dict[str, float]:
        """Every proposition's truth value."""
        return {
            "hungry": self.hunger,
            "not_hungry": 1.0 - self.hunger,
            "energetic": self.energy,
            "tired": 1.0 - self.energy,
            "foundFood": float(self.food),
            "exploring": float(self.exploring),
        }

    def propositions(self) -> set[str]:
        """The propositions whose truth value is at least 0.5."""
        return {p for p, value in self.truth().items() if value >= HUNGRY_AT}

    def act(self, behaviors: Iterable[str]) -> None:
        """Let ``behaviors`` act (none: the forager idles), then one tick of time pass.

        Raises:
            ValidationError: an unknown behavior.
        """
        names = list(behaviors)
        unknown = [b for b in names if b not in FORAGER_ACTIONS]
        if unknown:
            known = ", ".join(FORAGER_ACTIONS)
            raise ValidationError(f"forager world: unknown behavior {unknown[0]!r}; known: {known}")
        chance = float(self.rng.random())
        self.idle_ticks += not names
        for behavior in names:
            if behavior in ("EXPLORE", "FORAGE") and self.energy > 0:
                foraging = behavior == "FORAGE"
                self.exploring = not foraging
                found = self.find_foraging if foraging else self.find_exploring
                self.food = self.food or chance < found
                spent = self.effort * (FORAGING_EFFORT if foraging else 1.0)
                self.energy = max(0.0, round(self.energy - spent, 12))
            elif behavior == "EAT" and self.food:
                self.meals.append((self.tick, self.hunger))
                self.hunger = 0.0
                self.food = False
            elif behavior == "REST":
                self.exploring = False
                self.energy = min(1.0, round(self.energy + self.rest, 12))
        self.hungry_ticks += self.hunger >= HUNGRY_AT
        self.hunger = min(1.0, round(self.hunger + self.hunger_rate, 12))  # 10 × 0.05 is 0.5
        self.tick += 1
