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
from abc import ABC, abstractmethod
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from triune._checks import whole
from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree
from triune.glas._walk import (
    Evaluation,
    Ints,
    check_codes,
    evaluate_codes_checked,
)


@dataclass(frozen=True, eq=False)
class Problem:
    """What to learn: events, alphabets and the fitness profile.

    Attributes:
        events: The sequence of events.
        n_stimuli: Stimulus codes (including 0, unknown).
        n_actions: Action codes (including 0, ignore).
        profile: The walk's rules and fitness (:class:`~triune.glas.WalkProfile`).
        exact_actions: Assign each node its best action instead of searching actions.
        stimulus_names: Names for the trees found (optional).
        action_names: Names for the trees found (optional).
    """

    events: Events
    n_stimuli: int
    n_actions: int
    profile: WalkProfile = PUBLISHED
    exact_actions: bool = False
    stimulus_names: tuple[str, ...] | None = None
    action_names: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.profile, WalkProfile):
            raise ValidationError(
                f"GLAS problem: profile must be a WalkProfile (walk_profile(name) gives a "
                f"shipped one), got {self.profile!r}"
            )
        if self.n_stimuli < 1 or self.n_actions < 1:
            raise ValidationError(
                "GLAS problem: there must be at least one stimulus and action code"
            )
        check_codes(self.events, self.n_stimuli, self.n_actions)

    def evaluate(self, parents: Ints, stimuli: Ints, actions: Ints | None) -> Evaluation:
        """Evaluate a population (actions ignored when they are assigned exactly)."""
        return evaluate_codes_checked(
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
    """Exclusive upper bound of every gene of the solution vector.

    The vector holds parents, stimuli and actions; genes of the root have bound 1 (they are
    always 0).
    """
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


def check_n(n: int) -> None:
    whole(n, "GLAS", "the number of nodes N", 1)


POLISH_BATCH = 20_000
"""Trees of a polish's neighborhood evaluated at once (its memory is bounded by this)."""
MAX_NEIGHBORHOOD = 5_000_000
"""The most trees a two-gene polish may evaluate in one round; learning refuses, before any
work, an N and a number of stimulus codes whose neighborhood is larger (see
:func:`neighborhood_size`)."""


def _moves(problem: Problem, n: int, genome: Ints | None) -> list[tuple[int, int]]:
    """Every single-gene change: (position, value); every value but the gene's own."""
    genes = mutable_genes(problem, n)
    bounds = upper_bounds(problem, n)
    return [
        (int(j), v)
        for j in genes
        for v in range(1 if j < n else 0, (1 if j < n else 0) + int(bounds[j]))
        if genome is None or v != genome[j]
    ]


def neighborhood_size(problem: Problem, n: int, pairs: bool = True) -> int:
    """How many trees :func:`neighborhood` holds for any genome of ``n`` nodes (itself too)."""
    bounds = upper_bounds(problem, n)
    per_gene = [int(bounds[j]) - 1 for j in mutable_genes(problem, n)]
    single = sum(per_gene)
    if not pairs:
        return 1 + single
    return 1 + single + (single * single - sum(m * m for m in per_gene)) // 2


def neighborhood(problem: Problem, n: int, genome: Ints, pairs: bool = True) -> Ints:
    """Every genome one gene change away from ``genome`` (and two, with ``pairs``), itself first."""
    return np.concatenate(list(neighborhoods(problem, n, genome, pairs)))


def neighborhoods(
    problem: Problem, n: int, genome: Ints, pairs: bool = True, batch: int = POLISH_BATCH
) -> Iterator[Ints]:
    """:func:`neighborhood` in order, at most ``batch`` genomes at a time.

    The order: ``genome`` itself; each single-gene change, by position then value; then each
    pair of changes at two different positions, the first change's order then the second's.
    Each batch is built at once from the moves' positions and values.
    """
    moves = _moves(problem, n, genome)
    positions = np.asarray([j for j, _ in moves], dtype=np.intp)
    values = np.asarray([v for _, v in moves], dtype=genome.dtype)
    m = len(moves)
    if pairs:
        first, second = np.triu_indices(m, k=1)
        apart = positions[first] != positions[second]
        first, second = first[apart], second[apart]
    else:
        first = second = np.zeros(0, dtype=np.intp)
    total = 1 + m + first.size
    for start in range(0, total, batch):
        rows = np.arange(start, min(total, start + batch))
        out = np.tile(genome, (rows.size, 1))
        single = (rows >= 1) & (rows <= m)
        move = rows[single] - 1
        out[single, positions[move]] = values[move]
        pair = rows > m
        k = rows[pair] - m - 1
        out[pair, positions[first[k]]] = values[first[k]]
        out[pair, positions[second[k]]] = values[second[k]]
        yield out


def polish(problem: Problem, n: int, genome: Ints, value: float) -> tuple[Ints, float, int]:
    """Hill-climb from ``genome`` until no neighbor is better.

    The neighborhood is every one- and two-gene change, evaluated :data:`POLISH_BATCH` trees
    at a time. Returns the genome, its fitness and the number of trees evaluated.
    """
    evaluations = 0
    while True:
        best_fitness, best_genome = -np.inf, genome
        for candidates in neighborhoods(problem, n, genome):
            result = problem.evaluate(
                candidates[:, :n], candidates[:, n : 2 * n], candidates[:, 2 * n :]
            )
            evaluations += candidates.shape[0]
            best = int(result.fitness.argmax())
            if result.fitness[best] > best_fitness:  # the first of the best, as one argmax
                best_fitness = float(result.fitness[best])
                best_genome = candidates[best].copy()
                best_genome[2 * n :] = result.actions[best]
        if best_fitness <= value + 1e-12:
            return genome, value, evaluations
        genome, value = best_genome, best_fitness


def genome_tree(problem: Problem, n: int, genome: Ints) -> SolutionTree:
    parents, stimuli, actions = genome[:n], genome[n : 2 * n], genome[2 * n :]
    if problem.exact_actions:
        actions = problem.evaluate(parents[None, :], stimuli[None, :], None).actions[0]
    return problem.tree(parents, stimuli, actions)
