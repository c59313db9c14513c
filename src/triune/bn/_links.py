"""The link structure of a behavior network, indexed by proposition.

Every term of a step (thesis Expressions 4.3-4.8, as corrected in
``docs/bn.md``) is a sum over links between a behavior and a proposition, or
between two distinct behaviors through a proposition: a behavior never spreads
energy to itself, nor takes it from itself. The links are compiled once per
network change into flat arrays (one entry per link, in declaration order), so
that a step is a few ``numpy.bincount`` scatters: time proportional to the number of links.

The step's dynamics over these links are in ``_dynamics``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol, TypedDict

import numpy as np
from numpy.typing import NDArray

from triune.bn._behavior import Behavior

Floats = NDArray[np.float64]
Ints = NDArray[np.intp]
Bools = NDArray[np.bool_]


def scatter(index: Ints, weights: NDArray[np.float64] | Bools, size: int) -> Floats:
    """``out[index[k]] += weights[k]`` in order of k: one ``numpy.bincount``."""
    result: Floats = np.bincount(index, weights=weights, minlength=size).astype(
        np.float64, copy=False
    )
    return result


def _ints(values: list[int]) -> Ints:
    return np.asarray(values, dtype=np.intp)


def _floats(values: list[float]) -> Floats:
    return np.asarray(values, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class Links:
    """The compiled network: propositions and links as arrays.

    Behaviors and propositions are numbered in order of first mention. A
    behavior's preconditions for energy (its "matching" list) are c_x ∪ s_x, or
    c_x alone when soft preconditions are off.
    """

    names: tuple[str, ...]
    propositions: tuple[str, ...]
    proposition_index: dict[str, int]
    parameters: LinkParameters
    # matching links x–j, j ∈ c_x ∪ s_x, with the weight φ / |M(j)| / (|c_x| + |s_x|)
    pre_b: Ints
    pre_p: Ints
    pre_hard: Bools
    w_state: Floats
    # hard preconditions, for executability
    hard_b: Ints
    hard_p: Ints
    n_hard: Floats
    # add links x–j with γ / |A(j)| / |a_x|; delete links with δ / |U(j)| / |d_x|
    add_b: Ints
    add_p: Ints
    w_goal: Floats
    del_b: Ints
    del_p: Ints
    w_protect: Floats
    # backward links x→y through j ∈ c_x ∩ a_y, x ≠ y, weight 1 / |A(j)| / |a_y|
    bw_x: Ints
    bw_y: Ints
    bw_j: Ints
    bw_w: Floats
    # forward links x→y through j ∈ a_x ∩ (c_y ∪ s_y), x ≠ y,
    # weight (φ/γ) / |M(j)| / (|c_y| + |s_y|)
    fw_x: Ints
    fw_y: Ints
    fw_j: Ints
    fw_w: Floats
    # conflicter links x→y through j ∈ (c_x ∪ s_x) ∩ d_y, x ≠ y, weight (δ/γ) / |U(j)| / |d_y|,
    # grouped into pairs (x, y); pair_rev is the pair (y, x), or -1
    tk_pair: Ints
    tk_j: Ints
    tk_w: Floats
    pair_x: Ints
    pair_y: Ints
    pair_rev: Ints
    # the expectation of the effect each link goes through (1 unless a behavior says; only an
    # extended network reads them): y's add for backward links, x's add for forward links,
    # y's delete for conflicter links
    add_ex: Floats
    del_ex: Floats
    bw_ex: Floats
    fw_ex: Floats
    tk_ex: Floats
    _incoming: dict[str, dict[int, Ints]] = field(default_factory=dict, repr=False)
    _pair_members: dict[int, list[int]] = field(default_factory=dict, repr=False)

    @property
    def n(self) -> int:
        """The number of behaviors."""
        return len(self.names)

    def link_count(self) -> int:
        """How many links a step goes through."""
        return int(
            self.pre_b.size
            + self.add_b.size
            + self.del_b.size
            + self.bw_x.size
            + self.fw_x.size
            + self.tk_pair.size
        )

    def executable(self, s: Bools) -> Bools:
        """Which behaviors have every hard precondition true in the truth vector ``s``."""
        satisfied = scatter(self.hard_b, s[self.hard_p], self.n)
        result: Bools = satisfied == self.n_hard
        return result

    def pair_members(self, pair: int) -> list[int]:
        """Positions, in order, of the conflicter links of ``pair``."""
        members = self._pair_members
        if not members and self.tk_pair.size:
            for k, p in enumerate(self.tk_pair.tolist()):
                members.setdefault(p, []).append(k)
        return members.get(pair, [])

    def incoming(self, kind: str, y: int) -> Ints:
        """Positions, in order, of the links of ``kind`` that end at behavior ``y``."""
        table = self._incoming.get(kind)
        if table is None:
            targets = {
                "pre": self.pre_b,
                "add": self.add_b,
                "del": self.del_b,
                "bw": self.bw_y,
                "fw": self.fw_y,
                "pair": self.pair_y,
            }[kind]
            order = np.argsort(targets, kind="stable")
            bounds = np.searchsorted(targets[order], np.arange(self.n + 1))
            table = {b: order[bounds[b] : bounds[b + 1]] for b in range(self.n)}
            self._incoming[kind] = table
        return table[y]


class SoftSwitch(Protocol):
    """What compiling reads of a network's mode: whether soft preconditions make links."""

    @property
    def soft_preconditions(self) -> bool: ...


class LinkParameters(Protocol):
    """What compiling the links reads of a network's parameters (:class:`~triune.bn.Parameters`)."""

    @property
    def phi(self) -> float: ...

    @property
    def gamma(self) -> float: ...

    @property
    def delta(self) -> float: ...

    @property
    def pi(self) -> float: ...

    @property
    def mode(self) -> SoftSwitch: ...


class _OwnLinks(TypedDict):
    """The arrays of each behavior's links to its own propositions (fields of :class:`Links`)."""

    pre_b: Ints
    pre_p: Ints
    pre_hard: Bools
    w_state: Floats
    hard_b: Ints
    hard_p: Ints
    add_b: Ints
    add_p: Ints
    w_goal: Floats
    del_b: Ints
    del_p: Ints
    w_protect: Floats
    add_ex: Floats
    del_ex: Floats


class _SpreadLinks(TypedDict):
    """The arrays of the links between behaviors (fields of :class:`Links`)."""

    bw_x: Ints
    bw_y: Ints
    bw_j: Ints
    bw_w: Floats
    fw_x: Ints
    fw_y: Ints
    fw_j: Ints
    fw_w: Floats
    tk_pair: Ints
    tk_j: Ints
    tk_w: Floats
    pair_x: Ints
    pair_y: Ints
    pair_rev: Ints
    bw_ex: Floats
    fw_ex: Floats
    tk_ex: Floats


@dataclass(frozen=True)
class _Census:
    """Who mentions each proposition, and how many each behavior lists: what weights divide by."""

    index: dict[str, int]
    matching: list[tuple[str, ...]]
    m_count: np.ndarray
    a_count: np.ndarray
    u_count: np.ndarray
    by_pre: list[list[int]]
    by_add: list[list[int]]
    by_del: list[list[int]]
    n_pre: list[int]
    n_add: list[int]
    n_del: list[int]
    expected: list[dict[str, float]]


def _census(behaviors: Sequence[Behavior], soft: bool) -> _Census:
    index: dict[str, int] = {}  # every proposition, in order of first mention
    for b in behaviors:
        for p in (*b.preconditions, *b.soft_preconditions, *b.add, *b.delete):
            index.setdefault(p, len(index))
    matching = [
        (*b.preconditions, *b.soft_preconditions) if soft else b.preconditions for b in behaviors
    ]
    size = len(index)
    m_count = np.zeros(size)
    a_count = np.zeros(size)
    u_count = np.zeros(size)
    by_pre: list[list[int]] = [[] for _ in range(size)]
    by_add: list[list[int]] = [[] for _ in range(size)]
    by_del: list[list[int]] = [[] for _ in range(size)]
    for x, b in enumerate(behaviors):
        for p in matching[x]:
            m_count[index[p]] += 1
            by_pre[index[p]].append(x)
        for p in b.add:
            a_count[index[p]] += 1
            by_add[index[p]].append(x)
        for p in b.delete:
            u_count[index[p]] += 1
            by_del[index[p]].append(x)
    return _Census(
        index,
        matching,
        m_count,
        a_count,
        u_count,
        by_pre,
        by_add,
        by_del,
        [len(m) for m in matching],
        [len(b.add) for b in behaviors],
        [len(b.delete) for b in behaviors],
        [dict(b.expectations) for b in behaviors],
    )


def _own_links(behaviors: Sequence[Behavior], c: _Census, parameters: LinkParameters) -> _OwnLinks:
    """Each behavior's links to its own propositions: state, goal and protected-goal."""
    phi, gamma, delta = parameters.phi, parameters.gamma, parameters.delta
    index, expected = c.index, c.expected
    pre_b, pre_p, pre_hard, w_state = [], [], [], []
    hard_b, hard_p = [], []
    add_b, add_p, w_goal, add_ex = [], [], [], []
    del_b, del_p, w_protect, del_ex = [], [], [], []
    for x, b in enumerate(behaviors):
        hard = set(b.preconditions)
        for p in c.matching[x]:
            j = index[p]
            pre_b.append(x)
            pre_p.append(j)
            pre_hard.append(p in hard)
            w_state.append(phi / c.m_count[j] / c.n_pre[x])
        for p in b.preconditions:
            hard_b.append(x)
            hard_p.append(index[p])
        for p in b.add:
            j = index[p]
            add_b.append(x)
            add_p.append(j)
            w_goal.append(gamma / c.a_count[j] / c.n_add[x])
            add_ex.append(expected[x].get(p, 1.0))
        for p in b.delete:
            j = index[p]
            del_b.append(x)
            del_p.append(j)
            w_protect.append(delta / c.u_count[j] / c.n_del[x])
            del_ex.append(expected[x].get(p, 1.0))
    return {
        "pre_b": _ints(pre_b),
        "pre_p": _ints(pre_p),
        "pre_hard": np.asarray(pre_hard, dtype=bool),
        "w_state": _floats(w_state),
        "hard_b": _ints(hard_b),
        "hard_p": _ints(hard_p),
        "add_b": _ints(add_b),
        "add_p": _ints(add_p),
        "w_goal": _floats(w_goal),
        "del_b": _ints(del_b),
        "del_p": _ints(del_p),
        "w_protect": _floats(w_protect),
        "add_ex": _floats(add_ex),
        "del_ex": _floats(del_ex),
    }


def _spread_links(
    behaviors: Sequence[Behavior], c: _Census, parameters: LinkParameters
) -> _SpreadLinks:
    """The links between behaviors: backward (successor), forward (predecessor), take-away."""
    phi, gamma, delta = parameters.phi, parameters.gamma, parameters.delta
    index, expected = c.index, c.expected
    bw_x, bw_y, bw_j, bw_w, bw_ex = [], [], [], [], []
    fw_x, fw_y, fw_j, fw_w, fw_ex = [], [], [], [], []
    tk_pair, tk_j, tk_w, tk_ex = [], [], [], []
    pairs: dict[tuple[int, int], int] = {}
    for x, b in enumerate(behaviors):
        for p in b.preconditions:
            j = index[p]
            for y in c.by_add[j]:
                if y == x:
                    continue
                bw_x.append(x)
                bw_y.append(y)
                bw_j.append(j)
                bw_w.append(1.0 / c.a_count[j] / c.n_add[y])
                bw_ex.append(expected[y].get(p, 1.0))
        for p in b.add:
            j = index[p]
            for y in c.by_pre[j]:
                if y == x:
                    continue
                fw_x.append(x)
                fw_y.append(y)
                fw_j.append(j)
                fw_w.append((phi / gamma) / c.m_count[j] / c.n_pre[y])
                fw_ex.append(expected[x].get(p, 1.0))
        for p in c.matching[x]:
            j = index[p]
            for y in c.by_del[j]:
                if y == x:
                    continue
                tk_pair.append(pairs.setdefault((x, y), len(pairs)))
                tk_j.append(j)
                tk_w.append((delta / gamma) / c.u_count[j] / c.n_del[y])
                tk_ex.append(expected[y].get(p, 1.0))
    return {
        "bw_x": _ints(bw_x),
        "bw_y": _ints(bw_y),
        "bw_j": _ints(bw_j),
        "bw_w": _floats(bw_w),
        "fw_x": _ints(fw_x),
        "fw_y": _ints(fw_y),
        "fw_j": _ints(fw_j),
        "fw_w": _floats(fw_w),
        "tk_pair": _ints(tk_pair),
        "tk_j": _ints(tk_j),
        "tk_w": _floats(tk_w),
        "pair_x": _ints([x for x, _ in pairs]),
        "pair_y": _ints([y for _, y in pairs]),
        "pair_rev": _ints([pairs.get((y, x), -1) for x, y in pairs]),
        "bw_ex": _floats(bw_ex),
        "fw_ex": _floats(fw_ex),
        "tk_ex": _floats(tk_ex),
    }


def compile_links(behaviors: Sequence[Behavior], parameters: LinkParameters) -> Links:
    """Build the link arrays of ``behaviors`` under ``parameters``."""
    census = _census(behaviors, parameters.mode.soft_preconditions)
    return Links(
        names=tuple(b.name for b in behaviors),
        propositions=tuple(census.index),
        proposition_index=census.index,
        parameters=parameters,
        n_hard=np.asarray([len(b.preconditions) for b in behaviors], dtype=np.float64),
        **_own_links(behaviors, census, parameters),
        **_spread_links(behaviors, census, parameters),
    )
