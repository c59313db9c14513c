"""GLAS's walk compiled by numba (the extra ``fast``): a population's answering nodes, tree by tree.

The kernel builds each tree's transition table by the very rules of
:func:`~triune.glas.compile_tables`, walks the events through it, and (when asked) sums the
rewards per node and action to give each node its best action. Everything it computes is an
integer, or a sum of rewards taken in the events' order, as ``numpy.bincount`` and
``numpy.cumsum`` take them in the numpy path, so its results are that path's to the last bit;
the fitness formula stays in numpy, shared by both. Beside it, the table a search keeps of the
trees it has evaluated (:mod:`triune.glas._memo`): each tree's exact number, and its row.

Without numba the numpy path runs; ``TRIUNE_GLAS_NUMBA=0`` in the environment chooses it too.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

Kernel = Callable[..., Any]
_KERNEL: list[Kernel | None] = []


def kernel() -> Kernel | None:
    """The compiled kernel, or ``None`` without numba (or with ``TRIUNE_GLAS_NUMBA=0``)."""
    if not _KERNEL:
        wanted = os.environ.get("TRIUNE_GLAS_NUMBA", "1") != "0"
        _KERNEL.append(_compile(_walk_population) if wanted else None)
    return _KERNEL[0]


def remembering() -> tuple[Kernel, ...] | None:
    """The compiled :func:`_genome_keys` and :func:`_remember`; ``None`` on the numpy path."""
    return _compiled_beside_the_kernel(_REMEMBER, _genome_keys, _remember)


def annealing_steps() -> tuple[Kernel, ...] | None:
    """The compiled :func:`_propose` and :func:`_accept`; ``None`` on the numpy path."""
    return _compiled_beside_the_kernel(_ANNEALING, _propose, _accept)


_REMEMBER: list[tuple[Kernel, ...] | None] = []
_ANNEALING: list[tuple[Kernel, ...] | None] = []


def _compiled_beside_the_kernel(
    cache: list[tuple[Kernel, ...] | None], *functions: Callable[..., Any]
) -> tuple[Kernel, ...] | None:
    """``functions`` compiled once, when the kernel is (else ``None``), kept in ``cache``."""
    if not cache:
        compiled = [_compile(f) for f in functions] if kernel() is not None else [None]
        cache.append(None if None in compiled else tuple(c for c in compiled if c is not None))
    return cache[0]


def _compile(function: Callable[..., Any]) -> Kernel | None:
    try:
        import numba
    except ImportError:
        return None
    compiled: Kernel = numba.njit(cache=True, nogil=True)(function)
    return compiled


def _propose(
    genomes: NDArray[np.intp],
    positions: NDArray[np.intp],
    values: NDArray[np.intp],
    n: int,
    swap: NDArray[np.intp],
    first: NDArray[np.intp],
    second: NDArray[np.intp],
) -> NDArray[np.intp]:
    """Each chain's move: gene ``positions`` set to ``values`` (a parent one higher, 1-based).

    The chains in ``swap`` make no such move: their genome is kept, with the stimuli at
    ``first`` and ``second`` exchanged when those are given (not for N <= 2).
    """
    proposal = genomes.copy()
    for c in range(genomes.shape[0]):
        p = positions[c]
        proposal[c, p] = values[c] + 1 if p < n else values[c]
    for j in range(swap.shape[0]):
        c = swap[j]
        proposal[c, :] = genomes[c, :]
        if first.shape[0] == 0:
            continue
        a, b = proposal[c, first[j]], proposal[c, second[j]]
        proposal[c, first[j]] = b
        proposal[c, second[j]] = a
    return proposal


def _accept(
    genomes: NDArray[np.intp],
    energy: NDArray[np.float64],
    proposal: NDArray[np.intp],
    fitness: NDArray[np.float64],
    drawn: NDArray[np.float64],
    chance: NDArray[np.float64],
) -> int:
    """Take each chain's move if it is not worse, or if ``drawn`` < ``chance``; the best chain.

    Of chains as good as the best, the first, as ``numpy.argmax`` chooses.
    """
    top = 0
    for c in range(genomes.shape[0]):
        if fitness[c] - energy[c] >= 0 or drawn[c] < chance[c]:
            genomes[c, :] = proposal[c, :]
            energy[c] = fitness[c]
        if energy[c] > energy[top]:
            top = c
    return top


def _genome_keys(
    parents: NDArray[np.intp],
    stimuli: NDArray[np.intp],
    actions: NDArray[np.intp],
    weights: NDArray[np.int64],
) -> NDArray[np.int64]:
    """Each tree's number in the mixed radix ``weights`` gives.

    Its digits: the parents of nodes 2..N less one, then their stimuli, then (when ``weights``
    goes on) their actions.
    """
    p_count, n = parents.shape
    with_actions = weights.shape[0] > 2 * (n - 1)
    keys = np.zeros(p_count, dtype=np.int64)
    for i in range(p_count):
        key = 0
        for k in range(1, n):
            key += (parents[i, k] - 1) * weights[k - 1] + stimuli[i, k] * weights[n - 2 + k]
            if with_actions:
                key += actions[i, k] * weights[2 * n - 3 + k]
        keys[i] = key
    return keys


def _remember(
    keys: NDArray[np.int64],
    table_keys: NDArray[np.int64],
    table_rows: NDArray[np.intp],
    count: int,
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Each key's row in an open-addressing table; a key not there yet gets the next row.

    ``table_keys`` (a power of two long, -1 where empty) must have room for every new key.
    Returns each key's row and, for each new row in order (``count``, ``count`` + 1, ...),
    the position of the first key given it.
    """
    mask = table_keys.shape[0] - 1
    rows = np.empty(keys.shape[0], dtype=np.intp)
    first = np.empty(keys.shape[0], dtype=np.intp)
    new = 0
    for i in range(keys.shape[0]):
        key = keys[i]
        mixed = key * 0x9E3779B97F4A7C15  # wraps in int64 when compiled; the slot may differ
        slot = (mixed ^ (mixed >> 32)) & mask
        while table_keys[slot] >= 0 and table_keys[slot] != key:
            slot = (slot + 1) & mask
        if table_keys[slot] < 0:
            table_keys[slot] = key
            table_rows[slot] = count + new
            first[new] = i
            new += 1
        rows[i] = table_rows[slot]
    return rows, first[:new]


def _walk_population(
    parents: NDArray[np.intp],
    stimuli: NDArray[np.intp],
    event_stimuli: NDArray[np.intp],
    event_actions: NDArray[np.intp],
    event_rewards: NDArray[np.float64],
    actions: NDArray[np.intp],
    n_stimuli: int,
    n_actions: int,
    root_answers: bool,
    own_stays: bool,
    through_start: bool,
    unmatched_moves: bool,
    assign: bool,
    reward_by_node: bool = False,
) -> tuple[
    NDArray[np.intp], NDArray[np.intp], NDArray[np.float64], NDArray[np.intp], NDArray[np.intp]
]:
    """The walk of every tree of a population, and what its fitness needs.

    The four flags are a profile's rules (:meth:`~triune.glas.WalkProfile.rules`).

    Returns the answering nodes P×E, the actions P×N (the best ones with ``assign``), and per
    tree the reward of the chosen actions, its start nodes and the events an intermediate node
    answered. The reward is summed in the events' order, or with ``reward_by_node`` (and
    ``assign``) as the exhaustive search sums it: the root's sum for action 0, plus each other
    node's best sum, in node order.
    """
    p_count, n = parents.shape
    n_events = event_stimuli.shape[0]
    nodes = np.empty((p_count, n_events), dtype=np.intp)
    best = actions.copy()
    reward = np.zeros(p_count, dtype=np.float64)
    n_start = np.zeros(p_count, dtype=np.intp)
    n_intermediate = np.zeros(p_count, dtype=np.intp)
    starts = np.zeros(n, dtype=np.bool_)
    intermediates = np.zeros(n, dtype=np.bool_)
    first_child = np.empty((n, n_stimuli), dtype=np.intp)
    first_start = np.empty(n_stimuli, dtype=np.intp)
    child_count = np.empty(n, dtype=np.intp)
    start_of = np.empty(n, dtype=np.intp)
    held = np.empty(n_stimuli, dtype=np.bool_)
    nxt = np.empty((n, n_stimuli), dtype=np.intp)
    answer = np.empty((n, n_stimuli), dtype=np.intp)
    sums = np.empty((n, n_actions), dtype=np.float64)
    for p in range(p_count):
        first_child[:, :] = -1
        first_start[:] = -1
        child_count[:] = 0
        held[:] = False
        for k in range(n):
            held[stimuli[p, k]] = True
            starts[k] = parents[p, k] == 1
            n_start[p] += starts[k]
        for k in range(n - 1, 0, -1):  # from the last node, so that the earliest wins
            c = parents[p, k] - 1
            child_count[c] += 1
            first_child[c, stimuli[p, k]] = k
            if starts[k]:
                first_start[stimuli[p, k]] = k
        start_of[0] = 0
        for k in range(1, n):
            start_of[k] = k if starts[k] else start_of[parents[p, k] - 1]
        intermediates[0] = False
        for k in range(1, n):
            intermediates[k] = not starts[k] and child_count[k] > 0
        nxt[:, :] = -1  # each transition is worked out when the walk first needs it
        if assign:
            sums[:, :] = 0.0
        current = 0
        for e in range(n_events):
            s = event_stimuli[e]
            c = current
            if nxt[c, s] < 0:
                above = start_of[c]
                moves_on = starts[c] or intermediates[c]
                is_end = c > 0 and not moves_on and child_count[c] == 0
                if root_answers and not held[s]:
                    nxt[c, s] = c
                    answer[c, s] = 0
                else:
                    from_end = above
                    if through_start:
                        from_end = first_child[above, s]
                        if from_end < 0 or (own_stays and stimuli[p, above] == s):
                            from_end = above
                    child = first_child[c, s]
                    move = c
                    if child >= 0 and not (own_stays and stimuli[p, c] == s):
                        move = child
                    elif unmatched_moves and intermediates[c] and stimuli[p, c] != s:
                        move = from_end  # no child holds s: it moves on as an end node
                    base = move if moves_on else (from_end if is_end else c)
                    nxt[c, s] = first_start[s] if first_start[s] >= 0 else base
                    answer[c, s] = nxt[c, s]
            node = answer[current, s]
            nodes[p, e] = node
            n_intermediate[p] += intermediates[node]
            if assign:  # each node's reward sums, in the events' order as numpy.bincount
                sums[node, event_actions[e]] += event_rewards[e]
            current = nxt[current, s]
        if assign:
            for k in range(1, n):
                top = 0
                for a in range(1, n_actions):
                    if sums[k, a] > sums[k, top]:
                        top = a
                best[p, k] = top
        total = 0.0
        if reward_by_node:
            for k in range(1, n):
                top_sum = sums[k, best[p, k]]
                total = top_sum if k == 1 else total + top_sum
            reward[p] = sums[0, 0] + total
            continue
        for e in range(n_events):
            same = 1.0 if best[p, nodes[p, e]] == event_actions[e] else 0.0
            won = same * event_rewards[e]  # as numpy multiplies: 0 · −r is −0
            total = won if e == 0 else total + won
        reward[p] = total
    return nodes, best, reward, n_start, n_intermediate
