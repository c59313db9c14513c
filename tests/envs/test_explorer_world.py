"""The explorer's world."""

from __future__ import annotations

import pytest

from triune.envs import ExplorerWorld
from triune.errors import ValidationError


def test_hunger_grows_and_eating_food_resets_it() -> None:
    world = ExplorerWorld(seed=0, hunger_rate=0.1, find_foraging=1.0)
    assert world.propositions() == {"not_hungry", "not_exploring", "not_foundFood"}
    for _ in range(5):
        world.act(None)
    assert world.hunger == pytest.approx(0.5) and world.hungry
    world.act("EAT")  # no food yet: nothing to eat
    assert world.meals == [] and world.hunger == pytest.approx(0.6)
    world.act("FORAGE")  # finds food for sure
    assert world.food and "foundFood" in world.propositions()
    world.act("EAT")
    assert [(m.tick, m.hungry) for m in world.meals] == [(7, True)]
    assert world.hunger == pytest.approx(0.1) and not world.food


def test_exploring_is_a_state_foraging_ends() -> None:
    world = ExplorerWorld(seed=1, find_exploring=0.0)
    world.act("EXPLORE")
    assert "exploring" in world.propositions() and not world.food
    world.act("FORAGE")
    assert "not_exploring" in world.propositions()


def test_the_same_seed_gives_the_same_chances() -> None:
    def trace(seed: int) -> list[bool]:
        world = ExplorerWorld(seed=seed)
        out = []
        for _ in range(50):
            world.act("FORAGE")
            out.append(world.food)
            world.act("EAT")
        return out

    assert trace(3) == trace(3) and trace(3) != trace(4)


def test_bad_settings_and_actions_are_named() -> None:
    with pytest.raises(ValidationError, match="hunger_rate must be in \\[0, 1\\], got 2"):
        ExplorerWorld(hunger_rate=2)
    with pytest.raises(
        ValidationError, match="unknown behavior 'SLEEP'; known: EXPLORE, FORAGE, EAT"
    ):
        ExplorerWorld().act("SLEEP")
