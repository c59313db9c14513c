"""The kitchen's extended networks: boiling and chopping at once, or one behavior a step.

Three behaviors for :class:`~triune.envs.KitchenWorld`: BOIL (uses the stove; each turn is
expected to finish the boiling with probability 0.25), CHOP (uses the hands; 0.2) and SERVE
(needs both done; uses the hands), and the goal ``served``. With the resources ``stove`` and
``hands`` BOIL and CHOP can run in the same step; with one ``body`` that every behavior uses,
one behavior runs a step.
"""

from __future__ import annotations

from dataclasses import replace

from triune.bn._behavior import Behavior
from triune.bn._goals import Goals
from triune.bn._mode_extended import EXTENDED
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters


def kitchen_network(concurrent: bool, parameters: Parameters | None = None) -> BehaviorNetwork:
    """The kitchen's network: with a stove and hands (``concurrent``), or with one body."""
    p = replace(parameters or Parameters(), mode=EXTENDED)
    stove, hands = ({"stove": 1}, {"hands": 1}) if concurrent else ({"body": 1}, {"body": 1})
    resources = {"stove": 1, "hands": 1} if concurrent else {"body": 1}
    behaviors = [
        Behavior("BOIL", add={"boiled": 0.25}, uses=stove),
        Behavior("CHOP", add={"chopped": 0.2}, uses=hands),
        Behavior("SERVE", ["boiled", "chopped"], add=["served"], uses=hands),
    ]
    return BehaviorNetwork(behaviors, p, goals=Goals(permanent=["served"]), resources=resources)
