"""One step of a behavior network as CST's ``behavior.bn`` computes it (the thesis' own Java).

CST (the Cognitive Systems Toolkit, ``br.unicamp.cst.behavior.bn``) departs from the thesis'
equations in ways its users' numbers depend on; each is written out in ``docs/bn.md``:

- backward, forward and take-away energy are all multiplied by δ/γ;
- every goal (once-only, permanent and protected) feeds the behaviors that add it, true or
  not, and a protected goal takes from the behaviors that delete it, true or not;
- spreading goes through every proposition two behaviors share, true or false (CST removes
  the world state's memory objects from the shared list by object equality, which a
  proposition's own memory object never has with a ``WORLD_STATE`` one);
- backward spreading goes through the successor's hard preconditions only, forward and
  take-away through hard and soft ones;
- a behavior spreads as executable or not as it was at the end of the last step;
- no conflicter's take is capped at the behavior's activation;
- the update is α' = raw · (1 − α) / max + α, where ``max`` is the highest raw sum the
  behavior has had (at least 1), clamped at 0; there is no normalization over the network;
- the active behavior stays at 0 and runs at every step until the world state differs from
  the one it was chosen in; then nothing is active for that step; θ_now is multiplied by
  0.01 at each step in which nothing is chosen.

The step is synchronous: every behavior reads the others' activations and executability as
the last step left them. Each behavior's sums run over its lists in declaration order, as
CST's loops do; sums over other behaviors (CST iterates a hash table) in declaration order.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from triune.bn._contribution import Contribution
from triune.bn._dynamics import Selection, Terms, highest_first, weaker
from triune.bn._links import Bools, Floats, Links

CST_THETA_DECREASE = 0.01
"""CST multiplies θ_now by this at each step in which no behavior is chosen."""
CST_DEFAULTS = {"phi": 0.05, "gamma": 0.2, "delta": 0.05, "theta": 1.0}
"""CST's ``GlobalVariables`` defaults (its π, 0.02, is read nowhere)."""


@dataclass(frozen=True, eq=False)
class CstLists:
    """Each behavior's lists as proposition indexes, and who mentions each proposition."""

    matching: tuple[tuple[int, ...], ...]
    hard: tuple[frozenset[int], ...]
    add: tuple[tuple[int, ...], ...]
    delete: tuple[tuple[int, ...], ...]
    m_count: tuple[int, ...]
    a_count: tuple[int, ...]
    d_count: tuple[int, ...]
    successors: tuple[tuple[int, ...], ...]
    predecessors: tuple[tuple[int, ...], ...]
    conflicters: tuple[tuple[int, ...], ...]


def cst_lists(links: Links) -> CstLists:
    """The lists of every behavior of ``links``, and the behaviors linked to each."""
    n, size = links.n, len(links.propositions)
    matching: list[list[int]] = [[] for _ in range(n)]
    hard: list[set[int]] = [set() for _ in range(n)]
    for b, p, is_hard in zip(links.pre_b, links.pre_p, links.pre_hard, strict=True):
        matching[b].append(int(p))
        if is_hard:
            hard[b].add(int(p))
    add: list[list[int]] = [[] for _ in range(n)]
    for b, p in zip(links.add_b, links.add_p, strict=True):
        add[b].append(int(p))
    delete: list[list[int]] = [[] for _ in range(n)]
    for b, p in zip(links.del_b, links.del_p, strict=True):
        delete[b].append(int(p))

    def count(lists: list[list[int]]) -> tuple[int, ...]:
        counts = np.zeros(size, dtype=int)
        for entries in lists:
            counts[entries] += 1
        return tuple(int(c) for c in counts)

    def linked(first: list[list[int]], second: list[list[int]]) -> tuple[tuple[int, ...], ...]:
        """For each y, every x ≠ y whose ``second`` list shares a proposition with y's ``first``."""
        return tuple(
            tuple(x for x in range(n) if x != y and set(first[y]) & set(second[x]))
            for y in range(n)
        )

    return CstLists(
        tuple(tuple(m) for m in matching),
        tuple(frozenset(h) for h in hard),
        tuple(tuple(a) for a in add),
        tuple(tuple(d) for d in delete),
        count(matching),
        count(add),
        count(delete),
        linked(add, matching),
        linked(matching, add),
        linked(delete, matching),
    )


@dataclass(frozen=True, eq=False)
class CstInputs:
    """What a CST step reads: the lists, S(t), goal weights, protected goals, executability."""

    lists: CstLists
    s: Bools
    g: Floats
    p: Bools
    executable: Bools
    state: frozenset[str]


@dataclass(frozen=True)
class CstCarry:
    """What a CST step hands the next one, beyond the activations and θ_now.

    Attributes:
        executable: Whether each behavior was executable at the end of the step (what the
            next step's spreading reads).
        max_activation: The highest raw sum each behavior has had, at least 1.
        active: The active behavior, or ``None``.
        seen: The world state the active behavior was chosen in.
    """

    executable: tuple[bool, ...]
    max_activation: tuple[float, ...]
    active: int | None = None
    seen: frozenset[str] = frozenset()


def fresh_carry(n: int) -> CstCarry:
    """Before the first step: nothing executable, every maximum 1, nothing active."""
    return CstCarry((False,) * n, (1.0,) * n)


@dataclass(frozen=True)
class CstParameters:
    """φ, γ and δ as CST reads them."""

    phi: float
    gamma: float
    delta: float


@dataclass(frozen=True)
class _Behavior:
    """One behavior's step, with where its links' shares go (for explanations)."""

    links: Links
    y: int
    alpha: Floats
    inputs: CstInputs
    carry: CstCarry
    shares: list[Contribution] | None

    def share(
        self, term: str, at: Sequence[int], source: int | None, amount: float, why: str = ""
    ) -> None:
        if self.shares is None:
            return
        names, props = self.links.names, self.links.propositions
        who = None if source is None else names[source]
        note = NOTES[why or term].format(x=who, y=names[self.y])
        self.shares.append(Contribution(term, ", ".join(props[j] for j in at), who, amount, note))


NOTES = {
    "state": "(true)",
    "goals": "(goal, true or not)",
    "protect": "(protected goal, true or not)",
    "backward": "({x} was not executable and needs it)",
    "forward": "({x} was executable and adds it)",
    "take": "({x} needs it and {y} deletes it)",
    "spared": "(spared: {x} is weaker and undoes {y}'s precondition too)",
}


def cst_behavior_terms(
    links: Links,
    y: int,
    alpha: Floats,
    inputs: CstInputs,
    carry: CstCarry | None,
    shares: list[Contribution] | None = None,
) -> tuple[float, float, float, float, float, float]:
    """Behavior ``y``'s state, goals, protect, backward, forward and take terms, as CST sums them.

    Each link's share is appended to ``shares`` when it is given (for explanations).
    """
    carry = carry if carry is not None else fresh_carry(links.n)
    if carry.active == y:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    one = _Behavior(links, y, alpha, inputs, carry, shares)
    return (*_own_terms(one), *_spread_terms(one), _take(one))


def _own_terms(one: _Behavior) -> tuple[float, float, float]:
    """State, goals and protect: from the true preconditions and every goal, true or not."""
    lists, p, y = one.inputs.lists, one.links.parameters, one.y
    matching, add, delete = lists.matching[y], lists.add[y], lists.delete[y]
    state = 0.0
    for j in matching:
        if one.inputs.s[j]:
            amount = p.phi * (1 / lists.m_count[j]) * (1 / len(matching))
            state += amount
            one.share("state", [j], None, amount)
    goals = 0.0
    weight = one.inputs.g
    for j in add:
        if weight[j]:
            amount = p.gamma * ((1 / lists.a_count[j]) * (1 / len(add))) * float(weight[j])
            goals += amount
            one.share("goals", [j], None, amount)
    protect = 0.0
    for j in delete:
        if one.inputs.p[j]:
            amount = (1 / lists.d_count[j]) * (1 / len(delete)) * p.delta
            protect += amount
            one.share("protect", [j], None, -amount)
    return state, goals, protect


def _spread_terms(one: _Behavior) -> tuple[float, float]:
    """Backward from successors not executable at the last step, forward from executable ones.

    Both go through every proposition the two share, true or false.
    """
    lists, p, y = one.inputs.lists, one.links.parameters, one.y
    ratio = p.delta / p.gamma
    add, matching = lists.add[y], lists.matching[y]
    backward = 0.0
    for x in lists.successors[y]:
        if not one.carry.executable[x]:
            through = [j for j in add if j in lists.hard[x]]
            total = 0.0
            for j in through:
                total += (1.0 / lists.a_count[j]) * (1.0 / len(add))
            amount = float(one.alpha[x]) * ratio * total
            backward += amount
            if through and amount:
                one.share("backward", through, x, amount)
    forward = 0.0
    for x in lists.predecessors[y]:
        if one.carry.executable[x]:
            through = [j for j in matching if j in lists.add[x]]
            total = 0.0
            for j in through:
                total += (1.0 / lists.m_count[j]) * (1.0 / len(matching))
            amount = float(one.alpha[x]) * ratio * total
            forward += amount
            if amount:
                one.share("forward", through, x, amount)
    return backward, forward


def _take(one: _Behavior) -> float:
    """What conflicters take: each x whose true precondition y deletes.

    Unless x is weaker and undoes a true precondition of y's too.
    """
    lists, p, y, s = one.inputs.lists, one.links.parameters, one.y, one.inputs.s
    ratio = p.delta / p.gamma
    delete, alpha = lists.delete[y], one.alpha
    take = 0.0
    for x in lists.conflicters[y]:
        undone = [j for j in lists.matching[x] if j in delete and s[j]]
        theirs = any(s[j] and j in lists.delete[x] for j in lists.matching[y])
        if weaker(float(alpha[x]), float(alpha[y])) and theirs:
            if undone:
                one.share("take", undone, x, 0.0, "spared")
            continue
        total = 0.0
        for j in undone:
            total += (1.0 / lists.d_count[j]) * (1.0 / len(delete))
        amount = float(alpha[x]) * ratio * total
        take += amount
        if undone and amount:
            one.share("take", undone, x, -amount)
    return take


def cst_sum(terms: Sequence[float]) -> float:
    """CST's raw sum: state + goals − protect + (backward + forward − take)."""
    state, goals, protect, backward, forward, take = terms
    return state + goals - protect + (backward + forward - take)


def cst_maxima(raw: Floats, carry: CstCarry | None) -> Floats:
    """Each behavior's highest raw sum so far, this step's included (at least 1)."""
    before = np.ones(raw.size) if carry is None else np.asarray(carry.max_activation)
    return np.where(before < raw, raw, before)


def cst_update(raw: Floats, alpha: Floats, carry: CstCarry | None) -> Floats:
    """α' = raw · (1 − α) / max + α, clamped at 0; the active behavior at 0."""
    maxima = cst_maxima(raw, carry)
    updated = np.maximum(raw * (1.0 - alpha) / maxima + alpha, 0.0)
    if carry is not None and carry.active is not None:
        updated[carry.active] = 0.0
    return updated


def cst_terms(links: Links, alpha: Floats, inputs: CstInputs, carry: CstCarry | None) -> Terms:
    """Every behavior's terms, the raw sums and the updated activations."""
    rows = [cst_behavior_terms(links, y, alpha, inputs, carry) for y in range(links.n)]
    columns = np.asarray(rows, dtype=np.float64).reshape(links.n, 6).T
    raw = np.asarray([cst_sum(row) for row in rows], dtype=np.float64)
    updated = cst_update(raw, alpha, carry)
    state, goals, protect, backward, forward, take = (column.copy() for column in columns)
    return Terms(
        alpha,
        inputs.executable,
        state,
        goals,
        protect,
        backward,
        forward,
        take,
        raw,
        np.maximum(raw, 0.0),
        1.0,
        updated,
    )


def cst_select(
    scaled: Floats,
    inputs: CstInputs,
    theta_now: float,
    theta: float,
    carry: CstCarry | None,
    raw: Floats,
) -> Selection:
    """CST's winner-takes-all, one step of it.

    With a behavior active: it stays active (and runs) while the world state is the one it
    was chosen in; once the state differs it stops, and nothing is chosen at that step.
    With none: the executable behaviors at or above θ_now with an activation above 0 are
    candidates; the highest (within rounding, the first declared) becomes active, keeps its
    activation for this step and θ_now resets to θ; with no candidate θ_now is multiplied
    by 0.01.
    """
    maxima = tuple(float(v) for v in cst_maxima(raw, carry))
    executable = tuple(bool(e) for e in inputs.executable)
    activation = scaled.copy()
    active = None if carry is None else carry.active
    if active is not None and carry is not None:
        if inputs.state != carry.seen:
            stopped = CstCarry(executable, maxima)
            return Selection(activation, None, None, theta_now, theta_now, carry=stopped)
        kept = CstCarry(executable, maxima, active, carry.seen)
        won = float(activation[active])
        return Selection(activation, active, won, theta_now, theta_now, (active,), (won,), kept)
    eligible = inputs.executable & (scaled >= theta_now) & (scaled > 0.0)
    order = highest_first(scaled, eligible)
    if not order:
        idle = CstCarry(executable, maxima)
        lowered = theta_now * CST_THETA_DECREASE
        return Selection(activation, None, None, theta_now, lowered, carry=idle)
    winner = order[0]
    won = float(scaled[winner])
    chosen = CstCarry(executable, maxima, winner, inputs.state)
    return Selection(activation, winner, won, theta_now, theta, (winner,), (won,), chosen)
