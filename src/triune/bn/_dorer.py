"""One decision of Dorer's extended behavior network as his ``kdo.ebn`` computes it.

``kdo.ebn`` (package ``kdolib`` of magmaOffenburg's release) keeps, for every behavior and
every goal, the activation the behavior has from that goal: the strongest (by magnitude) of

- its goal links: γ · importance · relevance · expectation for an effect that is the goal,
  −δ · importance · relevance · expectation for an effect that is its negation;
- its successor links: γ · (1 − τ(p)) · a_y,g · expectation, for each behavior y with a
  precondition p that an effect of it makes true;
- its conflictor links: −δ · τ(p) · a_y,g · expectation, for each y with a precondition p
  that an effect of it makes false.

Behaviors are updated one after another in declaration order, each reading the per-goal
activations of those before it as already updated (in place). A behavior's activation is
then β · its last activation + the sum of its per-goal activations (all behaviors at once).
There is no state link, no forward link and no normalization, and nothing is reset after a
behavior runs.

A decision spreads, then runs every behavior it can, highest α·e first (e: the product of
its preconditions' truth values): one whose α·e is below 0.01 does not run; one that uses
resources runs only if α·e reaches each resource's threshold and enough units are free.
Each resource a behavior asked for has its threshold lowered by Δθ (not below 10⁻⁵) after
the round; a resource that was used gets θ and all its units back at the next round. With
nothing run, the decision spreads again, up to 10 times.

Comparisons are exact, as kdo's are; ties in the order of running go to the first declared.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum

import numpy as np

from triune.bn._links import Floats, Links
from triune.bn._modes import Uses
from triune.bn._truth import literal, truth_of

SPREADS = 10
"""How many times one decision spreads at most (kdo's ``EXECUTION_TRIES``)."""
LEAST_ACTIVITY = 0.01
"""A behavior whose α·e is below this never runs."""
LOWEST_THRESHOLD = 0.00001
"""A resource's threshold is never lowered below this."""
DORER_DEFAULTS = {"gamma": 0.8, "delta": 0.7, "beta": 0.5, "theta": 0.8, "theta_reduction": 0.1}
"""kdo's ``INetworkConstants`` defaults."""


class LinkKind(Enum):
    """A kind of kdo link: how its value for a goal is made, and the term it is reported under.

    A goal link is γ · strength · ex and a protected goal link −δ · strength · ex, ``weight``
    being the goal's strength; a successor link γ · (1 − τ) · a · ex and a conflictor link
    −δ · τ · a · ex, ``weight`` being the other behavior's activation a for the goal and τ the
    truth of the precondition it goes through.
    """

    GOAL = ("goals", False, False)
    PROTECTED = ("protect", False, True)
    SUCCESSOR = ("backward", True, False)
    CONFLICTOR = ("take", True, True)

    def __init__(self, term: str, from_behavior: bool, inhibits: bool) -> None:
        self.term = term
        """The step's term its energy is reported under (protect and take as magnitudes)."""
        self.from_behavior = from_behavior
        """Whether it reads another behavior (else a goal)."""
        self.inhibits = inhibits
        """Whether its value is negative (δ) rather than positive (γ)."""

    def energy(self, p: DorerParameters, weight: float, expectation: float, tau: float) -> float:
        """The link's value for one goal (kdo's products, in kdo's order)."""
        if self.from_behavior:
            if self.inhibits:
                return -p.delta * tau * weight * expectation
            return p.gamma * (1.0 - tau) * weight * expectation
        if self.inhibits:
            return -p.delta * weight * expectation
        return p.gamma * weight * expectation

    @classmethod
    def between(cls, from_behavior: bool, same: bool) -> LinkKind:
        """The kind an effect's link is: to its own proposition (``same``) or its negation."""
        if from_behavior:
            return cls.SUCCESSOR if same else cls.CONFLICTOR
        return cls.GOAL if same else cls.PROTECTED


@dataclass(frozen=True)
class Link:
    """One link of a behavior: from a goal, or from another behavior through a precondition.

    ``other`` is the goal's index or the behavior whose per-goal activations the link reads;
    ``proposition`` the goal or the precondition it goes through; ``expectation`` the
    behavior's effect's.
    """

    kind: LinkKind
    other: int
    proposition: str
    expectation: float


@dataclass(frozen=True, eq=False)
class DorerNetwork:
    """The links of every behavior in kdo's order, and each behavior's preconditions."""

    goals: tuple[str, ...]
    goal_links: tuple[tuple[Link, ...], ...]
    behavior_links: tuple[tuple[Link, ...], ...]
    preconditions: tuple[tuple[str, ...], ...]


def _effects(links: Links, x: int) -> list[tuple[str, bool, float]]:
    """Behavior x's effects as (proposition, negated, expectation): adds, then deletes."""
    props = links.propositions
    out = []
    for k in links.incoming("add", x):
        base, negated = literal(props[int(links.add_p[k])])
        out.append((base, negated, float(links.add_ex[k])))
    for k in links.incoming("del", x):
        base, negated = literal(props[int(links.del_p[k])])
        out.append((base, not negated, float(links.del_ex[k])))
    return out


def _goal_links(effects: list[tuple[str, bool, float]], goals: Sequence[str]) -> tuple[Link, ...]:
    """Goal by goal, effect by effect: a goal link to the goal, a protected one to its negation."""
    out = []
    for i, goal in enumerate(goals):
        base, negated = literal(goal)
        for e_base, e_negated, ex in effects:
            if e_base == base:
                out.append(Link(LinkKind.between(False, e_negated == negated), i, goal, ex))
    return tuple(out)


def dorer_network(links: Links, goals: Sequence[str]) -> DorerNetwork:
    """The links kdo builds for ``links``' behaviors and ``goals``, in the order it builds them.

    A behavior's links from others are made as the behaviors join in declaration order: from
    each behavior declared before it, its own effect by effect and that one's precondition by
    precondition; from each declared after it, precondition by precondition and effect by
    effect.
    """
    props = links.propositions
    pre = [
        [props[int(links.hard_p[k])] for k in np.flatnonzero(links.hard_b == x)]
        for x in range(links.n)
    ]
    effects = [_effects(links, x) for x in range(links.n)]
    behavior_links = []
    for x in range(links.n):
        own = []
        for y in range(links.n):
            if y == x:
                continue
            pairs = (
                [(e, p) for e in effects[x] for p in pre[y]]
                if y < x
                else [(e, p) for p in pre[y] for e in effects[x]]
            )
            for (e_base, e_negated, ex), p in pairs:
                p_base, p_negated = literal(p)
                if e_base == p_base:
                    own.append(Link(LinkKind.between(True, e_negated == p_negated), y, p, ex))
        behavior_links.append(tuple(own))
    return DorerNetwork(
        tuple(goals),
        tuple(_goal_links(effects[x], goals) for x in range(links.n)),
        tuple(behavior_links),
        tuple(tuple(p) for p in pre),
    )


@dataclass(frozen=True)
class DorerParameters:
    """γ, δ, β, θ and Δθ, as a decision reads them."""

    gamma: float
    delta: float
    beta: float
    theta: float
    theta_reduction: float


@dataclass(frozen=True, eq=False)
class DorerInputs:
    """What a decision reads: the links, truth values, goal strengths, executability."""

    network: DorerNetwork
    truth: Mapping[str, float]
    strengths: tuple[float, ...]
    executability: Floats
    parameters: DorerParameters


def executability(network: DorerNetwork, truth: Mapping[str, float]) -> Floats:
    """e_x: the product of x's preconditions' truth values (1 with none)."""
    out = np.ones(len(network.preconditions))
    for x, pre in enumerate(network.preconditions):
        value = 1.0
        for p in pre:
            value *= truth_of(p, truth)
        out[x] = value
    return out


Tracks = tuple[tuple[float, ...], ...]
"""Per behavior, its activation from each goal (in the order of ``DorerNetwork.goals``)."""


@dataclass(frozen=True)
class Winner:
    """The strongest link of a behavior for a goal: its value, and the link (``None``: none)."""

    value: float
    link: Link | None


def spread(inputs: DorerInputs, tracks: Tracks) -> tuple[Tracks, list[list[Winner]]]:
    """One spreading: every behavior's per-goal activations, in place in declaration order."""
    network, p = inputs.network, inputs.parameters
    current = [list(t) for t in tracks]
    winners: list[list[Winner]] = []
    for x in range(len(current)):
        best = [Winner(0.0, None) for _ in network.goals]
        for link in network.goal_links[x]:
            value = link.kind.energy(p, inputs.strengths[link.other], link.expectation, 1.0)
            if abs(value) > abs(best[link.other].value):
                best[link.other] = Winner(value, link)
        for link in network.behavior_links[x]:
            tau = truth_of(link.proposition, inputs.truth)
            for i in range(len(network.goals)):
                value = link.kind.energy(p, current[link.other][i], link.expectation, tau)
                if abs(value) > abs(best[i].value):
                    best[i] = Winner(value, link)
        current[x] = [w.value for w in best]
        winners.append(best)
    return tuple(tuple(t) for t in current), winners


def split(winners: Sequence[Winner]) -> tuple[float, float, float, float, float, float]:
    """A behavior's per-goal winners as (state, goals, protect, backward, forward, take).

    Protect and take are the magnitudes of the negative links' values; state and forward
    are 0 (kdo has neither link).
    """
    sums = dict.fromkeys(("goals", "protect", "backward", "take"), 0.0)
    for w in winners:
        if w.link is not None:
            kind = w.link.kind
            sums[kind.term] += -w.value if kind.inhibits else w.value
    return 0.0, sums["goals"], sums["protect"], sums["backward"], 0.0, sums["take"]


def main_activation(beta: float, previous: float, terms: Sequence[float]) -> float:
    """β · the last activation + the per-goal activations (goals − protect + backward − take)."""
    _, goals, protect, backward, _, take = terms
    return beta * previous + goals - protect + backward - take


@dataclass(frozen=True)
class DorerCarry:
    """What a decision hands the next: per-goal activations and the resources' state.

    Attributes:
        goals: The goals the tracks are for, in order.
        tracks: Each behavior's activation from each goal.
        thresholds: Each resource's threshold.
        used: Whether each resource was used in the last round (its threshold and units come
            back at the next).
        spreads: The decision's spreadings: the activations after each, and who ran then.
    """

    goals: tuple[str, ...]
    tracks: Tracks
    thresholds: tuple[float, ...]
    used: tuple[bool, ...]
    spreads: tuple[tuple[tuple[float, ...], tuple[int, ...]], ...] = ()


def tracks_for(carry: DorerCarry | None, goals: Sequence[str], n: int) -> Tracks:
    """The carried per-goal activations for ``goals`` (0 for a goal new since)."""
    if carry is None:
        return tuple((0.0,) * len(goals) for _ in range(n))
    at = {g: i for i, g in enumerate(carry.goals)}
    return tuple(tuple(carry.tracks[x][at[g]] if g in at else 0.0 for g in goals) for x in range(n))


def first_spread(
    inputs: DorerInputs, carry: DorerCarry | None
) -> tuple[Tracks, list[list[Winner]]]:
    """A decision's first spreading, from the per-goal activations the last one left."""
    n = len(inputs.network.preconditions)
    return spread(inputs, tracks_for(carry, inputs.network.goals, n))


@dataclass
class Resources:
    """The resources' thresholds and use across the rounds of a decision."""

    thresholds: list[float]
    used: list[bool]
    amounts: Sequence[int]
    parameters: DorerParameters

    def run(self, value: Floats, uses: Uses) -> tuple[int, ...]:
        """Reset the used resources, run every behavior that can, lower the asked thresholds."""
        for r, was_used in enumerate(self.used):
            if was_used:
                self.thresholds[r] = self.parameters.theta
        free = list(self.amounts)
        self.used = [False] * len(free)
        asked = [False] * len(free)
        ran = []
        for x in sorted(range(value.size), key=lambda k: -value[k]):
            activity = float(value[x])
            if activity < LEAST_ACTIVITY:
                continue
            runs = True
            for r, amount in uses[x]:
                asked[r] = True
                if activity < self.thresholds[r] or amount > free[r]:
                    runs = False
                    break
            if runs:
                ran.append(x)
                for r, amount in uses[x]:
                    free[r] -= amount
                    self.used[r] = self.used[r] or amount > 0
        reduction = self.parameters.theta_reduction
        for r, was_asked in enumerate(asked):
            if was_asked:
                self.thresholds[r] = max(self.thresholds[r] - reduction, LOWEST_THRESHOLD)
        return tuple(ran)


def decide(
    first: Floats,
    inputs: DorerInputs,
    carry: DorerCarry | None,
    uses: Uses,
    amounts: Sequence[int],
) -> tuple[Floats, DorerCarry]:
    """Run the rounds of a decision from the first spreading's activations ``first``.

    Returns the activations after the last spreading, and what the decision hands the next
    (its spreadings, each with who ran after it, among it).
    """
    p = inputs.parameters
    resources = Resources(
        list(carry.thresholds) if carry is not None else [p.theta] * len(amounts),
        list(carry.used) if carry is not None else [False] * len(amounts),
        amounts,
        p,
    )
    tracks, _ = first_spread(inputs, carry)
    activation = np.asarray(first, dtype=np.float64).copy()
    spreads = []
    for tries in range(SPREADS):
        if tries:
            tracks, winners = spread(inputs, tracks)
            activation = np.asarray(
                [
                    main_activation(p.beta, float(activation[x]), split(winners[x]))
                    for x in range(activation.size)
                ],
                dtype=np.float64,
            )
        ran = resources.run(activation * inputs.executability, uses)
        spreads.append((tuple(activation.tolist()), ran))
        if ran:
            break
    handed = DorerCarry(
        inputs.network.goals,
        tracks,
        tuple(resources.thresholds),
        tuple(resources.used),
        tuple(spreads),
    )
    return activation, handed
