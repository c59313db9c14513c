"""Dorer's extended network (``extended``): truth values, goal strengths, resources, concurrency.

The step's equations are in :mod:`triune.bn._extended` and ``docs/bn.md``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from triune._limits import brief
from triune.bn._advice import with_advice
from triune.bn._dynamics import Selection, Terms
from triune.bn._explain_extended import extended_explanation
from triune.bn._extended import (
    executability,
    extended_behavior_terms,
    extended_terms,
    goal_vectors,
    select_concurrent,
    truth_vector,
)
from triune.bn._goals import Goals
from triune.bn._links import Floats, Links
from triune.bn._modes import (
    BehaviorTerms,
    FileSyntax,
    NetworkMode,
    StateValue,
    Uses,
    register_mode,
)
from triune.bn._truth import truth_of, truth_values
from triune.errors import ValidationError

if TYPE_CHECKING:
    from triune.bn._behavior import Behavior
    from triune.bn._contribution import Contribution
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult


@dataclass(frozen=True, eq=False)
class ExtendedInputs:
    """What an extended step reads: τ, the goals' strengths, the stakes, and executability."""

    tau: Floats
    g: Floats
    r: Floats
    e: Floats


class GradedWorld:
    """Truth values in [0, 1], and behaviors that use resources: what extended networks share."""

    def truth_values(self, propositions: Iterable[str] | Mapping[str, float]) -> dict[str, float]:
        return truth_values(propositions, graded=True)

    def state_value(self, propositions: Iterable[str] | Mapping[str, float]) -> StateValue:
        return {p: v for p, v in self.truth_values(propositions).items() if v > 0.0}

    def truth_of(self, value: StateValue) -> dict[str, float]:
        return dict(value) if isinstance(value, Mapping) else dict.fromkeys(value, 1.0)

    def step_truth(self, truth: Mapping[str, float]) -> dict[str, float] | None:
        return dict(truth)

    def check_behaviors(self, behaviors: Sequence[Behavior], resources: Mapping[str, int]) -> None:
        for b in behaviors:
            for resource, amount in b.uses:
                if resource not in resources:
                    known = ", ".join(resources) or "none"
                    raise ValidationError(
                        f"behavior {b.name!r}: field 'uses' names the resource "
                        f"{brief(resource)}, which the network does not have (resources: {known})"
                    )
                if amount > resources[resource]:
                    raise ValidationError(
                        f"behavior {b.name!r}: field 'uses' needs {amount} of "
                        f"{brief(resource)}, of which the network has "
                        f"{resources[resource]}: it could never run"
                    )


class ExtendedMode(GradedWorld, NetworkMode):
    """Dorer's extended behavior network (1999, 2004) over the spBN's links."""

    name: ClassVar[str] = "extended"
    syntax: ClassVar[FileSyntax] = FileSyntax(
        truth_values=True, resources=True, expectations=True, goal_strengths=True, negations=True
    )

    def drop_achieved(self, goals: Goals, truth: Mapping[str, float]) -> list[str]:
        return goals.drop_achieved([p for p in goals.once_only if truth_of(p, truth) >= 1.0])

    def inputs(
        self,
        links: Links,
        truth: Mapping[str, float],
        goals: Goals,
        advice: Mapping[str, float],
        kept: Any = None,
    ) -> ExtendedInputs:
        if isinstance(kept, ExtendedInputs):
            tau, e = kept.tau, kept.e
        else:
            tau = truth_vector(links, truth)
            e = executability(links, tau)
        g, r = goal_vectors(links, goals, truth, tau)
        return ExtendedInputs(tau, with_advice(links, g, advice) if advice else g, r, e)

    def terms(self, links: Links, alpha: Floats, inputs: Any, carry: Any = None) -> Terms:
        return extended_terms(links, alpha, inputs.tau, inputs.g, inputs.r)

    def behavior_terms(
        self, links: Links, y: int, alpha: Floats, inputs: Any, carry: Any = None
    ) -> BehaviorTerms:
        return extended_behavior_terms(links, y, alpha, inputs.tau, inputs.g, inputs.r, inputs.e)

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
        return select_concurrent(scaled, inputs.e, theta_now, theta, uses, amounts)

    def selected_value(self, names: Sequence[str], selection: Selection) -> tuple[str, ...]:
        return tuple(names[x] for x in selection.ran)

    def ran(self, value: Any) -> list[str]:
        return list(value)

    def explain(
        self, network: ExplainedNetwork, result: StepResult, y: int
    ) -> tuple[list[Contribution], list[str], str]:
        return extended_explanation(network, result, y)


EXTENDED = register_mode(ExtendedMode())
"""Dorer's extended network."""
