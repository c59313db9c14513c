"""Closing the loop in a file: the world applies each selected behavior's effects.

Without it a network file's world changes only by its timeline, so a network that selects a
behavior goes on selecting it. A :class:`Simulation` steps the scenario and then, as the
file's ``world`` entries say, makes the selected behavior's add list true and its delete list
false: with the entry's ``success`` probability (drawn from the seed), ``delay`` steps later.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass

from triune._checks import whole
from triune._seeding import derive_rng
from triune.bn._scenario import Effect, Scenario
from triune.bn._step_result import StepResult
from triune.bn._truth import effect_changes


@dataclass(frozen=True)
class SimulatedStep:
    """One step of a simulation.

    Attributes:
        result: The network's step (it saw the state after the timeline's events).
        state_after: The world state once the effects due at this step have happened (in
            an extended network: the propositions above 0; ``truth_after`` has their values).
        effects: The behaviors whose effects happened at this step, in the order selected.
    """

    result: StepResult
    state_after: frozenset[str]
    effects: tuple[str, ...]
    truth_after: Mapping[str, float] | None = None


class WorldAnswers:
    """Which behaviors' effects happen when: a file's ``world`` entries, drawn from a seed.

    A behavior that ran succeeds with its entry's ``success`` probability (one draw, only for
    a success below 1) and its effects are due ``delay`` steps after the step it ran in.

    Args:
        effects: Each behavior's ``world`` entry (a behavior without one always succeeds).
        seed: Seeds the draws.
    """

    def __init__(self, effects: Mapping[str, Effect], seed: int = 0) -> None:
        self._effects = dict(effects)
        self._rng = derive_rng(whole(seed, "simulation", "seed"), "bn", "simulate")
        self._pending: list[tuple[int, str]] = []  # (the step it happens at, the behavior)

    def due(self, step: int, ran: Iterable[str]) -> list[str]:
        """Take the behaviors that ran at ``step``; return those whose effects happen now."""
        for name in ran:
            effect = self._effects.get(name, Effect())
            if effect.success >= 1.0 or self._rng.random() < effect.success:
                self._pending.append((step + effect.delay, name))
        due = [name for at, name in self._pending if at <= step]
        if due:
            self._pending = [(at, name) for at, name in self._pending if at > step]
        return due


class Simulation:
    """A scenario whose world answers the network.

    Each step: the timeline's events, then the network's step, then the effects due.

    A selected behavior's effects happen with its ``world`` entry's ``success`` probability
    (a draw from the seed's generator, only for a success below 1) and ``delay`` steps after
    the step that selected it (0: at the end of that very step). Effects due at the same step
    happen in the order the behaviors were selected. In an extended network every behavior
    that ran has its effects so (each drawn on its own); an add makes its proposition's
    truth value 1, a delete 0 (in a mode with negations, ``"not p"`` the other way).

    Args:
        scenario: The scenario (its network is stepped and its state changed).
        seed: Seeds the draws of success.
    """

    def __init__(self, scenario: Scenario, seed: int = 0) -> None:
        self.scenario = scenario
        self._answers = WorldAnswers(scenario.effects, seed)

    def step(self) -> SimulatedStep:
        """Run one step and apply the effects due."""
        network = self.scenario.network
        result = self.scenario.step()
        due = self._answers.due(result.step, result.ran)  # extended: all that ran
        if due:
            by_name = {b.name: b for b in network.behaviors}
            negations = network.mode.syntax.negations
            for name in due:
                behavior = by_name[name]
                made_true, made_false = effect_changes(behavior.add, behavior.delete, negations)
                network.update_state(set=made_true, unset=made_false)
        truth = network.mode.step_truth(network.truth)
        return SimulatedStep(result, network.state, tuple(due), truth)

    def run(self, steps: int) -> Iterator[SimulatedStep]:
        """Run ``steps`` steps, yielding each."""
        for _ in range(whole(steps, "simulation", "steps")):
            yield self.step()
