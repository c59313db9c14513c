"""CST's behavior network (``cst``): the thesis' own Java implementation, number for number.

The step's rules are in :mod:`triune.bn._cst` and ``docs/bn.md``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from triune.bn._advice import with_advice
from triune.bn._carried import CarriesInSelection
from triune.bn._cst import (
    CST_DEFAULTS,
    CstInputs,
    cst_behavior_terms,
    cst_lists,
    cst_select,
    cst_sum,
    cst_terms,
    cst_update,
)
from triune.bn._dynamics import Selection, Terms
from triune.bn._goals import Goals
from triune.bn._links import Floats, Links
from triune.bn._mode_spbn import CrispWorld, proposition_vector
from triune.bn._modes import BehaviorTerms, FileSyntax, NetworkMode, Uses, register_mode

if TYPE_CHECKING:
    from triune.bn._contribution import Contribution
    from triune.bn._modes import ExplainedNetwork
    from triune.bn._step_result import StepResult


class CstMode(CarriesInSelection, CrispWorld, NetworkMode):
    """The behavior network of CST's ``br.unicamp.cst.behavior.bn``, one synchronous step."""

    name: ClassVar[str] = "cst"
    syntax: ClassVar[FileSyntax] = FileSyntax(parameters=("phi", "gamma", "delta", "theta"))
    defaults: ClassVar[Mapping[str, float]] = CST_DEFAULTS
    normalizes: ClassVar[bool] = False

    def inertia(self, parameters: Any) -> float:
        return 0.0  # CST's raw sum leaves the last activation to its update

    def drop_achieved(self, goals: Goals, truth: Mapping[str, float]) -> list[str]:
        return []  # CST reads a once-only goal as a goal, and never drops it

    def inputs(
        self,
        links: Links,
        truth: Mapping[str, float],
        goals: Goals,
        advice: Mapping[str, float],
        kept: Any = None,
    ) -> CstInputs:
        if isinstance(kept, CstInputs):
            lists, s, executable, state = kept.lists, kept.s, kept.executable, kept.state
        else:
            lists = cst_lists(links)
            s = proposition_vector(links, truth)
            executable = links.executable(s)
            state = frozenset(truth)
        every = goals.permanent | goals.once_only | goals.protected
        g = proposition_vector(links, every).astype(np.float64)
        g = with_advice(links, g, advice) if advice else g
        protected = proposition_vector(links, goals.protected)
        return CstInputs(lists, s, g, protected, executable, state)

    def terms(self, links: Links, alpha: Floats, inputs: Any, carry: Any = None) -> Terms:
        return cst_terms(links, alpha, inputs, carry)

    def behavior_terms(
        self, links: Links, y: int, alpha: Floats, inputs: Any, carry: Any = None
    ) -> BehaviorTerms:
        return cst_behavior_terms(links, y, alpha, inputs, carry)

    def proposal(self, alpha_y: float, terms: BehaviorTerms, inputs: Any) -> float:
        return cst_sum(terms)

    def settle(self, raw: Floats, alpha: Floats, carry: Any, pi: float) -> Floats:
        return cst_update(raw, alpha, carry)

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
        sums = raw if raw is not None else np.zeros(scaled.size)
        return cst_select(scaled, inputs, theta_now, theta, carry, sums)

    def explain(
        self, network: ExplainedNetwork, result: StepResult, y: int
    ) -> tuple[list[Contribution], list[str], str]:
        shares: list[Contribution] = []
        links = network.links
        cst_behavior_terms(links, y, result.terms.previous, result.inputs, result.carried, shares)
        name = result.names[y]
        missing = [q for q in network.behavior(name).preconditions if q not in result.state]
        return shares, missing, _reason(result, y, missing)

    def describe(self) -> str:
        return "cst"


def _reason(result: StepResult, y: int, missing: list[str]) -> str:
    t, name = result.terms, result.names[y]
    carried = result.carried
    update = (
        f"updated as raw·(1 − α)/max + α = {float(t.scaled[y]):.6g}; "
        if carried is None or carried.active != y
        else ""
    )
    if carried is not None and carried.active == y:
        if result.selected == name:
            return "active since an earlier step, in the same world state: it runs, at 0"
        return "was active; the world state changed, so it stops (nothing runs this step)"
    if result.selected == name:
        return (
            f"{update}chosen: the highest executable behavior at or above θ_now "
            f"({float(t.scaled[y]):.6g} ≥ {result.theta_before:.6g}); θ_now reset to θ"
        )
    if carried is not None and carried.active is not None:
        return f"{update}not chosen: {result.names[carried.active]} was active"
    if not t.executable[y]:
        return f"{update}not chosen: not executable (missing {', '.join(missing)})"
    value = float(t.scaled[y])
    if value < result.theta_before or result.selected is None:
        return f"{update}not chosen: below θ_now ({value:.6g} < {result.theta_before:.6g})"
    return f"{update}not chosen: {result.selected} was higher ({result.selected_activation:.6g})"


CST = register_mode(CstMode())
"""CST's behavior network."""
