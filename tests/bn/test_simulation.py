"""Closing the loop in a file: the world applies each selected behavior's effects (--simulate)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from triune._seeding import derive_rng
from triune.bn import Simulation, load_network, parse_network
from triune.cli import main
from triune.errors import FileFormatError

DOCK = """
version: 1
behaviors:
  - name: CLEAN
    preconditions: [charged]
    add: [clean]
    delete: [charged]
  - name: CHARGE
    preconditions: [docked]
    add: [charged]
    delete: [docked]
  - name: GO_DOCK
    add: [docked]
    {world}
goals: {{permanent: [clean]}}
"""


def dock(tmp_path: Path, world: str = "") -> Path:
    path = tmp_path / "dock.yaml"
    path.write_text(DOCK.format(world=world))
    return path


def first_selection(path: Path) -> tuple[int, str]:
    """The first selection's step and behavior, the world left alone (no --simulate)."""
    for result in load_network(path).run(100):
        if result.selected is not None:
            return result.step, result.selected
    raise AssertionError("nothing was selected")


def test_without_a_world_entry_the_effects_happen_at_the_end_of_the_step(tmp_path: Path) -> None:
    path = dock(tmp_path)
    step, selected = first_selection(path)  # the runs agree until the first selection
    assert selected == "GO_DOCK"  # the only executable behavior at the start
    steps = list(Simulation(load_network(path)).run(step + 2))
    assert all(s.state_after == frozenset() for s in steps[:step])
    assert steps[step].effects == ("GO_DOCK",) and steps[step].state_after == {"docked"}
    assert steps[step + 1].result.state == frozenset({"docked"})  # the network sees it next


def test_a_delay_holds_the_effects_back_that_many_steps(tmp_path: Path) -> None:
    path = dock(tmp_path, "world: {delay: 2}")
    step, _ = first_selection(path)
    steps = list(Simulation(load_network(path)).run(step + 3))
    assert [s.state_after for s in steps[step : step + 3]] == [
        frozenset(),
        frozenset(),
        frozenset({"docked"}),
    ]
    assert steps[step + 2].effects == ("GO_DOCK",)


def test_success_is_drawn_from_the_seed_once_per_selection(tmp_path: Path) -> None:
    path = dock(tmp_path, "world: {success: 0.5}")
    for seed in range(6):
        simulation = Simulation(load_network(path), seed=seed)
        draws = derive_rng(seed, "bn", "simulate")
        for s in simulation.run(60):
            if s.result.selected == "GO_DOCK":  # CLEAN and CHARGE always succeed: no draw
                happened = bool(draws.random() < 0.5)
                assert ("GO_DOCK" in s.effects) is happened
    again = [s.state_after for s in Simulation(load_network(path), seed=4).run(60)]
    assert again == [s.state_after for s in Simulation(load_network(path), seed=4).run(60)]


def test_the_command_prints_state_after_only_when_it_simulates(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = dock(tmp_path)
    step, _ = first_selection(path)
    assert main(["bn", "run", str(path), "--steps", str(step + 2), "--json"]) == 0
    plain = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert all("state_after" not in line for line in plain)
    assert plain[step + 1]["state"] == []  # nothing applies the selection
    assert main(["bn", "run", str(path), "--steps", str(step + 2), "--json", "--simulate"]) == 0
    simulated = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert simulated[step]["state_after"] == ["docked"] and simulated[step + 1]["state"] == [
        "docked"
    ]
    assert [line["activation"] for line in simulated[: step + 1]] == [
        line["activation"] for line in plain[: step + 1]
    ]


@pytest.mark.parametrize(
    ("text", "said"),
    [
        (
            "version: 2\nbehaviors: []\n",
            "network file version 2 is newer than this triune reads (1)",
        ),
        ("version: one\nbehaviors: []\n", "field 'version': must be a whole number >= 1"),
        ("behaviors: [{name: A, world: {success: 1.5}}]\n", "'success' must be a probability"),
        ("behaviors: [{name: A, world: {delay: -1}}]\n", "'delay' must be whole steps from 0"),
        (
            "behaviors: [{name: A, world: {odds: 1}}]\n",
            "unknown key 'odds'; allowed: success, delay",
        ),
    ],
)
def test_a_bad_version_or_world_entry_is_named(tmp_path: Path, text: str, said: str) -> None:
    path = tmp_path / "net.yaml"
    path.write_text(text)
    with pytest.raises(FileFormatError, match=re.escape(said)):
        load_network(path)


def test_a_world_entry_is_written_back(tmp_path: Path) -> None:
    scenario = load_network(dock(tmp_path, "world: {success: 0.25, delay: 3}"))
    data = scenario.to_json()
    assert data["behaviors"][2]["world"] == {"success": 0.25, "delay": 3}
    assert parse_network(data).effects["GO_DOCK"].delay == 3


def test_the_dock_example_cleans_again_and_again_only_when_simulated() -> None:
    path = Path(__file__).resolve().parents[2] / "examples" / "networks" / "dock.yaml"
    plain = [r.selected for r in load_network(path).run(60) if r.selected]
    assert set(plain) == {"GO_DOCK"}  # nothing applies it: it is selected again and again
    simulated = [s.result.selected for s in Simulation(load_network(path), seed=1).run(60)]
    cycle = [name for name in simulated if name]
    assert cycle[:3] == ["GO_DOCK", "CHARGE", "CLEAN"] and cycle.count("CLEAN") >= 2
