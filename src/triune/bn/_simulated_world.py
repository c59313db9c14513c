"""A network file's world in a mind: the behaviors that ran have their effects, as simulated.

``triune bn run --simulate`` closes the loop on the engine (:class:`~triune.bn.Simulation`);
:class:`SimulatedWorld` does the same in a mind that runs the file (``triune inspect FILE
--simulate``): a body-interface codelet after the selection that, for each behavior that ran,
draws its ``world`` entry's success from the seed and, ``delay`` steps later, makes its add
list true and its delete list false in the state memory. With the same seed the mind's steps
are the simulation's, to the last bit.
"""

from __future__ import annotations

from triune.bn._codelets import NetworkBinding
from triune.bn._scenario import Scenario
from triune.bn._simulation import WorldAnswers
from triune.bn._truth import effect_changes, state_set
from triune.core import Codelet, Group


class SimulatedWorld(Codelet):
    """Body interface: the effects of the behaviors that ran, as the file's world says.

    Insert it after the network's selection (:func:`~triune.bn.scenario_mind` with
    ``simulate=`` does). Its draws come from ``seed`` exactly as a
    :class:`~triune.bn.Simulation`'s do.

    Args:
        scenario: The network file's scenario (its behaviors and ``world`` entries).
        binding: The network in the mind.
        seed: Seeds the draws of success.
    """

    default_group = Group.BODY_INTERFACE

    def __init__(self, scenario: Scenario, binding: NetworkBinding, seed: int = 0) -> None:
        prefix = binding.prefix
        super().__init__(
            f"{prefix}:world", inputs=[f"{prefix}.selected"], outputs=[f"{prefix}.state"]
        )
        self._prefix = prefix
        self._mode = binding.mode
        self._behaviors = {b.name: b for b in scenario.network.behaviors}
        self._answers = WorldAnswers(scenario.effects, seed)  # as a Simulation draws them
        self._step = -1  # the engine's step of this cycle (the mind's cycle − 1)

    def proc(self) -> None:
        """Queue the effects of what ran this step, then apply those due."""
        self._step += 1
        step, prefix = self._step, self._prefix
        due = self._answers.due(step, self._mode.ran(self.read(f"{prefix}.selected")))
        if not due:
            return
        truth = dict(self._mode.truth_of(self.read(f"{prefix}.state")))
        negations = self._mode.syntax.negations
        for name in due:  # as the engine's update_state: the add list, then the delete list
            behavior = self._behaviors[name]
            made_true, made_false = effect_changes(behavior.add, behavior.delete, negations)
            truth.update(self._mode.truth_values(made_true))
            for proposition in state_set(made_false):
                truth.pop(proposition, None)
            truth = {p: v for p, v in truth.items() if v > 0.0}
        self.write(f"{prefix}.state", self._mode.state_value(truth))
