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
from triune.glas._tree import END, INTERMEDIATE, START, SolutionTree
from triune.glas._walk import Floats, Ints, Profile, check_profile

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
    profile: Profile = "published",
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
        profile: One of :data:`~triune.glas.PROFILES`.
        tolerance: Fitnesses within this of the best count as reaching it.
        start_nodes: Search only the trees with this many start nodes (children of the
            root); all trees by default.
        progress: Called with the number of trees done after each batch.
    """
    check_profile(profile)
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
    """One parent vector, shared by a batch of stimulus vectors.

    The walk's tables are built node by node over the batch instead of for each tree (the same
    tables as :func:`~triune.glas.compile_tables`, cheaper when the parents are fixed).
    """

    def __init__(self, parent_vector: tuple[int, ...]) -> None:
        tree = SolutionTree(parent_vector, [0] * len(parent_vector), [0] * len(parent_vector))
        self.parents = parent_vector
        self.n = tree.n
        self.kinds = tree.kinds()
        self.starts = [k for k in range(self.n) if self.kinds[k] == START]
        self.children = [[c - 1 for c in tree.children(k + 1)] for k in range(self.n)]
        self.start_of = [tree.start_of(k + 1) - 1 for k in range(self.n)]
        self.n_start = len(self.starts)
        self.intermediate = np.asarray([k == INTERMEDIATE for k in self.kinds])

    def evaluate(
        self, stimuli: Ints, events: Events, n_stimuli: int, n_actions: int, profile: Profile
    ) -> tuple[Floats, Ints]:
        count, n = stimuli.shape
        fast = kernel()
        if fast is not None and n <= COMPILED_UP_TO and count and len(events):
            _, actions, reward, _, n_inter = fast(
                np.broadcast_to(np.asarray(self.parents, dtype=np.intp), (count, n)).copy(),
                np.ascontiguousarray(stimuli, dtype=np.intp),
                np.ascontiguousarray(events.stimuli, dtype=np.intp),
                np.ascontiguousarray(events.actions, dtype=np.intp),
                np.ascontiguousarray(events.rewards, dtype=np.float64),
                np.zeros((count, n), dtype=np.intp),
                n_stimuli,
                n_actions,
                profile != "thesis",
                profile == "resetting",
                True,
                True,
            )
            return self._fitness(reward, n_inter, n, len(events), profile), actions
        holds = stimuli[:, :, None] == np.arange(n_stimuli)[None, None, :]
        none = np.full((count, n_stimuli), -1, dtype=np.int8)
        first_start = none.copy()
        for k in reversed(self.starts):
            first_start = np.where(holds[:, k, :], np.int8(k), first_start)
        has_start = first_start >= 0
        first_child = []
        for c in range(n):
            fc = none
            for k in reversed(self.children[c]):
                fc = np.where(holds[:, k, :], np.int8(k), fc)
            first_child.append(fc)
        held = holds.any(axis=1)
        nxt = np.empty((count, n, n_stimuli), dtype=np.int8)
        answer = np.empty_like(nxt)

        def from_start(c: int) -> Ints:
            """Where node c's start node moves on s: to its first child holding s, if any."""
            st = self.start_of[c]
            return np.where((first_child[st] >= 0) & ~holds[:, st, :], first_child[st], np.int8(st))

        for c in range(n):
            here = np.int8(c)
            kind = self.kinds[c]
            if profile != "thesis":
                if kind in (START, INTERMEDIATE):
                    ch = first_child[c]
                    resets = profile == "resetting" and kind == INTERMEDIATE
                    stay = np.where(holds[:, c, :], here, from_start(c)) if resets else here
                    base = np.where((ch >= 0) & ~holds[:, c, :], ch, stay)
                elif kind == END:
                    base = from_start(c)
                else:
                    base = np.zeros_like(first_start)
                moved = np.where(has_start, first_start, base)
                nxt[:, c, :] = np.where(held, moved, here)
                answer[:, c, :] = np.where(held, nxt[:, c, :], np.int8(0))
            else:
                if kind in (START, INTERMEDIATE):
                    ch = first_child[c]
                    base = np.where(ch >= 0, ch, here)
                elif kind == END:
                    base = np.full_like(first_start, self.start_of[c])
                else:
                    base = np.zeros_like(first_start)
                nxt[:, c, :] = np.where(has_start, first_start, base)
                answer[:, c, :] = nxt[:, c, :]
        flat_next = nxt.reshape(-1)
        flat_answer = answer.reshape(-1)
        offset = np.arange(count, dtype=np.intp) * (n * n_stimuli)
        current = np.zeros(count, dtype=np.intp)
        nodes = np.empty((count, len(events)), dtype=np.intp)
        for e, s in enumerate(events.stimuli.tolist()):
            index = offset + current * n_stimuli + s
            nodes[:, e] = flat_answer[index]
            current = flat_next[index].astype(np.intp)
        rows = np.arange(count, dtype=np.intp)[:, None]
        key = ((rows * n + nodes) * n_actions + events.actions[None, :]).reshape(-1)
        weights = np.broadcast_to(events.rewards[None, :], nodes.shape).reshape(-1)
        sums = np.bincount(key, weights=weights, minlength=count * n * n_actions).reshape(
            count, n, n_actions
        )
        best = sums[:, 1:, :].argmax(axis=2)
        reward = sums[:, 0, 0] + sums[:, 1:, :].max(axis=2).sum(axis=1)
        actions = np.concatenate([np.zeros((count, 1), dtype=np.intp), best], axis=1)
        n_inter = self.intermediate[nodes].sum(axis=1)
        return self._fitness(reward, n_inter, n, len(events), profile), actions

    def _fitness(
        self, reward: Floats, n_inter: Ints, n: int, n_events: int, profile: Profile
    ) -> Floats:
        if profile != "thesis":
            value = reward - (n + 1) + self.n_start / (n + 1)
        else:
            iota = 1.0 - (n_inter / n_events if n_events else 0.0)
            value = reward + iota - n
        return np.asarray(value, dtype=np.float64)
