"""Maes' robot: the network, a plan that solves it by hand, and the experiment over the modes."""

from __future__ import annotations

from pathlib import Path

from triune.bn import MAES, Parameters, Scenario, load_network
from triune.bn.maes_robot import MAES_PARAMETERS, robot_behaviors, robot_network
from triune.experiments import REGISTRY, Context, Progress

EXAMPLE = Path(__file__).parents[2] / "examples" / "networks" / "maes_robot.yaml"
ONE_HAND_PLAN = [
    "PICK-UP-BOARD-LEFT",
    "PLACE-BOARD-IN-VISE-LEFT",
    "PICK-UP-SANDER-LEFT",
    "SAND-BOARD-IN-VISE-LEFT",
    "PUT-DOWN-SANDER-LEFT",
    "PICK-UP-SPRAYER-LEFT",
    "SPRAY-PAINT-SELF-LEFT",
]


def test_two_hands_have_twenty_modules_and_one_hand_nine() -> None:
    assert len(robot_behaviors(2)) == 20  # 12 pick up / put down, 2 of each other kind
    assert len(robot_behaviors(1)) == 9  # no sanding in hand with one hand
    assert all(not b.uses for b in robot_behaviors(2))
    assert dict(robot_behaviors(2, resources=True)[0].uses) == {"left": 1, "sprayer": 1}


def test_the_one_handed_task_is_solved_by_seven_steps_by_hand() -> None:
    net = robot_network(1, Parameters(mode=MAES))
    for name in ONE_HAND_PLAN:
        assert net.executable(name), (name, sorted(net.state))
        behavior = net.behavior(name)
        net.update_state(set=behavior.add, unset=behavior.delete)
    assert {"board-sanded", "self-painted"} <= net.state
    assert "operational" not in net.state


def test_the_example_file_is_the_two_handed_robot_with_maes_parameters() -> None:
    loaded = load_network(EXAMPLE).network
    built = robot_network(2, Parameters.for_mode(MAES, **MAES_PARAMETERS))
    assert loaded.mode is MAES and loaded.parameters == built.parameters
    assert loaded.behaviors == built.behaviors and loaded.state == built.state
    assert loaded.goals.once_only == built.goals.once_only
    assert Scenario(loaded).timeline == ()


def test_the_experiment_reports_every_mode_and_maes_network_solves_two_hands(
    tmp_path: Path,
) -> None:
    outcome = REGISTRY.get("maes-robot").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("maes-robot")
    rows = outcome.numbers["rows"]
    assert {r["mode"] for r in rows} == {"maes", "spbn", "extended", "dorer", "cst"}
    assert len(rows) == 20 and all((r["both"] is None) == (r["stuck"] is not None) for r in rows)
    (check,) = outcome.checks
    assert check.reference_source == "literature" and check.agrees is True
