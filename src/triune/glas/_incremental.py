"""Learning on-line: improve the previous tree on the events so far, N included.

The first learning iteration runs the full search (a sweep over N with the
default method). Each later one starts from the previous best tree and
considers it as it is, grown by one node and shrunk by one node, each
hill-climbed over its neighborhood; the best of the three (the smaller N on
ties) is the new tree. Growing tries every new leaf (any parent, any stimulus)
and every new node inserted above an existing one; shrinking tries removing
each node (its children go to its parent). Insertion is what lets a tree that
learned "X under 1 pays R" turn it into "X after A under 1": the new node must
come *before* its children in the numbering, which a leaf cannot.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from triune.glas._events import Events
from triune.glas._learn import learn
from triune.glas._optimizers import Problem, neighborhood
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree
from triune.glas._walk import Floats, Ints

CHUNK = 1500
"""Trees evaluated per batch (memory grows with trees × events)."""
PAIR_LIMIT = 8
"""Hill-climbing also tries two-gene changes for trees of up to this many nodes."""


def insert_above(
    parents: Sequence[int], stimuli: Sequence[int], node: int, stimulus: int
) -> tuple[list[int], list[int]]:
    """Insert a node holding ``stimulus`` between 1-based ``node`` and its parent.

    The new node takes the number ``node``; the nodes from ``node`` on move one up.
    """
    out_parents: list[int] = []
    out_stimuli: list[int] = []
    for k in range(1, len(parents) + 1):
        if k == node:
            out_parents += [parents[k - 1], node]
            out_stimuli += [stimulus, stimuli[k - 1]]
        else:
            p = parents[k - 1]
            out_parents.append(p + 1 if p >= node else p)
            out_stimuli.append(stimuli[k - 1])
    return out_parents, out_stimuli


def splice(
    parents: Sequence[int], stimuli: Sequence[int], node: int
) -> tuple[list[int], list[int]]:
    """Remove 1-based ``node`` (not the root); its children go to its parent."""
    above = parents[node - 1]
    out_parents: list[int] = []
    out_stimuli: list[int] = []
    for k in range(1, len(parents) + 1):
        if k == node:
            continue
        p = parents[k - 1]
        if p == node:
            p = above
        out_parents.append(p - 1 if p > node else p)
        out_stimuli.append(stimuli[k - 1])
    return out_parents, out_stimuli


def _genome(tree: SolutionTree) -> Ints:
    return np.asarray([*tree.parents, *tree.stimuli, *tree.actions], dtype=np.intp)


def evaluate_genomes(problem: Problem, genomes: Ints, n: int) -> tuple[Floats, Ints]:
    """Fitness and (exact) actions of many genomes of ``n`` nodes, a chunk at a time."""
    fitness, actions = [], []
    for start in range(0, genomes.shape[0], CHUNK):
        part = genomes[start : start + CHUNK]
        result = problem.evaluate(part[:, :n], part[:, n : 2 * n], part[:, 2 * n :])
        fitness.append(result.fitness)
        actions.append(result.actions)
    return np.concatenate(fitness), np.concatenate(actions)


def _best(problem: Problem, genomes: list[list[int]], n: int) -> tuple[Ints, float]:
    array = np.asarray(genomes, dtype=np.intp)
    fitness, actions = evaluate_genomes(problem, array, n)
    i = int(fitness.argmax())
    best = array[i].copy()
    best[2 * n :] = actions[i]
    return best, float(fitness[i])


def hill_climb(problem: Problem, n: int, genome: Ints, value: float) -> tuple[Ints, float]:
    """Move to the best neighbor while one is better.

    One-gene changes, stimulus swaps, and two-gene changes for small trees.
    """
    while True:
        candidates = [neighborhood(problem, n, genome, pairs=n <= PAIR_LIMIT)]
        swaps = []
        for a, b in itertools.combinations(range(1, n), 2):
            swapped = genome.copy()
            swapped[n + a], swapped[n + b] = genome[n + b], genome[n + a]
            swaps.append(swapped)
        if swaps:
            candidates.append(np.asarray(swaps))
        pool = np.concatenate(candidates)
        fitness, actions = evaluate_genomes(problem, pool, n)
        i = int(fitness.argmax())
        if fitness[i] <= value + 1e-12:
            return genome, value
        genome = pool[i].copy()
        genome[2 * n :] = actions[i]
        value = float(fitness[i])


def grown(problem: Problem, tree: SolutionTree) -> tuple[Ints, float, int]:
    """The best tree with one more node: a new leaf anywhere, or a node inserted above one."""
    n = tree.n + 1
    zeros = [0] * n
    genomes = [
        [*tree.parents, p, *tree.stimuli, s, *zeros]
        for p in range(1, n)
        for s in range(problem.n_stimuli)
    ]
    for node in range(2, tree.n + 1):
        for s in range(problem.n_stimuli):
            parents, stimuli = insert_above(tree.parents, tree.stimuli, node, s)
            genomes.append([*parents, *stimuli, *zeros])
    best, value = _best(problem, genomes, n)
    return best, value, n


def shrunk(problem: Problem, tree: SolutionTree) -> tuple[Ints, float, int] | None:
    """The best tree with one node fewer (``None`` for trees of two nodes or fewer)."""
    n = tree.n - 1
    if n < 2:
        return None
    zeros = [0] * n
    genomes = []
    for node in range(2, tree.n + 1):
        parents, stimuli = splice(tree.parents, tree.stimuli, node)
        genomes.append([*parents, *stimuli, *zeros])
    best, value = _best(problem, genomes, n)
    return best, value, n


@dataclass(frozen=True)
class LearningStep:
    """What one learning iteration produced.

    Attributes:
        tree: The new best tree.
        fitness: Its fitness on the events so far.
        normalized_fitness: F_i = f_i / S_i (Expressions 6.1 and 6.2).
    """

    tree: SolutionTree
    fitness: float
    normalized_fitness: float


@dataclass(frozen=True)
class IncrementalLearner:
    """Learns a tree from the events so far, starting from the previous one.

    Attributes:
        n_stimuli: Stimulus codes.
        n_actions: Action codes.
        profile: The walk's rules and fitness (:class:`~triune.glas.WalkProfile`).
        first_nodes: The N swept by the first iteration.
        stimulus_names: Names given to the trees.
        action_names: Names given to the trees.
    """

    n_stimuli: int
    n_actions: int
    profile: WalkProfile = PUBLISHED
    first_nodes: tuple[int, ...] = tuple(range(2, 10))
    stimulus_names: tuple[str, ...] | None = None
    action_names: tuple[str, ...] | None = None

    def learn(self, events: Events, previous: SolutionTree | None, seed: int) -> LearningStep:
        """One learning iteration on ``events``, from ``previous`` (``None`` the first time)."""
        problem = Problem(
            events,
            self.n_stimuli,
            self.n_actions,
            self.profile,
            True,
            self.stimulus_names,
            self.action_names,
        )
        scale = events.absolute_reward() or 1.0
        if previous is None:
            result = learn(
                events,
                self.first_nodes,
                profile=self.profile,
                seed=seed,
                n_stimuli=self.n_stimuli,
                n_actions=self.n_actions,
                stimulus_names=self.stimulus_names,
                action_names=self.action_names,
            )
            best = result.best
            return LearningStep(best.tree, best.fitness, best.fitness / scale)
        n = previous.n
        base, base_value = _best(problem, [list(_genome(previous))], n)
        starts: list[tuple[Ints, float, int]] = [(base, base_value, n), grown(problem, previous)]
        smaller = shrunk(problem, previous)
        if smaller is not None:
            starts.append(smaller)
        candidates = []
        for genome, value, size in starts:
            climbed, climbed_value = hill_climb(problem, size, genome, value)
            candidates.append((climbed_value, -size, climbed, size))
        value, _, genome, size = max(candidates, key=lambda c: (c[0], c[1]))
        tree = problem.tree(genome[:size], genome[size : 2 * size], genome[2 * size :])
        return LearningStep(tree, value, value / scale)
