"""BehaviorNetwork: the soft-preconditions behavior network engine (thesis sections 4.2-4.3)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from triune._checks import whole
from triune.bn._advice import checked_advice
from triune.bn._behavior import Behavior, resource_amounts
from triune.bn._extended import resource_uses
from triune.bn._goals import Goals
from triune.bn._links import Floats, Links, compile_links
from triune.bn._modes import NetworkMode
from triune.bn._parameters import Parameters
from triune.bn._step_result import NetworkStepped, StepResult
from triune.bn._truth import state_set
from triune.core import EventBus
from triune.errors import StateError, ValidationError, WiringError


class BehaviorNetwork:
    """A soft-preconditions behavior network: behaviors, parameters, world state and goals.

    Each :meth:`step` applies the equations of ``docs/bn.md``: every behavior's activation is
    updated synchronously from the previous step's activations (Expressions
    4.3-4.8), clamped at zero and scaled down when the total exceeds n·π; then
    at most one executable behavior at or above θ_now becomes active
    (Expression 4.10), its activation reset to zero. The link structure is
    compiled when the network changes, so a step costs time proportional to the
    number of links.

    Args:
        behaviors: The behaviors, in declaration order (ties in selection go to
            the earliest).
        parameters: φ, γ, δ, π, θ and ``soft``; or pass them as keywords.
        state: The propositions true in the world, S(t); for an extended network also a
            mapping proposition → truth value in [0, 1].
        goals: The goals; none by default.
        resources: For an extended network: the resources and how many units of each
            there are (behaviors say what they use).
        **parameter_values: Fields of :class:`Parameters`, when ``parameters`` is
            not given.

    Raises:
        ValidationError: two behaviors share a name, or a parameter is invalid.

    Examples:
        >>> net = BehaviorNetwork(
        ...     [Behavior("EAT", ["foundFood"], ["hungry"], ["not_hungry"], ["hungry"])],
        ...     state=["foundFood"], goals=Goals(permanent=["not_hungry"]))
        >>> round(net.step().activation_of("EAT"), 6)
        0.06
    """

    def __init__(
        self,
        behaviors: Iterable[Behavior] = (),
        parameters: Parameters | None = None,
        *,
        state: Iterable[str] | Mapping[str, float] = (),
        goals: Goals | None = None,
        resources: Mapping[str, int] | None = None,
        **parameter_values: Any,
    ) -> None:
        if parameters is not None and parameter_values:
            raise ValidationError("behavior network: give parameters or keyword values, not both")
        self._parameters = parameters if parameters is not None else Parameters(**parameter_values)
        self._behaviors: list[Behavior] = []
        self._activation: dict[str, float] = {}
        self._alpha: tuple[tuple[str, ...], Floats] | None = None
        """The activations the last step left, in its links' order; ``_activation`` is
        rebuilt from them when read (``_fresh`` false) and they are dropped on any change."""
        self._fresh = True
        self.events = EventBus()
        """The network's steps as events (:class:`NetworkStepped`): ``events.subscribe(cb)``."""
        for b in behaviors:
            self.add_behavior(b)
        self._resources = resource_amounts(resources, "behavior network", "resources")
        self._state: frozenset[str] = frozenset()
        self._truth: dict[str, float] = {}
        self._state_version = 0
        self.set_state(state)
        self.goals = goals if goals is not None else Goals()
        self._theta_now = self._parameters.theta
        self._step = 0
        self._links: Links | None = None
        self._inputs: tuple[tuple[int, int], Any] | None = None
        """The last step's inputs, for the links and the state they were computed for."""
        self._advice: dict[str, float] = {}
        self._uses: tuple[tuple[Any, ...], Any] | None = None
        self._carry: tuple[tuple[str, ...], Any] | None = None
        """What the last step carried over, for its links' names (a mode that carries)."""

    # -- structure -----------------------------------------------------------------------

    @property
    def behaviors(self) -> tuple[Behavior, ...]:
        """The behaviors, in declaration order."""
        return tuple(self._behaviors)

    @property
    def names(self) -> tuple[str, ...]:
        """The behaviors' names, in declaration order."""
        return tuple(b.name for b in self._behaviors)

    def behavior(self, name: str) -> Behavior:
        """Return the behavior called ``name``.

        Raises:
            WiringError: there is none; the message lists the behaviors.
        """
        for b in self._behaviors:
            if b.name == name:
                return b
        known = ", ".join(self.names) or "none"
        raise WiringError(f"there is no behavior {name!r}; behaviors: {known}")

    def add_behavior(self, behavior: Behavior) -> None:
        """Add a behavior (activation 0); the links are recompiled before the next step.

        Raises:
            ValidationError: a behavior with that name exists.
        """
        if not isinstance(behavior, Behavior):
            raise ValidationError(f"behavior network: expected a Behavior, got {behavior!r}")
        if behavior.name in self._activations():
            raise ValidationError(f"behavior network: duplicate behavior name {behavior.name!r}")
        self._behaviors.append(behavior)
        self._changed_activations()[behavior.name] = 0.0
        self._links = None

    def remove_behavior(self, name: str) -> Behavior:
        """Remove the behavior called ``name`` and return it."""
        behavior = self.behavior(name)
        self._behaviors.remove(behavior)
        del self._changed_activations()[name]
        self._links = None
        return behavior

    @property
    def parameters(self) -> Parameters:
        """φ, γ, δ, π, θ and ``soft``."""
        return self._parameters

    @parameters.setter
    def parameters(self, value: Parameters) -> None:
        self._parameters = value
        self._links = None

    @property
    def links(self) -> Links:
        """The compiled link structure (compiled now if the network changed)."""
        if self._links is None:
            self._check_behaviors()
            self._links = compile_links(self._behaviors, self._parameters)
            self._inputs = None
        return self._links

    @property
    def resources(self) -> dict[str, int]:
        """Each resource and its units (an extended network's behaviors share them)."""
        return dict(self._resources)

    @property
    def mode(self) -> NetworkMode:
        """How the network steps (its parameters' mode)."""
        return self._parameters.mode

    def _check_behaviors(self) -> None:
        self._parameters.mode.check_behaviors(self._behaviors, self._resources)

    # -- world state ---------------------------------------------------------------------

    @property
    def state(self) -> frozenset[str]:
        """S(t): the propositions true in the world (in an extended network: above 0)."""
        return self._state

    @property
    def truth(self) -> dict[str, float]:
        """Every proposition's truth value above 0 (1 for each true one in the spBN)."""
        return dict(self._truth)

    def set_state(self, propositions: Iterable[str] | Mapping[str, float]) -> None:
        """Replace the world state: the true propositions, or (extended) their truth values."""
        truth = {p: v for p, v in self._truth_values(propositions).items() if v > 0.0}
        if list(truth.items()) != list(self._truth.items()):  # else what is kept holds
            self._truth = truth
            self._state = frozenset(truth)
            self._state_version += 1

    def update_state(
        self, set: Iterable[str] | Mapping[str, float] = (), unset: Iterable[str] = ()
    ) -> None:
        """Make ``set`` true (or, extended, give it truth values) and ``unset`` false.

        ``unset`` wins when a name is in both.
        """
        self._truth.update(self._truth_values(set))
        for name in state_set(unset):
            self._truth.pop(name, None)
        self._truth = {p: v for p, v in self._truth.items() if v > 0.0}
        self._state = frozenset(self._truth)
        self._state_version += 1

    def _truth_values(self, propositions: Iterable[str] | Mapping[str, float]) -> dict[str, float]:
        return self._parameters.mode.truth_values(propositions)

    @property
    def advice(self) -> dict[str, float]:
        """A learner's advice: goal energy for the propositions it names, by weight."""
        return dict(self._advice)

    def advise(self, weights: Mapping[str, float]) -> None:
        """Take ``weights`` as the advice from the next step on (``{}`` withdraws it).

        Each advised proposition feeds the behaviors that add it as a goal of that weight
        would, on top of the network's goals (see ``docs/bn.md``).
        """
        self._advice = checked_advice(weights, "behavior network")

    def executability(self, name: str) -> float:
        """The product of the truth values of ``name``'s preconditions (1 or 0 in the spBN)."""
        value = 1.0
        for p in self.behavior(name).preconditions:
            value *= self._truth.get(p, 0.0)
        return value

    def executable(self, name: str) -> bool:
        """Whether behavior ``name`` can run now: all its preconditions true (extended: > 0)."""
        return set(self.behavior(name).preconditions) <= self._state

    def missing_preconditions(self, name: str) -> list[str]:
        """The preconditions of ``name`` that are false now, in declaration order."""
        return [p for p in self.behavior(name).preconditions if p not in self._state]

    # -- dynamics ------------------------------------------------------------------------

    @property
    def step_count(self) -> int:
        """How many steps have run: the index the next step will have."""
        return self._step

    @property
    def theta_now(self) -> float:
        """The current selection threshold."""
        return self._theta_now

    @property
    def activations(self) -> dict[str, float]:
        """Every behavior's current activation, by name."""
        return dict(self._activations())

    def activation(self, name: str) -> float:
        """The current activation of behavior ``name``."""
        self.behavior(name)
        return self._activations()[name]

    def set_activation(self, name: str, value: float) -> None:
        """Set a behavior's activation (for experiments that start from a given state)."""
        self.behavior(name)
        if not np.isfinite(value) or value < 0:
            raise ValidationError(
                f"behavior {name!r}: activation must be a finite number >= 0, got {value!r}"
            )
        self._changed_activations()[name] = float(value)

    def reset(self) -> None:
        """Set every activation to 0, θ_now to θ and the step count to 0 (state and goals stay)."""
        self._activation = dict.fromkeys(self._activations(), 0.0)
        self._alpha = None
        self._carry = None
        self._theta_now = self._parameters.theta
        self._step = 0

    def step(self) -> StepResult:
        """Run one step (Expressions 4.3-4.10, as corrected) and return everything it computed."""
        links = self.links
        mode = self._parameters.mode
        mode.check_goals(self.goals, self._resources)
        achieved = tuple(mode.drop_achieved(self.goals, self._truth))
        alpha = self._alpha_vector(links)
        inputs = self.step_inputs()
        carry = (
            self._carry[1] if self._carry is not None and self._carry[0] is links.names else None
        )
        with np.errstate(over="ignore", invalid="ignore"):
            terms = mode.terms(links, alpha, inputs, carry)
            self._check_finite(terms.scaled)
            uses, amounts = self._resource_uses(links)
            selection = mode.select(
                terms.scaled,
                inputs,
                self._theta_now,
                self._parameters.theta,
                uses,
                amounts,
                carry,
                terms.raw,
            )
            self._check_finite(selection.activation)
        self._carry = (links.names, selection.carry)
        selection.activation.flags.writeable = False  # the next step's α(t−1), shared
        self._alpha, self._fresh = (links.names, selection.activation), False
        self._theta_now = selection.theta_after
        result = StepResult(
            step=self._step,
            names=links.names,
            terms=terms,
            activation=selection.activation,
            selected=None if selection.selected is None else links.names[selection.selected],
            selected_activation=selection.selected_activation,
            theta_before=selection.theta_before,
            theta=selection.theta_after,
            state=self._state,
            goals=self.goals.current(),
            protected=frozenset(self.goals.protected & self._state),
            achieved=achieved,
            ran=tuple(links.names[x] for x in selection.ran),
            ran_activations=selection.ran_activations,
            truth=mode.step_truth(self._truth),
            advice=dict(self._advice) or None,
            inputs=inputs,
            carried=carry,
            carry=selection.carry,
        )
        self._step += 1
        self.events.publish(NetworkStepped, result.step, result=result)
        return result

    def _check_finite(self, activation: Floats) -> None:
        if not np.isfinite(activation).all():
            advice = (
                "use smaller φ, δ, θ or a larger γ"
                if self.mode.normalizes
                else f"mode {self.mode.name} does not normalize: smaller γ and δ keep it bounded"
            )
            raise StateError(
                f"behavior network: activations overflowed at step {self._step} "
                f"(parameters {self._parameters.describe()}); {advice}"
            )

    def _activations(self) -> dict[str, float]:
        """Every activation by name, rebuilt from the last step's vector when it is newer."""
        if not self._fresh and self._alpha is not None:
            names, alpha = self._alpha
            self._activation = dict(zip(names, alpha.tolist(), strict=True))
            self._fresh = True
        return self._activation

    def _changed_activations(self) -> dict[str, float]:
        """The activations by name, to change: the last step's vector no longer holds."""
        activation = self._activations()
        self._alpha = None
        return activation

    def _alpha_vector(self, links: Links) -> Floats:
        """α(t−1) in the order of ``links``."""
        if self._alpha is not None and self._alpha[0] is links.names:
            return self._alpha[1]
        activation = self._activations()
        return np.fromiter((activation[n] for n in links.names), np.float64, links.n)

    def _resource_uses(self, links: Links) -> tuple[Any, list[int]]:
        """Each behavior's resource uses as indexes, kept while the links and resources hold."""
        key = (id(links), tuple(self._resources.items()))
        if self._uses is None or self._uses[0] != key:
            uses = resource_uses([dict(b.uses) for b in self._behaviors], self._resources)
            self._uses = (key, uses)
        return self._uses[1], list(self._resources.values())

    def step_inputs(self) -> Any:
        """What the next step reads of the state, the goals and the advice (the mode's inputs).

        The parts that depend on the state alone are kept while the state holds.
        """
        links = self.links
        key = (id(links), self._state_version)
        kept = self._inputs[1] if self._inputs is not None and self._inputs[0] == key else None
        inputs = self._parameters.mode.inputs(links, self._truth, self.goals, self._advice, kept)
        self._inputs = (key, inputs)
        return inputs

    def run(self, steps: int) -> list[StepResult]:
        """Run ``steps`` steps and return their results."""
        steps = whole(steps, "behavior network", "steps")
        return [self.step() for _ in range(steps)]

    def __repr__(self) -> str:
        return (
            f"<BehaviorNetwork {len(self._behaviors)} behaviors, step {self._step}, "
            f"theta_now={self._theta_now:.4g}>"
        )
