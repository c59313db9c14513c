"""The continuous explorer's networks: Maes', the spBN and the extended network.

The explorer of the thesis' Tables 4.1 and 4.2 with a fourth behavior, REST, for a world of
degrees (:class:`~triune.envs.ForagerWorld`): hunger and energy are truth values in [0, 1].
The three networks have the same behaviors and goals (exploring, not_hungry, energetic):

- Maes' (mode ``maes``): EAT needs hungry;
- the spBN: hungry is a soft precondition of EAT;
- the extended network: as the spBN, reading the truth values themselves, with the
  expectations of finding food (0.15 exploring, 0.5 foraging), the goal ``exploring``
  relevant as far as the forager is not hungry, and one ``body`` that every behavior uses
  (so one behavior runs at a time, as in the other two).
"""

from __future__ import annotations

from dataclasses import replace

from triune.bn._behavior import Behavior
from triune.bn._goals import Goals
from triune.bn._mode_extended import EXTENDED
from triune.bn._mode_spbn import MAES, SPBN
from triune.bn._modes import NetworkMode
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters
from triune.errors import ValidationError

FORAGER_MODES: dict[str, NetworkMode] = {"maes": MAES, "spbn": SPBN, "extended": EXTENDED}
"""Each forager's mode, by the forager's name."""
FORAGER_KINDS = tuple(FORAGER_MODES)
FORAGER_GOALS = ("exploring", "not_hungry", "energetic")


def forager_network(kind: str, parameters: Parameters | None = None) -> BehaviorNetwork:
    """The forager's network of ``kind`` (``maes``, ``spbn`` or ``extended``).

    ``parameters`` gives φ, γ, δ, π and θ; the kind sets the mode. A mode that ignores soft
    preconditions (Maes') gets an EAT that needs hungry; a mode whose files may give
    expectations and resources (the extended one) gets them.
    """
    if kind not in FORAGER_MODES:
        raise ValidationError(
            f"forager: kind must be one of {', '.join(FORAGER_KINDS)}, got {kind!r}"
        )
    mode = FORAGER_MODES[kind]
    p = replace(parameters or Parameters(), mode=mode)
    degrees = mode.syntax.expectations and mode.syntax.resources
    body = {"body": 1} if degrees else None

    def found(expectation: float) -> dict[str, float] | list[str]:
        return {"foundFood": expectation} if degrees else ["foundFood"]

    needs_hungry = not mode.soft_preconditions
    eat = (["foundFood", "hungry"], []) if needs_hungry else (["foundFood"], ["hungry"])
    explore_adds: dict[str, float] | list[str] = (
        {"exploring": 1.0, "foundFood": 0.15} if degrees else ["exploring", "foundFood"]
    )
    behaviors = [
        Behavior("EXPLORE", ["energetic"], [], explore_adds, [], uses=body),
        Behavior("FORAGE", ["hungry", "energetic"], [], found(0.5), ["exploring"], uses=body),
        Behavior("EAT", *eat, ["not_hungry"], ["hungry", "foundFood"], uses=body),
        Behavior("REST", ["tired"], [], ["energetic"], ["tired", "exploring"], uses=body),
    ]
    goals = Goals(
        permanent=FORAGER_GOALS,
        relevance={"exploring": "not_hungry"} if mode.syntax.goal_strengths else None,
    )
    return BehaviorNetwork(behaviors, p, goals=goals, resources=body)
