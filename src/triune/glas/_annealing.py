"""Simulated annealing, as CST's GLAS learner does it."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from triune._checks import finite, unit_interval, whole
from triune.errors import ValidationError
from triune.glas._fast import Kernel, annealing_steps
from triune.glas._memo import EvaluationMemo
from triune.glas._optimizers import (
    Optimizer,
    Problem,
    Result,
    check_n,
    draw_genes,
    genome_tree,
    mutable_genes,
    polish,
    random_population,
    swap_stimuli,
    upper_bounds,
)
from triune.glas._walk import Floats, Ints


@dataclass(frozen=True)
class SimulatedAnnealing(Optimizer):
    """Simulated annealing, as CST's GLAS learner does it: one random gene changed per move.

    ``chains`` independent chains run side by side (their moves evaluated as one
    batch); each move redraws one mutable gene within its bounds (or, with
    probability ``swap_rate``, exchanges the stimuli of two nodes) and is
    accepted if it is not worse, or with probability exp(Δ / T). T falls
    geometrically from ``start_temperature`` to ``end_temperature`` over
    ``iterations``. The best tree any chain visited is returned, hill-climbed
    over its two-gene neighborhood first when ``polish`` is set.

    Attributes:
        iterations: Moves per chain (CST: 10^6 with one chain).
        chains: Chains run at once.
        start_temperature: T at the first move.
        end_temperature: T at the last move.
        swap_rate: Share of moves that exchange two nodes' stimuli.
        polish: Hill-climb the best tree over its one- and two-gene neighborhood at the end.
        name: How the optimizer is called.
    """

    iterations: int = 10_000
    chains: int = 1
    start_temperature: float = 10.0
    end_temperature: float = 0.01
    swap_rate: float = 0.0
    polish: bool = False
    name: str = "sa"

    kind: ClassVar[str] = "simulated annealing"

    def __post_init__(self) -> None:
        owner = "simulated annealing"
        whole(self.iterations, owner, "iterations")
        whole(self.chains, owner, "chains", 1)
        unit_interval(self.swap_rate, owner, "swap_rate")
        start = finite(self.start_temperature, owner, "start_temperature", 0.0, above=True)
        end = finite(self.end_temperature, owner, "end_temperature", 0.0, above=True)
        if end > start:
            raise ValidationError(
                "simulated annealing: temperatures must satisfy 0 < end <= start, got "
                f"{self.start_temperature} and {self.end_temperature}"
            )

    def optimize(self, problem: Problem, n: int, rng: np.random.Generator) -> Result:
        """Anneal ``chains`` chains and return the best tree visited."""
        check_n(n)
        start = time.perf_counter()
        parents, stimuli, actions = random_population(problem, n, self.chains, rng)
        memo = EvaluationMemo(problem, n)
        energy, actions = memo.evaluate(parents, stimuli, actions)
        genomes = np.concatenate([parents, stimuli, actions], axis=1)
        best_index = int(energy.argmax())
        best_value, best_genome = float(energy[best_index]), genomes[best_index].copy()
        genes = mutable_genes(problem, n)
        bounds = upper_bounds(problem, n)
        evaluations = self.chains
        history = []
        if genes.size and self.iterations:
            ratio = (self.end_temperature / self.start_temperature) ** (
                1.0 / max(1, self.iterations - 1)
            )
            temperature = self.start_temperature
            rows = np.arange(self.chains)
            block = max(1, self.iterations // 100)
            chains = _Chains(genomes, energy, n, genes, bounds, rows)
            compiled = annealing_steps()
            for i in range(self.iterations):
                if compiled is None:
                    top = self._step(chains, rng, memo, temperature)
                else:
                    top = self._compiled_step(compiled, chains, rng, memo, temperature)
                evaluations += self.chains
                if energy[top] > best_value:
                    best_value, best_genome = float(energy[top]), genomes[top].copy()
                temperature *= ratio
                if (i + 1) % block == 0:
                    history.append(best_value)
        if self.polish:
            best_genome, best_value, count = polish(problem, n, best_genome, best_value)
            evaluations += count
        tree = genome_tree(problem, n, best_genome)
        return Result(tree, best_value, evaluations, time.perf_counter() - start, history)

    def _step(
        self, chains: _Chains, rng: np.random.Generator, memo: EvaluationMemo, temperature: float
    ) -> int:
        """One move of every chain, in numpy (updating the chains in place); the best chain."""
        n, genomes, energy, rows = chains.n, chains.genomes, chains.energy, chains.rows
        positions = chains.genes[rng.integers(0, chains.genes.size, size=self.chains)]
        proposal = genomes.copy()
        proposal[rows, positions] = draw_genes(positions, n, chains.bounds, rng)
        if self.swap_rate:
            swap = rows[rng.random(self.chains) < self.swap_rate]
            proposal[swap] = genomes[swap]
            swap_stimuli(proposal, swap, n, rng)
        fitness, proposal[:, 2 * n :] = memo.evaluate(
            proposal[:, :n], proposal[:, n : 2 * n], proposal[:, 2 * n :]
        )
        delta = fitness - energy
        accept = (delta >= 0) | (
            rng.random(self.chains) < np.exp(np.minimum(delta, 0) / temperature)
        )
        genomes[accept] = proposal[accept]
        energy[accept] = fitness[accept]
        return int(energy.argmax())

    def _compiled_step(
        self,
        compiled: tuple[Kernel, ...],
        chains: _Chains,
        rng: np.random.Generator,
        memo: EvaluationMemo,
        temperature: float,
    ) -> int:
        """:meth:`_step` with the moves compiled: the same draws, in the same order."""
        propose, accept = compiled
        n, genomes, energy = chains.n, chains.genomes, chains.energy
        positions = chains.genes[rng.integers(0, chains.genes.size, size=self.chains)]
        values = rng.integers(0, chains.bounds[positions])
        swap = first = second = _NONE
        if self.swap_rate:
            swap = chains.rows[rng.random(self.chains) < self.swap_rate]
            if n > 2 and swap.size:  # as swap_stimuli draws
                first = n + rng.integers(1, n, size=swap.size)
                second = n + rng.integers(1, n, size=swap.size)
        proposal = propose(genomes, positions, values, n, swap, first, second)
        fitness, proposal[:, 2 * n :] = memo.evaluate(
            proposal[:, :n], proposal[:, n : 2 * n], proposal[:, 2 * n :]
        )
        chance = np.exp(np.minimum(fitness - energy, 0) / temperature)
        drawn = rng.random(self.chains)  # no draw comes between: evaluating draws nothing
        return int(accept(genomes, energy, proposal, fitness, drawn, chance))


_NONE = np.zeros(0, dtype=np.intp)


@dataclass(frozen=True, eq=False)
class _Chains:
    """The chains of one annealing (genomes and energies, changed in place) and their genes."""

    genomes: Ints
    energy: Floats
    n: int
    genes: Ints
    bounds: Ints
    rows: Ints
