"""The extended network's experiments: the continuous explorer and the kitchen, and their worlds."""

from __future__ import annotations

from pathlib import Path

import pytest

from triune.bn import EXTENDED, MAES, SPBN
from triune.bn.forager import forager_network
from triune.bn.kitchen import kitchen_network
from triune.envs import ForagerWorld, KitchenWorld
from triune.errors import ValidationError
from triune.experiments import REGISTRY, Context, Progress
from triune.experiments.continuous_explorer import run_forager
from triune.experiments.kitchen import run_kitchen


def test_the_forager_world_speaks_in_degrees_and_cuts_them_at_one_half() -> None:
    world = ForagerWorld(seed=0)
    for _ in range(10):  # ten idle ticks: hunger 0.05 each
        world.act([])
    assert world.truth()["hungry"] == pytest.approx(0.5)
    assert world.truth()["not_hungry"] == pytest.approx(0.5)
    assert "hungry" in world.propositions() and world.idle_ticks == 10
    world.act(["REST", "EXPLORE"])  # rest (energy stays 1), then explore: 1 − 0.08
    assert world.energy == pytest.approx(0.92) and world.exploring
    with pytest.raises(ValidationError, match="unknown behavior 'FLY'"):
        world.act(["FLY"])


def test_the_kitchen_needs_every_turn_of_work_before_serving() -> None:
    world = KitchenWorld(seed=0, success=1.0)
    world.act(["SERVE"])
    assert not world.done
    for _ in range(4):
        world.act(["BOIL", "CHOP"])
    assert world.truth() == {"boiled": 1.0, "chopped": 0.0, "served": 0.0}  # 4 × 0.2 chopped
    world.act(["CHOP"])
    world.act(["SERVE"])
    assert world.truth()["served"] == 1.0 and world.turns == {"BOIL": 4, "CHOP": 5, "SERVE": 2}


def test_the_networks_differ_only_where_their_kinds_say() -> None:
    maes, spbn, extended = (forager_network(k) for k in ("maes", "spbn", "extended"))
    assert maes.behavior("EAT").preconditions == ("foundFood", "hungry")
    assert spbn.behavior("EAT").soft_preconditions == ("hungry",)
    assert extended.behavior("FORAGE").expectation("foundFood") == 0.5
    assert (maes.mode, spbn.mode, extended.mode) == (MAES, SPBN, EXTENDED)
    assert dict(extended.behavior("REST").uses) == {"body": 1}
    assert dict(kitchen_network(True).resources) == {"stove": 1, "hands": 1}
    assert dict(kitchen_network(False).behavior("BOIL").uses) == {"body": 1}


def test_the_same_seed_gives_the_same_run() -> None:
    assert run_forager("extended", 3, 100, 0.2, 0.1) == run_forager("extended", 3, 100, 0.2, 0.1)
    assert run_kitchen(True, 3, 0.1) == run_kitchen(True, 3, 0.1)


def test_stove_and_hands_boil_and_chop_in_the_same_steps() -> None:
    both, one = run_kitchen(True, 0, 0.1), run_kitchen(False, 0, 0.1)
    assert both["together"] > 0 and one["together"] == 0
    assert both["steps"] < one["steps"]


@pytest.mark.parametrize(
    "name",
    [
        "continuous-explorer",
        "kitchen",
        pytest.param(
            "assistive-learning",
            marks=pytest.mark.over_budget(reason="GLAS learns through 84 simulated days"),
        ),
    ],
)
def test_the_quick_runs_agree_with_what_we_found(name: str, tmp_path: Path) -> None:
    outcome = REGISTRY.get(name).run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate(name)  # a verdict, and its summary finished prose
    assert outcome.status == "agrees", [c for c in outcome.checks if not c.agrees]
    assert all(c.reference_source == "ours" for c in outcome.checks)
