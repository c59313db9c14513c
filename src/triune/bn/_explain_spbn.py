"""Why a behavior of the spBN (or Maes' network) was selected or not: its links, one by one."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from triune.bn._contribution import Contribution, goal_note
from triune.bn._dynamics import weaker

if TYPE_CHECKING:
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult


def spbn_explanation(
    network: ExplainedNetwork, result: StepResult, y: int
) -> tuple[list[Contribution], list[str], str]:
    """Behavior ``y``'s contributions, missing preconditions and why it was selected or not."""
    links = network.links
    previous = result.terms.previous
    behavior = result.names[y]
    props = links.propositions
    s = np.asarray([p in result.state for p in props], dtype=bool)
    g = np.asarray([p in result.goals for p in props], dtype=bool)
    r = np.asarray([p in result.protected for p in props], dtype=bool)
    t = result.terms
    executable = t.executable
    names = result.names
    cont: list[Contribution] = []
    kind_of = {
        True: "precondition",
        False: "soft precondition",
    }
    for k in links.incoming("pre", y):
        j = int(links.pre_p[k])
        if s[j]:
            cont.append(
                Contribution(
                    "state",
                    props[j],
                    None,
                    float(links.w_state[k]),
                    f"({kind_of[bool(links.pre_hard[k])]}, true)",
                )
            )
    advice = result.advice or {}
    for k in links.incoming("add", y):
        j = int(links.add_p[k])
        advised = advice.get(props[j], 0.0)
        if g[j] or advised:
            weight = float(g[j]) + advised
            note = goal_note(bool(g[j]), advised)
            cont.append(
                Contribution("goals", props[j], None, float(links.w_goal[k]) * weight, note)
            )
    for k in links.incoming("del", y):
        j = int(links.del_p[k])
        if r[j]:
            cont.append(
                Contribution(
                    "protect", props[j], None, -float(links.w_protect[k]), "(protected goal, true)"
                )
            )
    for k in links.incoming("bw", y):
        x, j = int(links.bw_x[k]), int(links.bw_j[k])
        if not executable[x] and not s[j] and previous[x] > 0:
            cont.append(
                Contribution(
                    "backward",
                    props[j],
                    names[x],
                    float(previous[x] * links.bw_w[k]),
                    f"({names[x]} is not executable and needs it)",
                )
            )
    for k in links.incoming("fw", y):
        x, j = int(links.fw_x[k]), int(links.fw_j[k])
        if executable[x] and not s[j] and previous[x] > 0:
            cont.append(
                Contribution(
                    "forward",
                    props[j],
                    names[x],
                    float(previous[x] * links.fw_w[k]),
                    f"({names[x]} is executable and adds it)",
                )
            )
    for pair in links.incoming("pair", y):
        x = int(links.pair_x[pair])
        members = links.pair_members(int(pair))
        true_props = [props[int(links.tk_j[k])] for k in members if s[int(links.tk_j[k])]]
        if not true_props:
            continue
        amount = sum(float(previous[x] * links.tk_w[k]) for k in members if s[int(links.tk_j[k])])
        rev = int(links.pair_rev[pair])
        rev_on = rev >= 0 and any(s[int(links.tk_j[k])] for k in links.pair_members(rev))
        if weaker(float(previous[x]), float(previous[y])) and rev_on:
            cont.append(
                Contribution(
                    "take",
                    ", ".join(true_props),
                    names[x],
                    0.0,
                    f"(spared: {names[x]} is weaker and {behavior} would undo "
                    f"its precondition too)",
                )
            )
        else:
            capped = min(amount, float(previous[y]))
            note = f"(capped at {behavior}'s activation)" if capped < amount else ""
            cont.append(
                Contribution(
                    "take",
                    ", ".join(true_props),
                    names[x],
                    -capped,
                    f"({names[x]} needs it and {behavior} deletes it) {note}".strip(),
                )
            )
    missing = [q for q in network.behavior(behavior).preconditions if q not in result.state]
    scaled = float(t.scaled[y])
    if result.selected == behavior:
        reason = (
            f"selected: the highest executable behavior at or above θ_now "
            f"({scaled:.6g} ≥ {result.theta_before:.6g}); reset to 0 and θ_now to θ"
        )
    elif not executable[y]:
        reason = f"not selected: not executable (missing {', '.join(missing)})"
    elif scaled < result.theta_before:
        reason = f"not selected: below θ_now ({scaled:.6g} < {result.theta_before:.6g})"
    else:
        winner = result.selected_activation
        tie = " (equal, but declared earlier)" if winner == scaled else ""
        reason = (
            f"not selected: {result.selected} was higher ({winner:.6g} against {scaled:.6g}){tie}"
        )
    return cont, missing, reason
