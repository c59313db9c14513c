"""What one step of a behavior network computed, as a value, as JSON and as an event."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from triune._jsonable import to_jsonable
from triune.bn._dynamics import Terms
from triune.bn._links import Floats
from triune.core import Event
from triune.errors import WiringError


@dataclass(frozen=True)
class StepResult:
    """What one step of a behavior network computed.

    Attributes:
        step: The step's index, counting from 0.
        names: The behaviors, in declaration order (the order of every array).
        terms: Every term of every behavior (see :class:`~triune.bn.Terms`).
        activation: Activations at the end of the step (the winner already reset to 0).
        selected: The active behavior, or ``None``.
        selected_activation: The winner's activation when it won, or ``None``.
        theta_before: θ_now the selection was made against.
        theta: θ_now after the step's reset or decay.
        state: S(t).
        goals: G(t), after dropping the once-only goals true in S(t).
        protected: R(t) = P ∩ S(t).
        achieved: Once-only goals dropped at this step.
        ran: Every behavior that became active, in the order taken: the selected one in the
            spBN, all that ran concurrently in an extended network.
        ran_activations: Their activations when they did.
        truth: In an extended network, the truth value of every proposition above 0 (then
            ``state`` holds their names); ``None`` in the spBN.
        advice: The advice the step took (proposition → weight), or ``None`` without any.
        inputs: What the step read of the state, the goals and the advice (the mode's inputs).
        carried: What the step started from beyond the activations, for a mode that carries
            state from step to step (``None`` for the others).
        carry: What the step hands the next one, for such a mode.
    """

    step: int
    names: tuple[str, ...]
    terms: Terms
    activation: Floats
    selected: str | None
    selected_activation: float | None
    theta_before: float
    theta: float
    state: frozenset[str]
    goals: frozenset[str]
    protected: frozenset[str]
    achieved: tuple[str, ...]
    ran: tuple[str, ...] = ()
    ran_activations: tuple[float, ...] = ()
    truth: Mapping[str, float] | None = None
    advice: Mapping[str, float] | None = None
    inputs: Any = None
    carried: Any = None
    carry: Any = None

    def activation_of(self, name: str) -> float:
        """The activation of behavior ``name`` at the end of the step."""
        try:
            return float(self.activation[self.names.index(name)])
        except ValueError:
            raise WiringError(f"there is no behavior {name!r}") from None

    def activations(self) -> dict[str, float]:
        """Every behavior's activation at the end of the step, by name."""
        return dict(zip(self.names, self.activation.tolist(), strict=True))

    def to_json(self) -> dict[str, Any]:
        """The step as ``triune bn run --json`` prints it.

        In an extended network ``selected`` and ``selected_activation`` are lists (every
        behavior that ran) and ``state`` maps each proposition to its truth value.
        """
        out = step_json(
            self.step,
            self.activations(),
            self.theta,
            self.selected,
            self.selected_activation,
            self.state,
        )
        if self.truth is not None:
            out["selected"] = list(self.ran)
            out["selected_activation"] = list(self.ran_activations)
            out["state"] = dict(sorted(self.truth.items()))
        if self.advice:
            out["advice"] = dict(sorted(self.advice.items()))
        return out


def step_json(
    step: int,
    activation: dict[str, float],
    theta: float,
    selected: str | None,
    selected_activation: float | None,
    state: Iterable[str],
) -> dict[str, Any]:
    """One step as ``triune bn run --json`` prints it (the engine's and a mind's alike).

    Args:
        step: The step's index, from 0.
        activation: Every behavior's activation at the end of the step, by name.
        theta: θ_now after the step.
        selected: The behavior selected, or ``None``.
        selected_activation: Its activation when it won, or ``None``.
        state: The world state the step saw.

    Returns:
        ``{"step", "activation", "theta", "selected", "selected_activation", "state"}``,
        the state sorted.
    """
    return {
        "step": step,
        "activation": activation,
        "theta": theta,
        "selected": selected,
        "selected_activation": selected_activation,
        "state": sorted(state),
    }


@dataclass(frozen=True)
class NetworkStepped(Event):
    """A behavior network ran a step.

    Attributes:
        result: Everything the step computed: every term, the activations, the selection.
    """

    kind: ClassVar[str] = "network_stepped"
    result: StepResult

    def record(self) -> dict[str, Any]:
        """The step as ``triune bn run --json`` prints it, with every term and the names."""
        r = self.result
        return {
            **r.to_json(),
            "names": list(r.names),
            "theta_before": r.theta_before,
            "terms": to_jsonable(r.terms),
            "goals": sorted(r.goals),
            "protected": sorted(r.protected),
            "achieved": list(r.achieved),
        }
