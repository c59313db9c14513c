"""The explorer networks of the thesis' Tables 4.1 and 4.2.

EXPLORE, FORAGE and EAT over the propositions hungry, exploring and foundFood
and their negations, with the permanent goals ``exploring`` and
``not_hungry``. In Table 4.1 (Maes' network) EAT needs ``hungry``; in Table 4.2
``hungry`` is only a soft precondition of EAT, so the agent can eat food it
finds before it is hungry.
"""

from __future__ import annotations

from dataclasses import replace

from triune.bn._behavior import Behavior
from triune.bn._goals import Goals
from triune.bn._mode_spbn import MAES, SPBN
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters

GOALS = ("exploring", "not_hungry")
"""The explorer's permanent goals."""

EXPLORE = Behavior("EXPLORE", ["not_hungry"], [], ["exploring", "hungry"], ["not_hungry"])
FORAGE = Behavior("FORAGE", ["hungry"], [], ["foundFood"], ["exploring"])
EAT_MAES = Behavior("EAT", ["hungry", "foundFood"], [], ["not_hungry"], ["hungry"])
EAT_SOFT = Behavior("EAT", ["foundFood"], ["hungry"], ["not_hungry"], ["hungry"])


def table_4_1(parameters: Parameters | None = None) -> BehaviorNetwork:
    """Maes' explorer (Table 4.1), run without soft preconditions."""
    p = parameters or Parameters()
    maes = replace(p, mode=MAES)
    return BehaviorNetwork([EXPLORE, FORAGE, EAT_MAES], maes, goals=Goals(permanent=GOALS))


def table_4_2(parameters: Parameters | None = None) -> BehaviorNetwork:
    """The soft-preconditions explorer (Table 4.2)."""
    p = parameters or Parameters()
    soft = replace(p, mode=SPBN)
    return BehaviorNetwork([EXPLORE, FORAGE, EAT_SOFT], soft, goals=Goals(permanent=GOALS))
