"""The thesis' genetic algorithm (Algorithm 3, as run with Opt4J)."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from triune._checks import unit_interval, whole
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
class GeneticAlgorithm(Optimizer):
    """The thesis' genetic algorithm (Algorithm 3, as run with Opt4J).

    Each generation picks ``mu`` parents by binary tournament, makes
    ``offspring`` children by one-point crossover (probability
    ``crossover_rate``, else copies) and mutation (each gene with probability
    ``mutation_rate``, default 1 / number of genes, redrawn within its
    bounds; and, with probability ``swap_rate``, an exchange of two nodes'
    stimuli), and keeps the best ``population`` of parents and children
    (elitist truncation; among equal fitness the older individual stays).

    Attributes:
        population: α.
        parents: μ.
        offspring: λ.
        generations: n_g.
        crossover_rate: Probability of crossing a pair of parents.
        mutation_rate: Per-gene mutation probability; ``None`` is 1 / (number of genes).
        swap_rate: Probability that a child also has two nodes' stimuli exchanged.
        restarts: Independent runs; the best is kept (the budget is per run).
        polish: Hill-climb the best tree over its one- and two-gene neighborhood at the end.
        name: How the optimizer is called.
    """

    population: int = 100
    parents: int = 2
    offspring: int = 2
    generations: int = 1000
    crossover_rate: float = 0.95
    mutation_rate: float | None = None
    swap_rate: float = 0.0
    restarts: int = 1
    polish: bool = False
    name: str = "ga"

    kind: ClassVar[str] = "genetic algorithm"

    def __post_init__(self) -> None:
        owner = "genetic algorithm"
        for attr in ("population", "parents", "offspring", "restarts"):
            whole(getattr(self, attr), owner, attr, 1)
        whole(self.generations, owner, "generations")
        for attr in ("crossover_rate", "swap_rate"):
            unit_interval(getattr(self, attr), owner, attr)
        if self.mutation_rate is not None:
            unit_interval(self.mutation_rate, owner, "mutation_rate")

    def optimize(self, problem: Problem, n: int, rng: np.random.Generator) -> Result:
        """Run the GA ``restarts`` times and return the best tree."""
        check_n(n)
        start = time.perf_counter()
        best: tuple[float, Ints] | None = None
        evaluations = 0
        history: list[float] = []
        for _ in range(self.restarts):
            value, genome, count, run_history = self._run(problem, n, rng)
            evaluations += count
            history = run_history if best is None or value > best[0] else history
            if best is None or value > best[0]:
                best = (value, genome)
        assert best is not None
        value, genome = best
        if self.polish:
            genome, value, count = polish(problem, n, genome, value)
            evaluations += count
        tree = genome_tree(problem, n, genome)
        return Result(tree, value, evaluations, time.perf_counter() - start, history)

    def _run(
        self, problem: Problem, n: int, rng: np.random.Generator
    ) -> tuple[float, Ints, int, list[float]]:
        parents, stimuli, actions = random_population(problem, n, self.population, rng)
        result = problem.evaluate(parents, stimuli, actions)
        genomes = np.concatenate([parents, stimuli, result.actions], axis=1)
        fitness = result.fitness
        evaluations = self.population
        bounds = upper_bounds(problem, n)
        genes = mutable_genes(problem, n)
        rate = self.mutation_rate if self.mutation_rate is not None else 1.0 / max(1, genes.size)
        history = []
        for _ in range(self.generations):
            chosen = _tournament(fitness, self.parents, rng)
            children = _breed(
                genomes[chosen], self.offspring, self.crossover_rate, genes, rate, n, bounds, rng
            )
            if self.swap_rate:
                swap_stimuli(
                    children, np.nonzero(rng.random(len(children)) < self.swap_rate)[0], n, rng
                )
            evaluated = problem.evaluate(
                children[:, :n], children[:, n : 2 * n], children[:, 2 * n :]
            )
            children[:, 2 * n :] = evaluated.actions
            evaluations += children.shape[0]
            genomes = np.concatenate([genomes, children])
            fitness = np.concatenate([fitness, evaluated.fitness])
            keep = np.argsort(-fitness, kind="stable")[: self.population]
            genomes, fitness = genomes[keep], fitness[keep]
            history.append(float(fitness[0]))
        return float(fitness[0]), genomes[0], evaluations, history


def _tournament(fitness: Floats, count: int, rng: np.random.Generator) -> Ints:
    a = rng.integers(0, fitness.size, size=count)
    b = rng.integers(0, fitness.size, size=count)
    return np.where(fitness[a] >= fitness[b], a, b)


def _breed(
    parents: Ints,
    count: int,
    crossover_rate: float,
    genes: Ints,
    rate: float,
    n: int,
    bounds: Ints,
    rng: np.random.Generator,
) -> Ints:
    """``count`` children of the parents (taken in pairs, cycling).

    One-point crossover over the mutable genes, then per-gene mutation.
    """
    children = []
    pairs = max(1, (count + 1) // 2)
    for i in range(pairs):
        mother = parents[(2 * i) % len(parents)].copy()
        father = parents[(2 * i + 1) % len(parents)].copy()
        if genes.size > 1 and rng.random() < crossover_rate:
            cut = int(rng.integers(1, genes.size))
            tail = genes[cut:]
            mother[tail], father[tail] = father[tail].copy(), mother[tail].copy()
        children.extend([mother, father])
    out = np.asarray(children[:count])
    flips = rng.random((out.shape[0], genes.size)) < rate
    rows, cols = np.nonzero(flips)
    if rows.size:
        positions = genes[cols]
        out[rows, positions] = draw_genes(positions, n, bounds, rng)
    return out
