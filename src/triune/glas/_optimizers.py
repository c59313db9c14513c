"""Optimizers that search solution trees: the thesis' genetic algorithm and simulated annealing.

All optimizers share one interface (:class:`Optimizer`): given a
:class:`Problem` (events, alphabet sizes, profile, whether actions are
assigned exactly), a number of nodes N and a seeded generator, return the best
tree found. Populations are arrays (P×N parents, stimuli, actions) and are
evaluated a batch at a time by :func:`~triune.glas.evaluate`.

Every individual is valid by construction: the genes of each part are drawn
within their bounds (the parent of node k in 1..k−1, codes within their
alphabets), and one-point crossover keeps each gene at its position, where the
same bounds hold.
"""

from __future__ import annotations

import dataclasses
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from triune._checks import finite, unit_interval, whole
from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._tree import SolutionTree
from triune.glas._walk import Evaluation, Floats, Ints, Profile, check_profile, evaluate


@dataclass(frozen=True, eq=False)
class Problem:
    """What to learn: events, alphabets and the fitness profile.

    Attributes:
        events: The sequence of events.
        n_stimuli: Stimulus codes (including 0, unknown).
        n_actions: Action codes (including 0, ignore).
        profile: ``published`` or ``thesis``.
        exact_actions: Assign each node its best action instead of searching actions.
        stimulus_names: Names for the trees found (optional).
        action_names: Names for the trees found (optional).
    """

    events: Events
    n_stimuli: int
    n_actions: int
    profile: Profile = "published"
    exact_actions: bool = False
    stimulus_names: tuple[str, ...] | None = None
    action_names: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        check_profile(self.profile)
        if self.n_stimuli < 1 or self.n_actions < 1:
            raise ValidationError(
                "GLAS problem: there must be at least one stimulus and action code"
            )

    def evaluate(self, parents: Ints, stimuli: Ints, actions: Ints | None) -> Evaluation:
        """Evaluate a population (actions ignored when they are assigned exactly)."""
        return evaluate(
            parents,
            stimuli,
            None if self.exact_actions else actions,
            self.events,
            n_stimuli=self.n_stimuli,
            n_actions=self.n_actions,
            profile=self.profile,
        )

    def tree(self, parents: Ints, stimuli: Ints, actions: Ints) -> SolutionTree:
        """One individual as a :class:`SolutionTree`, with the problem's names."""
        return SolutionTree(
            parents.tolist(),
            stimuli.tolist(),
            actions.tolist(),
            stimulus_names=self.stimulus_names,
            action_names=self.action_names,
            n_stimuli=self.n_stimuli,
            n_actions=self.n_actions,
        )


@dataclass(frozen=True)
class Result:
    """The outcome of one optimization.

    Attributes:
        tree: The best tree found.
        fitness: Its fitness.
        evaluations: How many trees were evaluated.
        seconds: Wall time.
        history: The best fitness after each generation (or block of iterations).
    """

    tree: SolutionTree
    fitness: float
    evaluations: int
    seconds: float
    history: list[float] = field(default_factory=list)


def random_population(
    problem: Problem, n: int, size: int, rng: np.random.Generator
) -> tuple[Ints, Ints, Ints]:
    """``size`` random valid trees of ``n`` nodes."""
    parents = np.zeros((size, n), dtype=np.intp)
    for k in range(1, n):
        parents[:, k] = rng.integers(1, k + 1, size=size)  # node k+1's parent is in 1..k
    stimuli = rng.integers(0, problem.n_stimuli, size=(size, n))
    actions = rng.integers(0, problem.n_actions, size=(size, n))
    stimuli[:, 0] = 0
    actions[:, 0] = 0
    return parents, stimuli.astype(np.intp), actions.astype(np.intp)


def upper_bounds(problem: Problem, n: int) -> Ints:
    """Exclusive upper bound of every gene of the solution vector (parents, stimuli, actions);
    genes of the root have bound 1 (they are always 0)."""
    parent_bounds = [1] + [k for k in range(1, n)]  # node k+1 (0-based k) has parent 1 + [0, k)
    stimulus_bounds = [1] + [problem.n_stimuli] * (n - 1)
    action_bounds = [1] + [problem.n_actions] * (n - 1)
    return np.asarray(parent_bounds + stimulus_bounds + action_bounds, dtype=np.intp)


def mutable_genes(problem: Problem, n: int) -> Ints:
    """Positions in the solution vector that an optimizer may change."""
    genes = [k for k in range(1, n)] + [n + k for k in range(1, n)]
    if not problem.exact_actions:
        genes += [2 * n + k for k in range(1, n)]
    return np.asarray(genes, dtype=np.intp)


def draw_genes(positions: Ints, n: int, bounds: Ints, rng: np.random.Generator) -> Ints:
    """A random valid value for each gene position."""
    values = rng.integers(0, bounds[positions])
    return np.where(positions < n, values + 1, values)  # parents are 1-based


def swap_stimuli(genomes: Ints, rows: Ints, n: int, rng: np.random.Generator) -> None:
    """Exchange, in place, the stimuli of two random non-root nodes in each of ``rows``."""
    if n <= 2 or rows.size == 0:
        return
    first = n + rng.integers(1, n, size=rows.size)
    second = n + rng.integers(1, n, size=rows.size)
    a, b = genomes[rows, first].copy(), genomes[rows, second].copy()
    genomes[rows, first] = b
    genomes[rows, second] = a


class Optimizer(ABC):
    """Searches a tree of N nodes for a problem."""

    name: str = "optimizer"

    @abstractmethod
    def optimize(self, problem: Problem, n: int, rng: np.random.Generator) -> Result:
        """Return the best tree of ``n`` nodes found for ``problem``."""

    kind: ClassVar[str] = "optimizer"

    def describe(self) -> dict[str, object]:
        """The optimizer's settings, as JSON data: its name, its kind, then every field."""
        settings = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}  # type: ignore[arg-type]
        del settings["name"]
        return {"name": self.name, "kind": self.kind, **settings}


def _check_n(n: int) -> None:
    whole(n, "GLAS", "the number of nodes N", 1)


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
        _check_n(n)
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
        tree = _genome_tree(problem, n, genome)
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
    """``count`` children of the parents (taken in pairs, cycling): one-point crossover over the
    mutable genes, then per-gene mutation."""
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


def neighborhood(problem: Problem, n: int, genome: Ints, pairs: bool = True) -> Ints:
    """Every genome one gene change away from ``genome`` (and two, with ``pairs``), itself first."""
    genes = mutable_genes(problem, n)
    bounds = upper_bounds(problem, n)
    moves = [
        (int(j), v)
        for j in genes
        for v in range(1 if j < n else 0, (1 if j < n else 0) + int(bounds[j]))
        if v != genome[j]
    ]
    out = [genome.copy()]
    for j, v in moves:
        changed = genome.copy()
        changed[j] = v
        out.append(changed)
    if pairs:
        for a in range(len(moves)):
            j1, v1 = moves[a]
            for j2, v2 in moves[a + 1 :]:
                if j1 != j2:
                    changed = genome.copy()
                    changed[j1], changed[j2] = v1, v2
                    out.append(changed)
    return np.asarray(out)


def polish(problem: Problem, n: int, genome: Ints, value: float) -> tuple[Ints, float, int]:
    """Hill-climb from ``genome`` over its one- and two-gene neighborhood until no neighbor is
    better; return the genome, its fitness and the number of trees evaluated."""
    evaluations = 0
    while True:
        candidates = neighborhood(problem, n, genome)
        result = problem.evaluate(
            candidates[:, :n], candidates[:, n : 2 * n], candidates[:, 2 * n :]
        )
        evaluations += candidates.shape[0]
        best = int(result.fitness.argmax())
        if result.fitness[best] <= value + 1e-12:
            return genome, value, evaluations
        genome = candidates[best].copy()
        genome[2 * n :] = result.actions[best]
        value = float(result.fitness[best])


def _genome_tree(problem: Problem, n: int, genome: Ints) -> SolutionTree:
    parents, stimuli, actions = genome[:n], genome[n : 2 * n], genome[2 * n :]
    if problem.exact_actions:
        actions = problem.evaluate(parents[None, :], stimuli[None, :], None).actions[0]
    return problem.tree(parents, stimuli, actions)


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
        _check_n(n)
        start = time.perf_counter()
        parents, stimuli, actions = random_population(problem, n, self.chains, rng)
        current = problem.evaluate(parents, stimuli, actions)
        genomes = np.concatenate([parents, stimuli, current.actions], axis=1)
        energy = current.fitness.copy()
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
            for i in range(self.iterations):
                positions = genes[rng.integers(0, genes.size, size=self.chains)]
                proposal = genomes.copy()
                proposal[rows, positions] = draw_genes(positions, n, bounds, rng)
                if self.swap_rate:
                    swap = rows[rng.random(self.chains) < self.swap_rate]
                    proposal[swap] = genomes[swap]
                    swap_stimuli(proposal, swap, n, rng)
                result = problem.evaluate(
                    proposal[:, :n], proposal[:, n : 2 * n], proposal[:, 2 * n :]
                )
                proposal[:, 2 * n :] = result.actions
                evaluations += self.chains
                delta = result.fitness - energy
                accept = (delta >= 0) | (
                    rng.random(self.chains) < np.exp(np.minimum(delta, 0) / temperature)
                )
                genomes[accept] = proposal[accept]
                energy[accept] = result.fitness[accept]
                top = int(energy.argmax())
                if energy[top] > best_value:
                    best_value, best_genome = float(energy[top]), genomes[top].copy()
                temperature *= ratio
                if (i + 1) % block == 0:
                    history.append(best_value)
        if self.polish:
            best_genome, best_value, count = polish(problem, n, best_genome, best_value)
            evaluations += count
        tree = _genome_tree(problem, n, best_genome)
        return Result(tree, best_value, evaluations, time.perf_counter() - start, history)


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
