"""GLAS action selection: the walk of a solution tree over a stimulus sequence, and its fitness.

The walk follows a :class:`~triune.glas.WalkProfile`'s rules (``docs/glas.md`` states each).
:func:`walk` follows the rules one stimulus at a time, as ``docs/glas.md`` states
them; it is the reference. :func:`compile_tables` turns a whole population of
trees into transition tables (node × stimulus → next node, and the node that
answers), so that :func:`evaluate` walks every tree at once with numpy.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._fast import kernel
from triune.glas._profile import (
    PUBLISHED,
    EndNode,
    OwnStimulus,
    UnknownStimulus,
    Unmatched,
    WalkProfile,
)
from triune.glas._tree import END, INTERMEDIATE, START, SolutionTree

Ints = NDArray[np.intp]
Floats = NDArray[np.float64]
Bools = NDArray[np.bool_]


@dataclass(frozen=True)
class WalkResult:
    """What a tree did on a stimulus sequence.

    Attributes:
        nodes: The node that answered each stimulus (1-based).
        actions: The action chosen for each stimulus.
    """

    nodes: list[int]
    actions: list[int]


def walk(
    tree: SolutionTree, stimuli: Sequence[int], profile: WalkProfile = PUBLISHED
) -> WalkResult:
    """Run the action selection of ``tree`` over ``stimuli``, rule by rule."""
    kinds = tree.kinds()
    stim = tree.stimuli
    starts = [k + 1 for k in range(tree.n) if kinds[k] == START]
    held = set(stim)

    def first_start(s: int) -> int | None:
        return next((k for k in starts if stim[k - 1] == s), None)

    def first_child(node: int, s: int) -> int | None:
        return next((k for k in tree.children(node) if stim[k - 1] == s), None)

    def moved(node: int, s: int) -> int:
        """Where a start or intermediate node moves on s: to its first child holding s."""
        if profile.own is OwnStimulus.STAYS and s == stim[node - 1]:
            return node
        child = first_child(node, s)
        return node if child is None else child

    def from_end(node: int, s: int) -> int:
        """Where an end node moves on s."""
        start = tree.start_of(node)
        return moved(start, s) if profile.end is EndNode.THROUGH_START else start

    current = 1
    nodes, actions = [], []
    for s in stimuli:
        kind = kinds[current - 1]
        answer = current
        if profile.unknown is UnknownStimulus.ROOT_ANSWERS and s not in held:
            answer = 1  # nothing knows s: stay, and the root answers
        else:
            start = first_start(s)
            unmatched = s != stim[current - 1] and first_child(current, s) is None
            if start is not None:
                current = start
            elif kind == INTERMEDIATE and unmatched and profile.unmatched is Unmatched.MOVES_AS_END:
                current = from_end(current, s)
            elif kind in (START, INTERMEDIATE):
                current = moved(current, s)
            elif kind == END:
                current = from_end(current, s)
            answer = current
        nodes.append(answer)
        actions.append(tree.actions[answer - 1])
    return WalkResult(nodes, actions)


@dataclass(frozen=True)
class Fitness:
    """A tree's fitness on a sequence of events, and its parts.

    Attributes:
        fitness: f, by the profile's formula.
        reward: ρ, the sum of the rewards of the events whose logged action is the
            action the tree chose.
        n_start: Start nodes.
        n_intermediate_events: Events answered by an intermediate node (n_i).
        actions: The action chosen per event.
        nodes: The answering node per event (1-based).
    """

    fitness: float
    reward: float
    n_start: int
    n_intermediate_events: int
    actions: list[int]
    nodes: list[int]


def fitness(tree: SolutionTree, events: Events, profile: WalkProfile = PUBLISHED) -> Fitness:
    """The fitness of ``tree`` on ``events`` (one tree, by :func:`walk`)."""
    result = walk(tree, events.stimuli.tolist(), profile)
    logged = events.actions.tolist()
    rewards = events.rewards.tolist()
    reward = sum(r for r, a, c in zip(rewards, logged, result.actions, strict=True) if a == c)
    kinds = tree.kinds()
    n_start = kinds.count(START)
    n_inter = sum(1 for node in result.nodes if kinds[node - 1] == INTERMEDIATE)
    value = profile.score(reward, tree.n, n_start, n_inter, len(events))
    return Fitness(value, reward, n_start, n_inter, result.actions, result.nodes)


@dataclass(frozen=True, eq=False)
class Tables:
    """Transition tables of a population of P trees of N nodes over S stimulus codes.

    Attributes:
        next: ``next[p, c, s]``: the current node after stimulus s at node c (0-based).
        answer: ``answer[p, c, s]``: the node whose action answers (0-based).
        start: ``start[p, k]``: node k is a start node.
        intermediate: ``intermediate[p, k]``: node k is an intermediate node.
    """

    next: NDArray[np.int8]
    answer: NDArray[np.int8]
    start: Bools
    intermediate: Bools


def compile_tables(
    parents: Ints, stimuli: Ints, n_stimuli: int, profile: WalkProfile = PUBLISHED
) -> Tables:
    """Compile the walk of every tree into transition tables.

    Work is proportional to P·N·S: the "first child holding s" and "first start
    node holding s" tables are filled one node at a time, from the last node to
    the first, so that the earliest node wins.

    Args:
        parents: P×N, 1-based parents (0 for the root).
        stimuli: P×N stimulus codes.
        n_stimuli: S, the number of stimulus codes.
        profile: The walk's rules.
    """
    p_count, n = parents.shape
    rows = np.arange(p_count)
    parent0 = parents - 1  # 0-based; the root's is -1
    holds = stimuli[:, :, None] == np.arange(n_stimuli)[None, None, :]  # [p, k, s]
    start = parents == 1
    child_count = np.zeros((p_count, n), dtype=np.intp)
    first_child = np.full((p_count * n, n_stimuli), -1, dtype=np.int8)  # row p·N + c
    first_start = np.full((p_count, n_stimuli), -1, dtype=np.int8)
    for k in range(n - 1, 0, -1):
        at = rows * n + parent0[:, k]
        child_count[rows, parent0[:, k]] += 1
        first_child[at] = np.where(holds[:, k, :], np.int8(k), first_child[at])
        first_start = np.where(start[:, k, None] & holds[:, k, :], np.int8(k), first_start)
    start_of = np.zeros((p_count, n), dtype=np.intp)
    for k in range(1, n):
        start_of[:, k] = np.where(start[:, k], k, start_of[rows, parent0[:, k]])
    has_children = child_count > 0
    not_root = np.arange(n)[None, :] > 0
    intermediate = ~start & has_children & not_root
    end = ~start & ~has_children & not_root

    here = np.broadcast_to(np.arange(n, dtype=np.int8)[None, :, None], (p_count, n, n_stimuli))
    first_child_3 = first_child.reshape(p_count, n, n_stimuli)
    fs = first_start[:, None, :]
    has_fs = fs >= 0
    start_rows = (rows[:, None] * n + start_of).reshape(-1)
    child_of_start = first_child[start_rows].reshape(p_count, n, n_stimuli)
    st = start_of.astype(np.int8)[:, :, None]
    start_or_inter = (start | intermediate)[:, :, None]
    is_end = end[:, :, None]
    root_answers, own_stays, through_start, unmatched_moves = profile.rules()
    own = holds & own_stays  # a node's own stimulus, where it keeps the node in place
    may_move = (first_child_3 >= 0) & ~own
    move = np.where(may_move, first_child_3, here)
    if through_start:
        start_may_move = may_move.reshape(p_count * n, n_stimuli)[start_rows].reshape(move.shape)
        from_end = np.where(start_may_move, child_of_start, st)
    else:
        from_end = np.broadcast_to(st, move.shape)
    if unmatched_moves:
        unmatched = intermediate[:, :, None] & (first_child_3 < 0) & ~holds
        move = np.where(unmatched, from_end, move)
    base = np.where(start_or_inter, move, np.where(is_end, from_end, here))
    nxt = np.where(has_fs, fs, base)
    answer = nxt
    if root_answers:
        held = holds.any(axis=1)[:, None, :]
        nxt = np.where(held, nxt, here)
        answer = np.where(held, nxt, np.int8(0))
    return Tables(nxt, answer, start, intermediate)


def walk_tables(tables: Tables, stimuli: Ints) -> Ints:
    """The answering node (0-based) of every tree for every stimulus: P×E."""
    p_count, n, s_count = tables.next.shape
    nxt = tables.next.reshape(-1)
    answer = tables.answer.reshape(-1)
    base = np.arange(p_count) * (n * s_count)
    current = np.zeros(p_count, dtype=np.intp)
    out = np.empty((p_count, stimuli.size), dtype=np.intp)
    for e, s in enumerate(stimuli.tolist()):
        index = base + current * s_count + s
        out[:, e] = answer[index]
        current = nxt[index].astype(np.intp)
    return out


@dataclass(frozen=True, eq=False)
class Evaluation:
    """Fitness of every tree of a population (arrays of length P).

    Attributes:
        fitness: f per tree.
        reward: ρ per tree.
        actions: P×N actions: the given ones, or the best ones when they were assigned.
        nodes: P×E answering nodes, 0-based.
    """

    fitness: Floats
    reward: Floats
    actions: Ints
    nodes: Ints


def evaluate(
    parents: Ints,
    stimuli: Ints,
    actions: Ints | None,
    events: Events,
    *,
    n_stimuli: int,
    n_actions: int,
    profile: WalkProfile = PUBLISHED,
) -> Evaluation:
    """Evaluate a population at once.

    With ``actions=None`` each node gets its best action, computed exactly:
    the walk does not depend on actions, so the action with the largest reward
    sum among the events a node answers is optimal for that node. The root keeps
    action 0.
    """
    check_codes(events, n_stimuli, n_actions)
    return evaluate_codes_checked(
        parents, stimuli, actions, events, n_stimuli=n_stimuli, n_actions=n_actions,
        profile=profile,
    )  # fmt: skip


def check_codes(events: Events, n_stimuli: int, n_actions: int) -> None:
    """Refuse events whose stimulus or action codes are beyond the alphabets."""
    if events.stimuli.size and int(events.stimuli.max()) >= n_stimuli:
        raise ValidationError(
            f"GLAS: an event has stimulus {int(events.stimuli.max())}, beyond the "
            f"{n_stimuli} stimulus codes"
        )
    if events.actions.size and int(events.actions.max()) >= n_actions:
        raise ValidationError(
            f"GLAS: an event has action {int(events.actions.max())}, beyond the "
            f"{n_actions} action codes"
        )


def evaluate_codes_checked(
    parents: Ints,
    stimuli: Ints,
    actions: Ints | None,
    events: Events,
    *,
    n_stimuli: int,
    n_actions: int,
    profile: WalkProfile = PUBLISHED,
) -> Evaluation:
    """:func:`evaluate`, for events :func:`check_codes` has accepted."""
    p_count, n = parents.shape
    fast = kernel()
    if fast is not None and p_count and len(events):
        nodes, actions, reward, n_start, n_inter = fast(
            np.ascontiguousarray(parents, dtype=np.intp),
            np.ascontiguousarray(stimuli, dtype=np.intp),
            np.ascontiguousarray(events.stimuli, dtype=np.intp),
            np.ascontiguousarray(events.actions, dtype=np.intp),
            np.ascontiguousarray(events.rewards, dtype=np.float64),
            np.zeros((p_count, n), dtype=np.intp)
            if actions is None
            else np.ascontiguousarray(actions, dtype=np.intp),
            n_stimuli,
            n_actions,
            *profile.rules(),
            actions is None,
        )
    else:
        tables = compile_tables(parents, stimuli, n_stimuli, profile)
        nodes = walk_tables(tables, events.stimuli)
        if actions is None:
            actions = best_actions(nodes, events, n, n_actions)
        chosen = np.take_along_axis(actions, nodes, axis=1)
        won = (chosen == events.actions[None, :]) * events.rewards[None, :]
        # summed in the events' order (as the compiled path sums), not pairwise
        reward = won.cumsum(axis=1)[:, -1] if len(events) else np.zeros(p_count)
        n_start = tables.start.sum(axis=1)
        n_inter = np.take_along_axis(tables.intermediate, nodes, axis=1).sum(axis=1)
    value = profile.score(reward, n, n_start, n_inter, len(events))
    return Evaluation(value.astype(np.float64), reward.astype(np.float64), actions, nodes)


def best_actions(nodes: Ints, events: Events, n: int, n_actions: int) -> Ints:
    """Each node's action with the largest reward sum over the events it answers; root: 0."""
    p_count = nodes.shape[0]
    rows = np.arange(p_count)[:, None]
    key = ((rows * n + nodes) * n_actions + events.actions[None, :]).reshape(-1)
    weights = np.broadcast_to(events.rewards[None, :], nodes.shape).reshape(-1)
    sums = np.bincount(key, weights=weights, minlength=p_count * n * n_actions).reshape(
        p_count, n, n_actions
    )
    best = sums[:, 1:, :].argmax(axis=2)
    return np.concatenate([np.zeros((p_count, 1), dtype=np.intp), best], axis=1)
