"""A network file run in a mind: its timeline a body-interface codelet, its behaviors codelets."""

from __future__ import annotations

from triune.bn._codelets import NetworkBinding
from triune.bn._scenario import Scenario
from triune.bn._simulated_world import SimulatedWorld
from triune.core import Mind


def scenario_mind(
    scenario: Scenario, seed: int = 0, *, simulate: bool = False
) -> tuple[Mind, NetworkBinding]:
    """A mind running ``scenario``: the timeline first in each cycle, then the behaviors.

    Cycle n + 1 of the mind is step n of the engine, with the same terms and selections.
    With ``simulate`` the file's world answers (:class:`SimulatedWorld`, seeded by ``seed``)
    and cycle n + 1 is step n of ``Simulation(scenario, seed)``.
    """
    mind = Mind(seed=seed)
    binding = NetworkBinding(mind, scenario)
    if simulate:
        mind.insert_codelet(SimulatedWorld(scenario, binding, seed))
    return mind, binding
