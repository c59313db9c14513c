"""Maes' robot (1989): sand a board and spray-paint yourself, with two hands or with one.

The task of P. Maes, "How to do the right thing" (Connection Science 1(3), 1989): a robot
must have the board sanded and itself painted. It can pick up and put down the sprayer, the
sander and the board, sand the board held in a hand or put in the vise, place the board in
the vise, and spray-paint itself, which leaves it no longer operational (so it must sand
first). At the start every object lies somewhere, the robot is operational and its hands are
empty.

Maes writes one proposition ``hand-is-empty``; for a robot with two hands each hand has its
own (``left-empty``, ``right-empty``), and so does each object held (``sander-in-left``), so
that putting an object down empties the hand that held it. With two hands the board can be
sanded held in one hand with the sander in the other, or in the vise; with one hand only in
the vise. Maes' parameters were π = 20, θ = 45, φ = 20, γ = 70, δ = 50.
"""

from __future__ import annotations

from triune.bn._behavior import Behavior
from triune.bn._goals import Goals
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters

OBJECTS = ("sprayer", "sander", "board")
HANDS = ("left", "right")
GOALS = ("board-sanded", "self-painted")
MAES_PARAMETERS = {"phi": 20.0, "gamma": 70.0, "delta": 50.0, "pi": 20.0, "theta": 45.0}
"""The parameters of Maes' (1989) robot."""


def robot_behaviors(hands: int, resources: bool = False) -> list[Behavior]:
    """The robot's competence modules for ``hands`` hands (1 or 2).

    With ``resources`` each module uses the hands and the objects it acts with (one unit of
    each), so that in a network whose behaviors run concurrently no hand does two things and
    no object is taken twice in one step.
    """
    if hands not in (1, 2):
        raise ValueError(f"Maes' robot: hands must be 1 or 2, got {hands!r}")
    used = HANDS[:hands]
    out = [_module(hands, resources, *spec) for spec in _modules(used)]
    return out


def _module(
    hands: int,
    resources: bool,
    name: str,
    preconditions: list[str],
    add: list[str],
    delete: list[str],
    takes: list[str],
) -> Behavior:
    uses = dict.fromkeys(takes, 1) if resources else None
    return Behavior(name, preconditions, add=add, delete=delete, uses=uses)


def _modules(used: tuple[str, ...]) -> list[tuple[str, list[str], list[str], list[str], list[str]]]:
    """(name, preconditions, add, delete, the hands and objects it acts with) of each module."""
    out = []
    for hand in used:
        for thing in OBJECTS:
            out.append(
                (
                    f"PICK-UP-{thing.upper()}-{hand.upper()}",
                    [f"{thing}-somewhere", f"{hand}-empty"],
                    [f"{thing}-in-{hand}"],
                    [f"{thing}-somewhere", f"{hand}-empty"],
                    [hand, thing],
                )
            )
            out.append(
                (
                    f"PUT-DOWN-{thing.upper()}-{hand.upper()}",
                    [f"{thing}-in-{hand}"],
                    [f"{thing}-somewhere", f"{hand}-empty"],
                    [f"{thing}-in-{hand}"],
                    [hand, thing],
                )
            )
    for hand in used:
        other = [h for h in used if h != hand]
        for second in other:
            out.append(
                (
                    f"SAND-BOARD-IN-HAND-{hand.upper()}",
                    ["operational", f"board-in-{hand}", f"sander-in-{second}"],
                    ["board-sanded"],
                    [],
                    [hand, second, "board", "sander"],
                )
            )
        out.append(
            (
                f"SAND-BOARD-IN-VISE-{hand.upper()}",
                ["operational", "board-in-vise", f"sander-in-{hand}"],
                ["board-sanded"],
                [],
                [hand, "board", "sander"],
            )
        )
        out.append(
            (
                f"SPRAY-PAINT-SELF-{hand.upper()}",
                ["operational", f"sprayer-in-{hand}"],
                ["self-painted"],
                ["operational"],
                [hand, "sprayer"],
            )
        )
        out.append(
            (
                f"PLACE-BOARD-IN-VISE-{hand.upper()}",
                [f"board-in-{hand}"],
                [f"{hand}-empty", "board-in-vise"],
                [f"board-in-{hand}"],
                [hand, "board"],
            )
        )
    return out


def robot_start(hands: int) -> list[str]:
    """Every object somewhere, operational, every hand empty."""
    return (
        [f"{thing}-somewhere" for thing in OBJECTS]
        + ["operational"]
        + [f"{hand}-empty" for hand in HANDS[:hands]]
    )


def robot_network(hands: int, parameters: Parameters) -> BehaviorNetwork:
    """Maes' robot with ``hands`` hands; its once-only goals: the board sanded, itself painted.

    In a mode whose behaviors use resources, the hands and the objects are resources of one
    unit each (:func:`robot_behaviors`).
    """
    resources = parameters.mode.syntax.resources
    units = dict.fromkeys((*HANDS[:hands], *OBJECTS), 1) if resources else None
    return BehaviorNetwork(
        robot_behaviors(hands, resources),
        parameters,
        state=robot_start(hands),
        goals=Goals(once_only=GOALS),
        resources=units,
    )
