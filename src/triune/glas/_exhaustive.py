"""Exhaustive search over every tree of N nodes: the oracle of optimality for small N.

Actions need no enumeration: for given parents and stimuli the best action of
each node is known exactly (see :func:`~triune.glas.evaluate`), so the search
runs over the (N−1)! parent vectors times S^(N−1) stimulus vectors, a batch of
stimulus vectors at a time.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._fast import kernel
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree
from triune.glas._walk import Floats, Ints, compile_tables, walk_tables

BATCH = 20_000
"""Trees evaluated at once."""
COMPILED_UP_TO = 8
"""The compiled walk (the extra ``fast``) evaluates trees of up to this many nodes; it sums
the nodes' best rewards one after another, which is how numpy sums seven or fewer."""


@dataclass(frozen=True)
class ExhaustiveResult:
    """The optimum over every tree of N nodes.

    Attributes:
        fitness: The best fitness.
        tree: The first tree reaching it (parent vectors in lexicographic order,
            then stimulus vectors), with its best actions.
        count: How many trees reach it.
        searched: How many trees were evaluated.
    """

    fitness: float
    tree: SolutionTree
    count: int
    searched: int


def tree_count(n: int, n_stimuli: int, start_nodes: int | None = None) -> int:
    """How many parent and stimulus vectors of N nodes there are: (N−1)! · S^(N−1).

    With ``start_nodes``, only those whose root has that many children.
    """
    return len(parent_vectors(n, start_nodes)) * math.prod([n_stimuli] * (n - 1))


def parent_vectors(n: int, start_nodes: int | None = None) -> list[tuple[int, ...]]:
    """Every parent vector of ``n`` nodes, in lexicographic order.

    With ``start_nodes``, only those whose root has that many children.
    """
    out = []
    for tail in itertools.product(*[range(1, k + 1) for k in range(1, n)]):
        if start_nodes is None or tail.count(1) == start_nodes:
            out.append((0, *tail))
    return out


def exhaustive(
    events: Events,
    n: int,
    *,
    n_stimuli: int,
    n_actions: int,
    profile: WalkProfile = PUBLISHED,
    tolerance: float = 1e-9,
    start_nodes: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> ExhaustiveResult:
    """Evaluate every tree of ``n`` nodes and return the best.

    Args:
        events: The sequence to learn from.
        n: Number of nodes (at least 1).
        n_stimuli: Stimulus codes S.
        n_actions: Action codes.
        profile: The walk's rules and fitness.
        tolerance: Fitnesses within this of the best count as reaching it.
        start_nodes: Search only the trees with this many start nodes (children of the
            root); all trees by default.
        progress: Called with the number of trees done after each batch.
    """
    if n < 1:
        raise ValidationError(f"GLAS exhaustive search: N must be at least 1, got {n}")
    structures = parent_vectors(n, start_nodes)
    if not structures:
        raise ValidationError(
            f"GLAS exhaustive search: no tree of {n} nodes has {start_nodes} start nodes"
        )
    stimulus_grid = np.asarray(
        list(itertools.product(range(n_stimuli), repeat=n - 1)), dtype=np.intp
    ).reshape(-1, n - 1)
    stimuli_all = np.concatenate(
        [np.zeros((stimulus_grid.shape[0], 1), dtype=np.intp), stimulus_grid], axis=1
    )
    best = -np.inf
    best_tree: SolutionTree | None = None
    count = 0
    searched = 0
    for parent_vector in structures:
        structure = _Structure(parent_vector)
        for start in range(0, stimuli_all.shape[0], BATCH):
            stimuli = stimuli_all[start : start + BATCH]
            fitness, actions = structure.evaluate(stimuli, events, n_stimuli, n_actions, profile)
            top = float(fitness.max())
            if top > best + tolerance:
                best = top
                count = 0
                index = int(fitness.argmax())
                best_tree = SolutionTree(
                    list(parent_vector),
                    stimuli[index].tolist(),
                    actions[index].tolist(),
                    n_stimuli=n_stimuli,
                    n_actions=n_actions,
                )
            count += int((fitness >= best - tolerance).sum())
            searched += stimuli.shape[0]
            if progress is not None:
                progress(searched)
    assert best_tree is not None
    return ExhaustiveResult(best, best_tree, count, searched)


class _Structure:
    """One parent vector, shared by a batch of stimulus vectors."""

    def __init__(self, parent_vector: tuple[int, ...]) -> None:
        self.parents = parent_vector

    def evaluate(
        self, stimuli: Ints, events: Events, n_stimuli: int, n_actions: int, profile: WalkProfile
    ) -> tuple[Floats, Ints]:
        """Each tree's fitness and best actions; rewards summed node by node, in node order."""
        count, n = stimuli.shape
        parents = np.broadcast_to(np.asarray(self.parents, dtype=np.intp), (count, n))
        fast = kernel()
        if fast is not None and n <= COMPILED_UP_TO and count and len(events):
            _, actions, reward, n_start, n_inter = fast(
                parents.copy(),
                np.ascontiguousarray(stimuli, dtype=np.intp),
                np.ascontiguousarray(events.stimuli, dtype=np.intp),
                np.ascontiguousarray(events.actions, dtype=np.intp),
                np.ascontiguousarray(events.rewards, dtype=np.float64),
                np.zeros((count, n), dtype=np.intp),
                n_stimuli,
                n_actions,
                *profile.rules(),
                True,
                True,
            )
        else:
            tables = compile_tables(parents, stimuli, n_stimuli, profile)
            nodes = walk_tables(tables, events.stimuli)
            rows = np.arange(count, dtype=np.intp)[:, None]
            key = ((rows * n + nodes) * n_actions + events.actions[None, :]).reshape(-1)
            weights = np.broadcast_to(events.rewards[None, :], nodes.shape).reshape(-1)
            sums = np.bincount(key, weights=weights, minlength=count * n * n_actions).reshape(
                count, n, n_actions
            )
            best = sums[:, 1:, :].argmax(axis=2)
            reward = sums[:, 0, 0] + sums[:, 1:, :].max(axis=2).sum(axis=1)
            actions = np.concatenate([np.zeros((count, 1), dtype=np.intp), best], axis=1)
            n_start = tables.start.sum(axis=1)
            n_inter = np.take_along_axis(tables.intermediate, nodes, axis=1).sum(axis=1)
        value = profile.score(reward, n, n_start, n_inter, len(events))
        return np.asarray(value, dtype=np.float64), actions
