"""Why a behavior was or was not selected at a step: every contribution, by link."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from triune.bn._contribution import Contribution
from triune.bn._network import BehaviorNetwork
from triune.bn._step_result import StepResult
from triune.errors import WiringError


@dataclass(frozen=True)
class Explanation:
    """Everything about one behavior at one step."""

    behavior: str
    step: int
    previous: float
    terms: dict[str, float]
    contributions: list[Contribution]
    raw: float
    clamped: float
    scale: float
    total: float
    ceiling: float
    scaled: float
    executable: bool
    missing: list[str]
    theta_now: float
    selected: str | None
    selected_activation: float | None
    final: float
    reason: str
    candidates: list[tuple[str, float]] = field(default_factory=list)
    executability: float | None = None
    ran: list[str] = field(default_factory=list)
    inertia: float = 1.0
    """How much of its last activation the raw sum keeps (1 in the thesis' network)."""
    normalized: bool = True
    """Whether the mode scales activations to a total of n·π."""

    def to_json(self) -> dict[str, Any]:
        """The explanation as JSON data."""
        return {
            "behavior": self.behavior,
            "step": self.step,
            "previous": self.previous,
            "terms": self.terms,
            "contributions": [vars(c) for c in self.contributions],
            "raw": self.raw,
            "clamped": self.clamped,
            "scale": self.scale,
            "scaled": self.scaled,
            "executable": self.executable,
            "missing_preconditions": self.missing,
            "theta_now": self.theta_now,
            "selected": self.selected,
            "selected_activation": self.selected_activation,
            "final": self.final,
            "reason": self.reason,
            **(
                {"executability": self.executability, "ran": self.ran}
                if self.executability is not None
                else {}
            ),
        }

    def text(self) -> str:
        """A readable account."""
        lines = [f"{self.behavior} at step {self.step}", ""]
        lines.append(f"  activation after step {self.step - 1:<6} {self.previous:12.6g}")
        if self.inertia != 1.0:
            kept = self.previous * self.inertia
            lines.append(f"  × {self.inertia:g} (what the raw sum keeps of it)  {kept:12.6g}")
        signs = {
            "state": "+",
            "goals": "+",
            "protect": "−",
            "backward": "+",
            "forward": "+",
            "take": "−",
        }
        for term, value in self.terms.items():
            lines.append(f"  {signs[term]} {term:<28} {abs(value):12.6g}")
            for c in self.contributions:
                if c.term == term:
                    source = f" from {c.source}" if c.source else ""
                    lines.append(
                        f"      {c.amount:+.6g}  {c.proposition}{source}  {c.note}".rstrip()
                    )
        lines.append(f"  = raw                          {self.raw:12.6g}")
        if self.clamped != self.raw:
            lines.append(f"  clamped at 0                   {self.clamped:12.6g}")
        if not self.normalized:
            if self.scaled != self.clamped:
                lines.append(f"  updated as this mode does      {self.scaled:12.6g}")
        elif self.scale != 1.0:
            lines.append(
                f"  × {self.scale:.6g} (total {self.total:.6g} > n·π = {self.ceiling:.6g})"
                f"{'':<4}{self.scaled:12.6g}"
            )
        else:
            lines.append(f"  no scaling (total {self.total:.6g} ≤ n·π = {self.ceiling:.6g})")
        lines.append("")
        if self.executability is not None:
            lines.append(
                f"  executability (product of its preconditions' truth): {self.executability:.6g}"
            )
        elif self.executable:
            lines.append("  executable: yes, every precondition is true")
        else:
            lines.append(f"  executable: no, missing {', '.join(self.missing)}")
        lines.append(f"  θ_now at selection: {self.theta_now:.6g}")
        if self.executability is not None:
            lines.append(f"  ran at this step: {', '.join(self.ran) or 'none'}")
        lines.append(f"  {self.reason}")
        lines.append(f"  activation at the end of the step: {self.final:.6g}")
        return "\n".join(lines)


def explain(network: BehaviorNetwork, result: StepResult, behavior: str) -> Explanation:
    """Explain ``behavior`` at the step that produced ``result``.

    Args:
        network: The network that ran the step (its behaviors must not have changed
            since; its state and activations may have moved on).
        result: The step to explain.
        behavior: The behavior's name.
    """
    if behavior not in result.names:
        raise WiringError(
            f"there is no behavior {behavior!r}; behaviors: {', '.join(result.names)}"
        )
    y = result.names.index(behavior)
    contributions, missing, reason = network.parameters.mode.explain(network, result, y)
    return _explanation(network, result, y, contributions, missing, reason)


def _explanation(
    network: BehaviorNetwork,
    result: StepResult,
    y: int,
    contributions: list[Contribution],
    missing: list[str],
    reason: str,
) -> Explanation:
    t = result.terms
    names = result.names
    value = t.scaled if t.executability is None else t.scaled * t.executability
    candidates = sorted(
        (
            (names[i], float(value[i]))
            for i in range(len(names))
            if t.executable[i] and value[i] >= result.theta_before
        ),
        key=lambda item: -item[1],
    )
    terms = {
        "state": float(t.state[y]),
        "goals": float(t.goals[y]),
        "protect": float(t.protect[y]),
        "backward": float(t.backward[y]),
        "forward": float(t.forward[y]),
        "take": float(t.take[y]),
    }
    return Explanation(
        behavior=names[y],
        step=result.step,
        previous=float(t.previous[y]),
        terms=terms,
        contributions=contributions,
        raw=float(t.raw[y]),
        clamped=float(t.clamped[y]),
        scale=t.scale,
        total=float(t.clamped.sum()),
        ceiling=len(names) * network.links.parameters.pi,
        scaled=float(t.scaled[y]),
        executable=bool(t.executable[y]),
        missing=missing,
        theta_now=result.theta_before,
        selected=result.selected,
        selected_activation=result.selected_activation,
        final=float(result.activation[y]),
        reason=reason,
        candidates=candidates,
        executability=None if t.executability is None else float(t.executability[y]),
        ran=list(result.ran),
        inertia=network.mode.inertia(network.parameters),
        normalized=network.mode.normalizes,
    )
