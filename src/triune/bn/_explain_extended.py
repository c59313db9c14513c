"""Why a behavior of an extended network did or did not run: its links, weighted by truth."""

from __future__ import annotations

from typing import TYPE_CHECKING

from triune.bn._contribution import Contribution
from triune.bn._dynamics import weaker

if TYPE_CHECKING:
    from triune.bn._links import Floats, Links
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult


def extended_explanation(
    network: ExplainedNetwork, result: StepResult, y: int
) -> tuple[list[Contribution], list[str], str]:
    """Behavior ``y``'s contributions, missing preconditions and why it ran or did not."""
    truth = result.truth or {}
    name = result.names[y]
    missing = [q for q in network.behavior(name).preconditions if truth.get(q, 0.0) <= 0]
    return extended_contributions(network, result, y), missing, extended_reason(network, result, y)


def extended_contributions(
    network: ExplainedNetwork, result: StepResult, y: int
) -> list[Contribution]:
    """Every link's share of behavior ``y``'s terms at the step of ``result``."""
    links = network.links
    assert result.truth is not None
    truth = result.truth
    props = links.propositions
    names = result.names
    previous = result.terms.previous
    e = result.terms.executability
    assert e is not None
    tau = [truth.get(p, 0.0) for p in props]
    goals = network.goals
    cont: list[Contribution] = []
    kind_of = {True: "precondition", False: "soft precondition"}
    for k in links.incoming("pre", y):
        j = int(links.pre_p[k])
        if tau[j] > 0:
            amount = float(links.w_state[k]) * tau[j]
            note = f"({kind_of[bool(links.pre_hard[k])]}, truth {tau[j]:.4g})"
            cont.append(Contribution("state", props[j], None, amount, note))
    advice = result.advice or {}
    for k in links.incoming("add", y):
        j = int(links.add_p[k])
        advised = advice.get(props[j], 0.0)
        if props[j] in result.goals or advised:
            is_goal = props[j] in result.goals
            strength = (goals.strength(props[j], truth) if is_goal else 0.0) + advised
            wanted = strength * float(links.add_ex[k]) * (1.0 - tau[j])
            kind = "goal" if not advised else ("goal and advice" if is_goal else "advice")
            note = (
                f"({kind}: strength {strength:.4g} × expectation {float(links.add_ex[k]):.4g} "
                f"× untrue {1.0 - tau[j]:.4g})"
            )
            cont.append(
                Contribution("goals", props[j], None, float(links.w_goal[k]) * wanted, note)
            )
    for k in links.incoming("del", y):
        j = int(links.del_p[k])
        if props[j] in goals.protected and tau[j] > 0:
            stake = goals.strength(props[j], truth) * tau[j]
            amount = -float(links.w_protect[k]) * (stake * float(links.del_ex[k]))
            note = (
                f"(protected goal at stake {stake:.4g} × expectation {float(links.del_ex[k]):.4g})"
            )
            cont.append(Contribution("protect", props[j], None, amount, note))
    for k in links.incoming("bw", y):
        x, j = int(links.bw_x[k]), int(links.bw_j[k])
        on = (1.0 - float(e[x])) * (1.0 - tau[j]) * float(links.bw_ex[k])
        if on > 0 and previous[x] > 0:
            amount = float(previous[x] * links.bw_w[k]) * on
            note = f"({names[x]} needs it: executability {float(e[x]):.4g}, truth {tau[j]:.4g})"
            cont.append(Contribution("backward", props[j], names[x], amount, note))
    for k in links.incoming("fw", y):
        x, j = int(links.fw_x[k]), int(links.fw_j[k])
        on = float(e[x]) * (1.0 - tau[j]) * float(links.fw_ex[k])
        if on > 0 and previous[x] > 0:
            amount = float(previous[x] * links.fw_w[k]) * on
            note = f"({names[x]} adds it: executability {float(e[x]):.4g}, truth {tau[j]:.4g})"
            cont.append(Contribution("forward", props[j], names[x], amount, note))
    cont.extend(_takes(links, previous, tau, names, y))
    return cont


def _takes(
    links: Links, previous: Floats, tau: list[float], names: tuple[str, ...], y: int
) -> list[Contribution]:
    props = links.propositions
    out = []
    for pair in links.incoming("pair", y):
        x = int(links.pair_x[pair])
        members = [k for k in links.pair_members(int(pair)) if tau[int(links.tk_j[k])] > 0]
        if not members:
            continue
        amount = sum(
            float(previous[x] * links.tk_w[k]) * (tau[int(links.tk_j[k])] * float(links.tk_ex[k]))
            for k in members
        )
        which = ", ".join(props[int(links.tk_j[k])] for k in members)
        rev = int(links.pair_rev[pair])
        rev_on = rev >= 0 and any(tau[int(links.tk_j[k])] > 0 for k in links.pair_members(rev))
        if weaker(float(previous[x]), float(previous[y])) and rev_on:
            note = f"(spared: {names[x]} is weaker and {names[y]} would undo its precondition too)"
            out.append(Contribution("take", which, names[x], 0.0, note))
            continue
        capped = min(amount, float(previous[y]))
        note = f"({names[x]} needs it and {names[y]} deletes it)"
        if capped < amount:
            note += f" (capped at {names[y]}'s activation)"
        out.append(Contribution("take", which, names[x], -capped, note))
    return out


def extended_reason(network: ExplainedNetwork, result: StepResult, y: int) -> str:
    """Why behavior ``y`` ran or did not, in the extended selection's terms."""
    name = result.names[y]
    t = result.terms
    e = t.executability
    assert e is not None
    value = float(t.scaled[y]) * float(e[y])
    theta = result.theta_before
    if name in result.ran:
        others = [n for n in result.ran if n != name]
        beside = f"; ran beside {', '.join(others)}" if others else ""
        return (
            f"ran: executable and its execution value α·e = {value:.6g} ≥ θ_now {theta:.6g}, "
            f"and the resources it uses were free{beside}; reset to 0"
        )
    if e[y] <= 0:
        truth = result.truth or {}
        missing = [p for p in network.behavior(name).preconditions if truth.get(p, 0.0) <= 0]
        return f"did not run: not executable (missing {', '.join(missing)})"
    if value < theta:
        return f"did not run: execution value α·e = {value:.6g} < θ_now {theta:.6g}"
    busy = _taken_resources(network, result, name)
    return f"did not run: the resources it uses were taken ({busy})"


def _taken_resources(network: ExplainedNetwork, result: StepResult, name: str) -> str:
    used: dict[str, int] = {}
    for other in result.ran:
        for resource, amount in network.behavior(other).uses:
            used[resource] = used.get(resource, 0) + amount
    parts = []
    for resource, amount in network.behavior(name).uses:
        free = network.resources[resource] - used.get(resource, 0)
        if free < amount:
            takers = [o for o in result.ran if dict(network.behavior(o).uses).get(resource)]
            parts.append(
                f"{resource}: needs {amount}, {free} of {network.resources[resource]} left "
                f"after {', '.join(takers)}"
            )
    return "; ".join(parts)
