"""The thesis' network (``spbn``) and Maes' (``maes``): true or false, one behavior a step.

The equations are in ``docs/bn.md``: every term from the world state S(t), the goals G(t),
the protected goals R(t) and the previous activations; at most one executable behavior at or
above θ_now becomes active. Maes' network is the same step with soft preconditions making no
links.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from triune.bn._advice import with_advice
from triune.bn._dynamics import (
    Selection,
    StateTerms,
    Terms,
    behavior_terms,
    select,
    state_terms,
    step_terms,
)
from triune.bn._explain_spbn import spbn_explanation
from triune.bn._goals import Goals
from triune.bn._links import Bools, Floats, Links
from triune.bn._modes import BehaviorTerms, NetworkMode, StateValue, Uses, register_mode
from triune.bn._truth import truth_values
from triune.errors import ValidationError

if TYPE_CHECKING:
    from triune.bn._behavior import Behavior
    from triune.bn._contribution import Contribution
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult

NEEDS_EXTENDED = "need an extended network (mode: extended)"


@dataclass(frozen=True, eq=False)
class SpbnInputs:
    """What a step of the spBN reads: S(t), G(t) (with the advice), R(t), and S(t)'s terms."""

    s: Bools
    g: Bools | Floats
    r: Bools
    fixed: StateTerms


def proposition_vector(links: Links, names: Iterable[str]) -> Bools:
    """A truth vector over ``links.propositions``: true for each of ``names`` the links hold."""
    vector = np.zeros(len(links.propositions), dtype=bool)
    index = links.proposition_index
    vector[[index[p] for p in names if p in index]] = True
    return vector


class CrispWorld:
    """True-or-false worlds and networks without extended parts (the spBN, Maes', CST's)."""

    def truth_values(self, propositions: Iterable[str] | Mapping[str, float]) -> dict[str, float]:
        return truth_values(propositions, graded=False)

    def state_value(self, propositions: Iterable[str] | Mapping[str, float]) -> StateValue:
        return frozenset(p for p, v in self.truth_values(propositions).items() if v == 1.0)

    def truth_of(self, value: StateValue) -> dict[str, float]:
        return dict.fromkeys(sorted(value), 1.0)

    def check_behaviors(self, behaviors: Sequence[Behavior], resources: Mapping[str, int]) -> None:
        for b in behaviors:
            if b.extended:
                raise ValidationError(
                    f"behavior {b.name!r}: expectations and resource uses {NEEDS_EXTENDED}"
                )

    def check_goals(self, goals: Goals, resources: Mapping[str, int]) -> None:
        if goals.extended or resources:
            what = "goal importance and relevance" if goals.extended else "resources"
            raise ValidationError(f"behavior network: {what} {NEEDS_EXTENDED}")


class SpbnMode(CrispWorld, NetworkMode):
    """The soft-preconditions behavior network of the thesis (sections 4.2 and 4.3)."""

    name: ClassVar[str] = "spbn"

    def drop_achieved(self, goals: Goals, truth: Mapping[str, float]) -> list[str]:
        return goals.drop_achieved(truth.keys())

    def inputs(
        self,
        links: Links,
        truth: Mapping[str, float],
        goals: Goals,
        advice: Mapping[str, float],
        kept: Any = None,
    ) -> SpbnInputs:
        if isinstance(kept, SpbnInputs):
            s, fixed = kept.s, kept.fixed
        else:
            s = proposition_vector(links, truth)
            fixed = state_terms(links, s)
        g = proposition_vector(links, goals.permanent | (goals.once_only - truth.keys()))
        r = proposition_vector(links, goals.protected) & s
        return SpbnInputs(s, with_advice(links, g, advice) if advice else g, r, fixed)

    def terms(self, links: Links, alpha: Floats, inputs: Any, carry: Any = None) -> Terms:
        return step_terms(links, alpha, inputs.s, inputs.g, inputs.r, inputs.fixed)

    def behavior_terms(
        self, links: Links, y: int, alpha: Floats, inputs: Any, carry: Any = None
    ) -> BehaviorTerms:
        return behavior_terms(
            links, y, alpha, inputs.s, inputs.g, inputs.r, inputs.fixed.executable
        )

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
        return select(scaled, inputs.fixed.executable, theta_now, theta)

    def selected_value(self, names: Sequence[str], selection: Selection) -> str | None:
        return None if selection.selected is None else names[selection.selected]

    def ran(self, value: Any) -> list[str]:
        return [] if value is None else [value]

    def explain(
        self, network: ExplainedNetwork, result: StepResult, y: int
    ) -> tuple[list[Contribution], list[str], str]:
        return spbn_explanation(network, result, y)

    def describe(self) -> str:
        return ""


class MaesMode(SpbnMode):
    """Maes' 1989 network: the spBN's step, with soft preconditions making no links."""

    name: ClassVar[str] = "maes"
    soft_preconditions: ClassVar[bool] = False

    def describe(self) -> str:
        return "maes"


SPBN = register_mode(SpbnMode())
"""The thesis' network, the default mode."""
MAES = register_mode(MaesMode())
"""Maes' network."""
