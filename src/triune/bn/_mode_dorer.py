"""Dorer's extended behavior network as ``kdo.ebn`` computes it (``dorer``).

One step is one of kdo's decisions: up to ten spreadings, each followed by a round of running
every behavior that can. The rules are in :mod:`triune.bn._dorer` and ``docs/bn.md``. The
step's terms are those of its first spreading (a behavior's strongest link for each goal,
under the term of its kind); its activations are those after the last one.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from triune.bn._carried import CarriesInSelection
from triune.bn._contribution import Contribution
from triune.bn._dorer import (
    DORER_DEFAULTS,
    DorerInputs,
    DorerParameters,
    decide,
    dorer_network,
    executability,
    first_spread,
    main_activation,
    split,
)
from triune.bn._dynamics import Selection, Terms
from triune.bn._goals import Goals
from triune.bn._links import Floats, Links
from triune.bn._mode_extended import GradedWorld
from triune.bn._modes import BehaviorTerms, FileSyntax, NetworkMode, Uses, register_mode
from triune.bn._truth import truth_of

if TYPE_CHECKING:
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult


def _parameters(links: Links) -> DorerParameters:
    p: Any = links.parameters
    return DorerParameters(p.gamma, p.delta, p.beta, p.theta, p.theta_reduction)


class DorerMode(CarriesInSelection, GradedWorld, NetworkMode):
    """Dorer's extended behavior network, as his ``kdo.ebn`` steps it."""

    name: ClassVar[str] = "dorer"
    soft_preconditions: ClassVar[bool] = False
    syntax: ClassVar[FileSyntax] = FileSyntax(
        parameters=("gamma", "delta", "beta", "theta", "theta_reduction"),
        truth_values=True,
        resources=True,
        expectations=True,
        goal_strengths=True,
        negations=True,
    )
    defaults: ClassVar[Mapping[str, float]] = DORER_DEFAULTS
    normalizes: ClassVar[bool] = False

    def inertia(self, parameters: Any) -> float:
        return float(parameters.beta)

    def drop_achieved(self, goals: Goals, truth: Mapping[str, float]) -> list[str]:
        return goals.drop_achieved([p for p in goals.once_only if truth_of(p, truth) >= 1.0])

    def inputs(
        self,
        links: Links,
        truth: Mapping[str, float],
        goals: Goals,
        advice: Mapping[str, float],
        kept: Any = None,
    ) -> DorerInputs:
        achieved = {g for g in goals.once_only if truth_of(g, truth) >= 1.0}
        current = goals.permanent | (goals.once_only - achieved) | goals.protected
        wanted = sorted(current | set(advice))
        if isinstance(kept, DorerInputs) and kept.network.goals == tuple(wanted):
            network, e = kept.network, kept.executability
        else:
            network = dorer_network(links, wanted)
            e = executability(network, truth)
        strengths = tuple(
            (goals.strength(g, truth) if g in current else 0.0) + advice.get(g, 0.0) for g in wanted
        )
        return DorerInputs(network, dict(truth), strengths, e, _parameters(links))

    def terms(self, links: Links, alpha: Floats, inputs: Any, carry: Any = None) -> Terms:
        _, winners = first_spread(inputs, carry)
        rows = [split(w) for w in winners]
        beta = inputs.parameters.beta
        raw = np.asarray(
            [main_activation(beta, float(alpha[x]), rows[x]) for x in range(links.n)],
            dtype=np.float64,
        )
        columns = np.asarray(rows, dtype=np.float64).reshape(links.n, 6).T
        state, goals, protect, backward, forward, take = (c.copy() for c in columns)
        e = inputs.executability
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
            raw.copy(),
            1.0,
            raw.copy(),
            executability=e,
        )

    def behavior_terms(
        self, links: Links, y: int, alpha: Floats, inputs: Any, carry: Any = None
    ) -> BehaviorTerms:
        return split(first_spread(inputs, carry)[1][y])

    def proposal(self, alpha_y: float, terms: BehaviorTerms, inputs: Any) -> float:
        return main_activation(inputs.parameters.beta, alpha_y, terms)

    def settle(self, raw: Floats, alpha: Floats, carry: Any, pi: float) -> Floats:
        return raw.copy()

    def select(
        self,
        scaled: Floats,
        inputs: Any,
        theta_now: float,
        theta: float,
        uses: Uses,
        amounts: Sequence[int],
        carry: Any = None,
        raw: Floats | None = None,
    ) -> Selection:
        activation, handed = decide(scaled, inputs, carry, uses, amounts)
        ran = handed.spreads[-1][1]
        before = min(carry.thresholds) if carry is not None and carry.thresholds else theta
        after = min(handed.thresholds) if handed.thresholds else theta
        won = tuple(float(activation[x]) for x in ran)
        first = ran[0] if ran else None
        return Selection(
            activation, first, won[0] if won else None, before, after, ran, won, handed
        )

    def explain(
        self, network: ExplainedNetwork, result: StepResult, y: int
    ) -> tuple[list[Contribution], list[str], str]:
        inputs = result.inputs
        _, winners = first_spread(inputs, result.carried)
        names = result.names
        shares = []
        for i, w in enumerate(winners[y]):
            if w.link is not None:
                source = names[w.link.other] if w.link.kind.from_behavior else None
                note = f"(its strongest link for the goal {inputs.network.goals[i]})"
                shares.append(
                    Contribution(w.link.kind.term, w.link.proposition, source, w.value, note)
                )
        behavior = network.behavior(names[y])
        missing = [q for q in behavior.preconditions if truth_of(q, inputs.truth) == 0.0]
        return shares, missing, _reason(result, y)

    def describe(self) -> str:
        return "dorer"


def _reason(result: StepResult, y: int) -> str:
    """Each spreading's activation of behavior y, α·e, and who ran after it."""
    e = float(result.inputs.executability[y])
    parts = []
    for k, (activation, ran) in enumerate(result.carry.spreads, 1):
        who = ", ".join(result.names[x] for x in ran) or "nothing"
        value = activation[y]
        parts.append(f"spread {k}: α = {value:.6g}, α·e = {value * e:.6g}; ran: {who}")
    verdict = "ran" if result.names[y] in result.ran else "did not run"
    return f"{verdict} ({'; '.join(parts)})"


DORER = register_mode(DorerMode())
"""Dorer's network as kdo.ebn computes it."""
