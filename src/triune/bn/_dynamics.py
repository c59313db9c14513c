"""One step's dynamics over a network's links: the terms, the normalization, the selection.

Every term of a step (thesis Expressions 4.3-4.8, as corrected in ``docs/bn.md``) is a
few ``numpy.bincount`` scatters over the compiled links. The same links, filtered by
target behavior, give each behavior's terms one by one (:func:`behavior_terms`), adding
the same values in the same order as the vectorized step: the codelet binding relies on
this to match the engine bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, overload

import numpy as np

from triune.bn._links import Bools, Floats, Links, scatter

THETA_DECAY = 0.9
"""θ_now is lowered by 10% in each step where no behavior is selected (thesis 4.3.1)."""

TIE_TOLERANCE = 1e-12
"""Relative tolerance of the comparison α_x < α_y in the take rule (Expression 4.8)."""


@overload
def weaker(alpha_x: float, alpha_y: float) -> bool: ...


@overload
def weaker(alpha_x: Floats, alpha_y: Floats) -> Bools: ...


def weaker(alpha_x: Floats | float, alpha_y: Floats | float) -> Bools | bool:
    """Whether α_x < α_y by more than rounding: α_x < α_y − 1e-12 · max(1, |α_y|).

    Sums of the same terms added in another order differ in the last digits;
    activations equal to within the tolerance count as equal, so the conflict is
    taken rather than spared. Works on numbers and on arrays alike.
    """
    if isinstance(alpha_x, float) and isinstance(alpha_y, float):
        return alpha_x < alpha_y - TIE_TOLERANCE * max(1.0, abs(alpha_y))
    result: Bools = np.asarray(alpha_x) < np.asarray(alpha_y) - TIE_TOLERANCE * np.maximum(
        1.0, np.abs(alpha_y)
    )
    return result


@dataclass(frozen=True)
class Terms:
    """Every term of one step, per behavior (arrays in declaration order).

    ``raw = previous + state + goals − protect + backward + forward − take``;
    ``clamped = max(raw, 0)``; ``scaled = clamped · scale``, where ``scale`` is
    ``n·π / Σ clamped`` when that sum exceeds n·π, else 1. An extended step also
    keeps each behavior's ``executability`` (the product of its preconditions' truth
    values); ``executable`` is then whether it is above 0.
    """

    previous: Floats
    executable: Bools
    state: Floats
    goals: Floats
    protect: Floats
    backward: Floats
    forward: Floats
    take: Floats
    raw: Floats
    clamped: Floats
    scale: float
    scaled: Floats
    executability: Floats | None = None


@dataclass(frozen=True, eq=False)
class StateTerms:
    """What a step computes from the world state S(t) alone, for as long as it holds.

    Each link's weight is multiplied by whether it is on (1 or 0) before the activations
    are: ``α · (w · on)`` is ``(α · w) · on`` to the bit for any finite α, so a step from
    these gives the same numbers as one that computes them anew.
    """

    executable: Bools
    state: Floats
    backward_weights: Floats
    forward_weights: Floats
    take_weights: Floats
    rev_on: Bools


def state_terms(links: Links, s: Bools) -> StateTerms:
    """The terms of a step that depend on the truth vector ``s`` of S(t) alone."""
    n = links.n
    executable = links.executable(s)
    sf = s.astype(np.float64)
    state = scatter(links.pre_b, links.w_state * sf[links.pre_p], n)
    bw_on = ~executable[links.bw_x] & ~s[links.bw_j]
    fw_on = executable[links.fw_x] & ~s[links.fw_j]
    pairs = links.pair_x.size
    take_weights = links.tk_w * sf[links.tk_j]
    pair_on = scatter(links.tk_pair, sf[links.tk_j], pairs) > 0
    rev = links.pair_rev
    rev_on = np.where(rev >= 0, pair_on[np.maximum(rev, 0)], False) if pairs else pair_on
    return StateTerms(
        executable, state, links.bw_w * bw_on, links.fw_w * fw_on, take_weights, rev_on
    )


def step_terms(
    links: Links,
    alpha: Floats,
    s: Bools,
    g: Bools | Floats,
    r: Bools,
    fixed: StateTerms | None = None,
) -> Terms:
    """Compute every term of a step from the previous activations ``alpha``.

    Args:
        links: The compiled network.
        alpha: Activations at t−1.
        s: Truth vector of S(t) over ``links.propositions``.
        g: G(t), the current goals, as a vector (as floats when a learner's advice adds
            to them).
        r: R(t) = P ∩ S(t), as a vector.
        fixed: :func:`state_terms` of ``links`` and ``s``, when kept from an earlier step
            in the same state (else computed here).
    """
    n = links.n
    fixed = fixed if fixed is not None else state_terms(links, s)
    goals = scatter(links.add_b, links.w_goal * g[links.add_p], n)
    protect = scatter(links.del_b, links.w_protect * r[links.del_p], n)
    backward = scatter(links.bw_y, alpha[links.bw_x] * fixed.backward_weights, n)
    forward = scatter(links.fw_y, alpha[links.fw_x] * fixed.forward_weights, n)
    take = _take(links, alpha, fixed)
    raw = alpha + fixed.state + goals - protect + backward + forward - take
    clamped, scale, scaled = normalize(raw, links.parameters.pi)
    return Terms(
        alpha,
        fixed.executable,
        fixed.state,
        goals,
        protect,
        backward,
        forward,
        take,
        raw,
        clamped,
        scale,
        scaled,
    )


def normalize(raw: Floats, pi: float) -> tuple[Floats, float, Floats]:
    """Clamp at zero, then scale down so that the total is at most n·π (Expression 4.9).

    Returns the clamped activations, the scale factor (1 when no scaling was
    needed) and the scaled activations.
    """
    clamped = np.maximum(raw, 0.0)
    total = float(clamped.sum())
    ceiling = raw.size * pi
    scale = ceiling / total if total > ceiling else 1.0
    scaled = clamped * scale if scale != 1.0 else clamped.copy()
    return clamped, scale, scaled


def _take(links: Links, alpha: Floats, fixed: StateTerms) -> Floats:
    n, pairs = links.n, links.pair_x.size
    if pairs == 0:
        return np.zeros(n)
    link_value = alpha[links.pair_x[links.tk_pair]] * fixed.take_weights
    pair_sum = scatter(links.tk_pair, link_value, pairs)
    spared = weaker(alpha[links.pair_x], alpha[links.pair_y]) & fixed.rev_on
    taken = np.where(spared, 0.0, np.minimum(pair_sum, alpha[links.pair_y]))
    return scatter(links.pair_y, taken, n)


def behavior_terms(
    links: Links,
    y: int,
    alpha: Floats,
    s: Bools,
    g: Bools | Floats,
    r: Bools,
    executable: Bools,
) -> tuple[float, float, float, float, float, float]:
    """Behavior ``y``'s state, goals, protect, backward, forward and take terms, one by one.

    The same values as :func:`step_terms` gives for ``y``, to the last bit: the
    same links are added in the same order.
    """
    state = 0.0
    for k in links.incoming("pre", y):
        state += float(links.w_state[k]) * float(s[links.pre_p[k]])
    goals = 0.0
    for k in links.incoming("add", y):
        goals += float(links.w_goal[k]) * float(g[links.add_p[k]])
    protect = 0.0
    for k in links.incoming("del", y):
        protect += float(links.w_protect[k]) * float(r[links.del_p[k]])
    backward = 0.0
    for k in links.incoming("bw", y):
        x, j = links.bw_x[k], links.bw_j[k]
        on = (not executable[x]) and not s[j]
        backward += float(alpha[x]) * float(links.bw_w[k]) * float(on)
    forward = 0.0
    for k in links.incoming("fw", y):
        x, j = links.fw_x[k], links.fw_j[k]
        on = bool(executable[x]) and not s[j]
        forward += float(alpha[x]) * float(links.fw_w[k]) * float(on)
    take = 0.0
    for pair in links.incoming("pair", y):
        x = links.pair_x[pair]
        total = 0.0
        for k in links.pair_members(int(pair)):
            total += float(alpha[x]) * float(links.tk_w[k]) * float(s[links.tk_j[k]])
        rev = links.pair_rev[pair]
        rev_on = rev >= 0 and _pair_on(links, int(rev), s)
        spared = weaker(float(alpha[x]), float(alpha[y])) and rev_on
        take += 0.0 if spared else min(total, float(alpha[y]))
    return state, goals, protect, backward, forward, take


def _pair_on(links: Links, pair: int, s: Bools) -> bool:
    return any(bool(s[links.tk_j[k]]) for k in links.pair_members(pair))


@dataclass(frozen=True)
class Selection:
    """The outcome of Expression 4.10 for one step (or of an extended step's selection).

    ``ran`` lists every behavior that became active, in the order taken (at most one in
    the spBN), and ``ran_activations`` their activations when they did; ``selected`` is
    the first of them. ``carry`` is what a mode that carries state from step to step hands
    the next step (``None`` for the others).
    """

    activation: Floats
    selected: int | None
    selected_activation: float | None
    theta_before: float
    theta_after: float
    ran: tuple[int, ...] = ()
    ran_activations: tuple[float, ...] = ()
    carry: Any = None


def highest_first(values: Floats, among: Bools) -> list[int]:
    """The indexes ``among`` holds, highest value first; values within rounding, first declared.

    Values equal to within the take rule's tolerance (:func:`weaker`) count as equal: sums of
    the same terms added in another order must not decide which comes first.
    """
    order = np.flatnonzero(among)[np.argsort(-values[among], kind="stable")].tolist()
    out: list[int] = []
    start = 0
    while start < len(order):
        top = float(values[order[start]])
        end = start + 1
        while end < len(order) and not weaker(float(values[order[end]]), top):
            end += 1
        out.extend(sorted(order[start:end]))
        start = end
    return out


def select(scaled: Floats, executable: Bools, theta_now: float, theta: float) -> Selection:
    """Pick the active behavior (Expression 4.10): executable, at or above θ_now, the highest.

    Activations equal to within rounding (the take rule's tolerance) are ties, and ties go to
    the first declared. The winner's activation is reset to 0 and θ_now to θ; with no winner
    θ_now decays by 10%.
    """
    eligible = executable & (scaled >= theta_now)
    activation = scaled.copy()
    if not eligible.any():
        return Selection(activation, None, None, theta_now, theta_now * THETA_DECAY)
    top = float(np.max(scaled[eligible]))
    winner = int(np.argmax(eligible & ~weaker(scaled, np.full_like(scaled, top))))
    won = float(scaled[winner])
    activation[winner] = 0.0
    return Selection(activation, winner, won, theta_now, theta, (winner,), (won,))
