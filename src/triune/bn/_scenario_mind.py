"""A network file run in a mind: its timeline a body-interface codelet, its behaviors codelets."""

from __future__ import annotations

from triune.bn._codelets import NetworkBinding
from triune.bn._scenario import Scenario
from triune.core import Mind


def scenario_mind(scenario: Scenario, seed: int = 0) -> tuple[Mind, NetworkBinding]:
    """A mind running ``scenario``: the timeline first in each cycle, then the behaviors.

    Cycle n + 1 of the mind is step n of the engine, with the same terms and selections.
    """
    mind = Mind(seed=seed)
    return mind, NetworkBinding(mind, scenario)
