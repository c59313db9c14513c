"""One step of an extended behavior network (Dorer 1999, 2004) over the same links.

Truth values τ in [0, 1] take the place of true and false. Each term of the spBN step is
kept, with every truth value, goal strength and expectation as a weight (the equations are
in ``docs/bn.md``); on crisp values, with expectations and goal strengths of 1 and no goal
already true, the terms are those of the spBN step to the last bit. The behaviors run
concurrently where their resources allow (:func:`select_concurrent`).
"""

from __future__ import annotations

import weakref
from collections.abc import Mapping, Sequence

import numpy as np

from triune.bn._dynamics import THETA_DECAY, Selection, Terms, highest_first, normalize, weaker
from triune.bn._goals import Goals
from triune.bn._links import Floats, Links, scatter
from triune.bn._modes import Uses
from triune.bn._truth import literal, truth_of


def truth_vector(links: Links, truth: Mapping[str, float]) -> Floats:
    """τ over ``links.propositions``: each proposition's truth value, 0 where none is given.

    A proposition written ``"not p"`` has 1 − τ(p).
    """
    index = links.proposition_index
    tau = np.zeros(len(links.propositions))
    known = [(index[p], v) for p, v in truth.items() if p in index]
    if known:
        positions, values = zip(*known, strict=True)
        tau[list(positions)] = values
    for j in negated(links):
        tau[j] = truth_of(links.propositions[j], truth)
    return tau


_NEGATED: weakref.WeakKeyDictionary[Links, list[int]] = weakref.WeakKeyDictionary()


def negated(links: Links) -> list[int]:
    """The indexes of ``links``' propositions written ``"not p"`` (found once per links)."""
    found = _NEGATED.get(links)
    if found is None:
        found = [j for j, name in enumerate(links.propositions) if literal(name)[1]]
        _NEGATED[links] = found
    return found


def goal_vectors(
    links: Links, goals: Goals, truth: Mapping[str, float], tau: Floats
) -> tuple[Floats, Floats]:
    """G and r over ``links.propositions``: the goals' strengths and the protected goals' stakes.

    g holds the strength (importance × relevance) of each goal of G(t), the permanent goals
    and the once-only goals not yet wholly true; r the strength times the truth value of each
    protected goal.
    """
    index = links.proposition_index
    size = len(links.propositions)
    achieved = {p for p in goals.once_only if truth_of(p, truth) >= 1.0}
    wanted = [p for p in goals.permanent | (goals.once_only - achieved) if p in index]
    g = np.zeros(size)
    g[[index[p] for p in wanted]] = _strengths(goals, wanted, truth)
    kept = [p for p in goals.protected if p in index]
    at = [index[p] for p in kept]
    r = np.zeros(size)
    r[at] = _strengths(goals, kept, truth)
    r[at] *= tau[at]
    return g, r


def _strengths(goals: Goals, names: list[str], truth: Mapping[str, float]) -> list[float]:
    """Each goal's strength; 1 for all when no goal has an importance or a relevance."""
    if not goals.importance and not goals.relevance:
        return [1.0] * len(names)
    return [goals.strength(p, truth) for p in names]


def executability(links: Links, tau: Floats) -> Floats:
    """e_x: the product of the truth values of x's preconditions (1 with none)."""
    e = np.ones(links.n)
    np.multiply.at(e, links.hard_b, tau[links.hard_p])
    return e


def extended_terms(links: Links, alpha: Floats, tau: Floats, g: Floats, r: Floats) -> Terms:
    """Every term of an extended step from the previous activations ``alpha``.

    Args:
        links: The compiled network.
        alpha: Activations at t−1.
        tau: Truth values over ``links.propositions``.
        g: Each goal's strength (importance × relevance) over the propositions, 0 for none.
        r: Each protected goal's strength times its truth value, 0 for none.
    """
    n = links.n
    e = executability(links, tau)
    untrue = 1.0 - tau
    state = scatter(links.pre_b, links.w_state * tau[links.pre_p], n)
    wanted = g[links.add_p] * links.add_ex * untrue[links.add_p]
    goals = scatter(links.add_b, links.w_goal * wanted, n)
    protect = scatter(links.del_b, links.w_protect * (r[links.del_p] * links.del_ex), n)
    bw_on = (1.0 - e[links.bw_x]) * untrue[links.bw_j] * links.bw_ex
    backward = scatter(links.bw_y, alpha[links.bw_x] * links.bw_w * bw_on, n)
    fw_on = e[links.fw_x] * untrue[links.fw_j] * links.fw_ex
    forward = scatter(links.fw_y, alpha[links.fw_x] * links.fw_w * fw_on, n)
    take = _take(links, alpha, tau)
    raw = alpha + state + goals - protect + backward + forward - take
    clamped, scale, scaled = normalize(raw, links.parameters.pi)
    return Terms(
        alpha,
        e > 0.0,
        state,
        goals,
        protect,
        backward,
        forward,
        take,
        raw,
        clamped,
        scale,
        scaled,
        executability=e,
    )


def _take(links: Links, alpha: Floats, tau: Floats) -> Floats:
    n, pairs = links.n, links.pair_x.size
    if pairs == 0:
        return np.zeros(n)
    at = tau[links.tk_j]
    link_value = alpha[links.pair_x[links.tk_pair]] * links.tk_w * (at * links.tk_ex)
    pair_sum = scatter(links.tk_pair, link_value, pairs)
    pair_on = scatter(links.tk_pair, at, pairs) > 0
    rev = links.pair_rev
    rev_on = np.where(rev >= 0, pair_on[np.maximum(rev, 0)], False)
    spared = weaker(alpha[links.pair_x], alpha[links.pair_y]) & rev_on
    taken = np.where(spared, 0.0, np.minimum(pair_sum, alpha[links.pair_y]))
    return scatter(links.pair_y, taken, n)


def extended_behavior_terms(
    links: Links, y: int, alpha: Floats, tau: Floats, g: Floats, r: Floats, e: Floats
) -> tuple[float, float, float, float, float, float]:
    """Behavior ``y``'s state, goals, protect, backward, forward and take terms, one by one.

    The equations of ``docs/bn.md`` written link by link: the same values as
    :func:`extended_terms` gives for ``y``, the links added in the same order.
    """
    state = 0.0
    for k in links.incoming("pre", y):
        state += float(links.w_state[k]) * float(tau[links.pre_p[k]])
    goals = 0.0
    for k in links.incoming("add", y):
        j = links.add_p[k]
        wanted = float(g[j]) * float(links.add_ex[k]) * (1.0 - float(tau[j]))
        goals += float(links.w_goal[k]) * wanted
    protect = 0.0
    for k in links.incoming("del", y):
        protect += float(links.w_protect[k]) * (float(r[links.del_p[k]]) * float(links.del_ex[k]))
    backward = 0.0
    for k in links.incoming("bw", y):
        x, j = links.bw_x[k], links.bw_j[k]
        on = (1.0 - float(e[x])) * (1.0 - float(tau[j])) * float(links.bw_ex[k])
        backward += float(alpha[x]) * float(links.bw_w[k]) * on
    forward = 0.0
    for k in links.incoming("fw", y):
        x, j = links.fw_x[k], links.fw_j[k]
        on = float(e[x]) * (1.0 - float(tau[j])) * float(links.fw_ex[k])
        forward += float(alpha[x]) * float(links.fw_w[k]) * on
    take = 0.0
    for pair in links.incoming("pair", y):
        x = links.pair_x[pair]
        total = 0.0
        for k in links.pair_members(int(pair)):
            at = float(tau[links.tk_j[k]])
            total += float(alpha[x]) * float(links.tk_w[k]) * (at * float(links.tk_ex[k]))
        rev = int(links.pair_rev[pair])
        rev_on = rev >= 0 and any(tau[links.tk_j[k]] > 0 for k in links.pair_members(rev))
        spared = weaker(float(alpha[x]), float(alpha[y])) and rev_on
        take += 0.0 if spared else min(total, float(alpha[y]))
    return state, goals, protect, backward, forward, take


def select_concurrent(
    scaled: Floats,
    e: Floats,
    theta_now: float,
    theta: float,
    uses: Uses,
    amounts: Sequence[int],
) -> Selection:
    """Run every behavior that can, highest execution value first, as resources allow.

    A behavior is eligible when it is executable (e > 0) and its execution value α·e is at
    or above θ_now. In decreasing order of α·e (ties, within rounding: the first declared),
    each eligible behavior runs if every resource it uses still has the units it needs, which
    it then occupies for the step. Each one that runs has its activation reset to 0; θ_now resets
    to θ when at least one runs, else it decays by 10%.
    """
    value = scaled * e
    eligible = (e > 0.0) & (value >= theta_now)
    activation = scaled.copy()
    free = list(amounts)
    ran: list[int] = []
    for x in highest_first(value, eligible):
        needs = uses[x]
        if all(free[i] >= amount for i, amount in needs):
            for i, amount in needs:
                free[i] -= amount
            ran.append(x)
    if not ran:
        return Selection(activation, None, None, theta_now, theta_now * THETA_DECAY)
    won = tuple(float(scaled[x]) for x in ran)
    activation[ran] = 0.0
    return Selection(activation, ran[0], won[0], theta_now, theta, tuple(ran), won)


def resource_uses(uses: Sequence[Mapping[str, int]], resources: Mapping[str, int]) -> Uses:
    """Each behavior's uses as (resource index, amount) pairs, in the order of ``resources``."""
    index = {name: i for i, name in enumerate(resources)}
    return [tuple((index[r], amount) for r, amount in use.items()) for use in uses]
