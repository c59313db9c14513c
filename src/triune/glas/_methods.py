"""The learning methods ``triune glas learn --optimizer`` offers, by name."""

from __future__ import annotations

from dataclasses import dataclass

from triune.errors import ValidationError
from triune.glas._annealing import SimulatedAnnealing
from triune.glas._genetic import GeneticAlgorithm
from triune.glas._optimizers import (
    Optimizer,
)


@dataclass(frozen=True)
class Method:
    """A named way to learn: an optimizer and whether actions are assigned exactly.

    Attributes:
        name: How it is called (``--optimizer NAME``).
        summary: One line about it.
        optimizer: The optimizer, ready to run.
        exact_actions: Assign each node its best action (computed exactly) instead of
            searching actions.
    """

    name: str
    summary: str
    optimizer: Optimizer
    exact_actions: bool


def _methods() -> dict[str, Method]:
    methods = [
        Method(
            "default",
            "the fastest reliable configuration found (see benchmarks/README.md): 256 annealing "
            "chains of 300 moves with stimulus swaps, exact actions, then a two-gene polish",
            SimulatedAnnealing(
                iterations=300,
                chains=256,
                start_temperature=2.0,
                end_temperature=0.05,
                swap_rate=0.3,
                polish=True,
                name="default",
            ),
            True,
        ),
        Method(
            "ga",
            "a genetic algorithm with exact actions: 200 individuals, 200 children a generation "
            "for 300 generations, mutation 0.2 per gene, stimulus swaps, then a two-gene polish",
            GeneticAlgorithm(
                population=200,
                parents=200,
                offspring=200,
                generations=300,
                mutation_rate=0.2,
                swap_rate=0.3,
                polish=True,
                name="ga",
            ),
            True,
        ),
        Method(
            "ga-thesis",
            "the genetic algorithm exactly as the thesis ran it (section 5.4), actions searched",
            GeneticAlgorithm(name="ga-thesis"),
            False,
        ),
        Method(
            "sa",
            "simulated annealing as CST runs it: one chain, one gene per move, actions searched "
            "(10^4 moves; CST makes 10^6)",
            SimulatedAnnealing(iterations=10_000, chains=1, name="sa"),
            False,
        ),
    ]
    return {m.name: m for m in methods}


METHODS = _methods()
"""The named learning methods, by name."""


def method(name: str) -> Method:
    """The learning method called ``name``.

    Raises:
        ValidationError: no such method; the message lists them.
    """
    try:
        return METHODS[name]
    except KeyError:
        raise ValidationError(
            f"GLAS: unknown optimizer {name!r}; optimizers: {', '.join(METHODS)}"
        ) from None
