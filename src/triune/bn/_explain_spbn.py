"""Why a behavior of the spBN (or Maes' network) was selected or not: its links, one by one."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from triune.bn._contribution import Contribution, goal_note
from triune.bn._dynamics import weaker
from triune.bn._links import Bools, Floats, Links

if TYPE_CHECKING:
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult

KIND_OF = {True: "precondition", False: "soft precondition"}


@dataclass(frozen=True)
class _Step:
    """What the step of ``result`` saw, over the links' propositions, for one behavior ``y``."""

    links: Links
    result: StepResult
    y: int
    s: Bools
    g: Bools
    r: Bools

    @property
    def previous(self) -> Floats:
        return self.result.terms.previous


def spbn_explanation(
    network: ExplainedNetwork, result: StepResult, y: int
) -> tuple[list[Contribution], list[str], str]:
    """Behavior ``y``'s contributions, missing preconditions and why it was selected or not."""
    links = network.links
    props = links.propositions
    step = _Step(
        links,
        result,
        y,
        np.asarray([p in result.state for p in props], dtype=bool),
        np.asarray([p in result.goals for p in props], dtype=bool),
        np.asarray([p in result.protected for p in props], dtype=bool),
    )
    contributions = [*_own(step), *_spread(step), *_takes(step)]
    behavior = result.names[y]
    missing = [q for q in network.behavior(behavior).preconditions if q not in result.state]
    return contributions, missing, _reason(result, y, missing)


def _own(step: _Step) -> list[Contribution]:
    """The links of the behavior's own: its true preconditions, its goals, its protected goals."""
    links, y, props = step.links, step.y, step.links.propositions
    out: list[Contribution] = []
    for k in links.incoming("pre", y):
        j = int(links.pre_p[k])
        if step.s[j]:
            note = f"({KIND_OF[bool(links.pre_hard[k])]}, true)"
            out.append(Contribution("state", props[j], None, float(links.w_state[k]), note))
    advice = step.result.advice or {}
    for k in links.incoming("add", y):
        j = int(links.add_p[k])
        advised = advice.get(props[j], 0.0)
        if step.g[j] or advised:
            weight = float(step.g[j]) + advised
            note = goal_note(bool(step.g[j]), advised)
            out.append(Contribution("goals", props[j], None, float(links.w_goal[k]) * weight, note))
    for k in links.incoming("del", y):
        j = int(links.del_p[k])
        if step.r[j]:
            amount = -float(links.w_protect[k])
            out.append(Contribution("protect", props[j], None, amount, "(protected goal, true)"))
    return out


def _spread(step: _Step) -> list[Contribution]:
    """The energy others spread to it: backward from successors, forward from predecessors."""
    links, y, props = step.links, step.y, step.links.propositions
    executable, names, previous = step.result.terms.executable, step.result.names, step.previous
    out: list[Contribution] = []
    for k in links.incoming("bw", y):
        x, j = int(links.bw_x[k]), int(links.bw_j[k])
        if not executable[x] and not step.s[j] and previous[x] > 0:
            amount = float(previous[x] * links.bw_w[k])
            note = f"({names[x]} is not executable and needs it)"
            out.append(Contribution("backward", props[j], names[x], amount, note))
    for k in links.incoming("fw", y):
        x, j = int(links.fw_x[k]), int(links.fw_j[k])
        if executable[x] and not step.s[j] and previous[x] > 0:
            amount = float(previous[x] * links.fw_w[k])
            note = f"({names[x]} is executable and adds it)"
            out.append(Contribution("forward", props[j], names[x], amount, note))
    return out


def _takes(step: _Step) -> list[Contribution]:
    """What conflicters take from it, pair by pair (or spare, when it would undo theirs too)."""
    links, y, props, s = step.links, step.y, step.links.propositions, step.s
    names, previous = step.result.names, step.previous
    behavior = names[y]
    out: list[Contribution] = []
    for pair in links.incoming("pair", y):
        x = int(links.pair_x[pair])
        members = links.pair_members(int(pair))
        true_props = [props[int(links.tk_j[k])] for k in members if s[int(links.tk_j[k])]]
        if not true_props:
            continue
        amount = sum(float(previous[x] * links.tk_w[k]) for k in members if s[int(links.tk_j[k])])
        rev = int(links.pair_rev[pair])
        rev_on = rev >= 0 and any(s[int(links.tk_j[k])] for k in links.pair_members(rev))
        which = ", ".join(true_props)
        if weaker(float(previous[x]), float(previous[y])) and rev_on:
            note = f"(spared: {names[x]} is weaker and {behavior} would undo its precondition too)"
            out.append(Contribution("take", which, names[x], 0.0, note))
        else:
            capped = min(amount, float(previous[y]))
            capping = f"(capped at {behavior}'s activation)" if capped < amount else ""
            note = f"({names[x]} needs it and {behavior} deletes it) {capping}".strip()
            out.append(Contribution("take", which, names[x], -capped, note))
    return out


def _reason(result: StepResult, y: int, missing: list[str]) -> str:
    """Why behavior ``y`` was selected, or not."""
    scaled = float(result.terms.scaled[y])
    if result.selected == result.names[y]:
        return (
            f"selected: the highest executable behavior at or above θ_now "
            f"({scaled:.6g} ≥ {result.theta_before:.6g}); reset to 0 and θ_now to θ"
        )
    if not result.terms.executable[y]:
        return f"not selected: not executable (missing {', '.join(missing)})"
    if scaled < result.theta_before:
        return f"not selected: below θ_now ({scaled:.6g} < {result.theta_before:.6g})"
    winner = result.selected_activation
    tie = " (equal, but declared earlier)" if winner == scaled else ""
    return f"not selected: {result.selected} was higher ({winner:.6g} against {scaled:.6g}){tie}"
