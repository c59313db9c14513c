"""The global parameters of a behavior network."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Any

from triune._checks import finite
from triune.bn._modes import NetworkMode, modes, network_mode
from triune.errors import ValidationError

PARAMETER_LIMIT = 1e6
"""The largest value φ, γ, δ, π and θ may take."""


SYMBOLS = {
    "phi": "φ",
    "gamma": "γ",
    "delta": "δ",
    "pi": "π",
    "theta": "θ",
    "beta": "β",
    "theta_reduction": "Δθ",
}
"""How messages write each parameter."""

SOFT_FALSE = (
    "soft: false is Maes' network, now a mode of its own: give mode 'maes' instead "
    "(soft will be removed in the next release)"
)


@dataclass(frozen=True)
class Parameters:
    """φ, γ, δ, π and θ of thesis section 4.3.1, and the network's mode.

    The defaults of φ, γ and δ are the values the thesis used (footnote of
    section 4.6). The thesis does not give π and θ; ours are chosen so that:

    - ``theta = 1.0``: a behavior is never selected on the first step of a fresh
      network (its activation after one step is at most φ + γ + the spreading of
      zero activations, far below 1), so selection always follows deliberation:
      θ_now decays by 10% a step until it meets the strongest executable
      behavior. In the assistive network with the user at HALL1 and no goals
      (the thesis' Figure 4.8) the first suggestion is made at step 21 (counting
      from 0), the next ones about every 13 steps.
    - ``pi = 0.5``: the ceiling n·π on the total activation is what keeps forward
      spreading (which multiplies by φ/γ = 10) from growing without bound; with
      π = 0.5 and θ = 1.0 a behavior can still reach θ by drawing on the share of
      the others, which is what deliberation is about, while the scaled
      activations stay of the order of θ.

    Attributes:
        phi: Energy from each true (soft) precondition, φ >= 0.
        gamma: Energy from each goal the behavior achieves, γ > 0.
        delta: Energy taken by each protected goal the behavior undoes, δ >= 0.
        pi: Mean activation: the total is scaled down whenever it exceeds n·π; π > 0.
        theta: Selection threshold θ (the value θ_now is reset to), θ >= 0.
        mode: How the network steps (a :class:`~triune.bn.NetworkMode`): ``SPBN`` (the
            thesis' step, the default), ``MAES`` (the same step with soft preconditions
            ignored: Maes' 1989 network) or ``EXTENDED`` (truth values in [0, 1], goals with
            importance and relevance, effects with expectations, resources and concurrent
            behaviors; see ``docs/bn.md``).
        soft: Deprecated: ``False`` reads as ``mode=MAES``, with a warning; it is ``None``
            once read.
        beta: Inertia β in [0, 1] of Dorer's network (``mode: dorer``): the share of its last
            activation a behavior keeps.
        theta_reduction: How much Dorer's network lowers a resource's threshold in a round
            where a behavior asked for it, Δθ >= 0.

    Other modes give their own defaults (:meth:`for_mode`; a file of the mode takes them):
    CST's network φ = 0.05, γ = 0.2, δ = 0.05, θ = 1; Dorer's γ = 0.8, δ = 0.7, β = 0.5,
    θ = 0.8, Δθ = 0.1.
    """

    phi: float = 0.1
    gamma: float = 0.01
    delta: float = 0.02
    pi: float = 0.5
    theta: float = 1.0
    soft: bool | None = None
    mode: NetworkMode = field(default_factory=lambda: network_mode("spbn"))
    beta: float = 0.5
    theta_reduction: float = 0.1

    def __post_init__(self) -> None:
        rules = {
            "phi": (0.0, True),
            "gamma": (0.0, False),
            "delta": (0.0, True),
            "pi": (0.0, False),
            "theta": (0.0, True),
            "theta_reduction": (0.0, True),
        }
        for name, (low, inclusive) in rules.items():
            value = finite(
                getattr(self, name), "parameters", name, low, PARAMETER_LIMIT, above=not inclusive
            )
            object.__setattr__(self, name, value)
        beta = finite(self.beta, "parameters", "beta", 0.0, 1.0)
        object.__setattr__(self, "beta", beta)
        if not isinstance(self.mode, NetworkMode):
            raise ValidationError(
                f"parameters: mode must be a NetworkMode (one of {', '.join(modes())}: "
                f"network_mode(name) gives it), got {self.mode!r}"
            )
        if self.soft is not None:
            if not isinstance(self.soft, bool):
                raise ValidationError(f"parameters: soft must be true or false, got {self.soft!r}")
            if not self.soft:
                spbn = network_mode("spbn")
                if self.mode is not spbn and self.mode.soft_preconditions:
                    raise ValidationError(
                        f"parameters: soft: false is Maes' network; it cannot be given with "
                        f"mode {self.mode.name!r}"
                    )
                warnings.warn(SOFT_FALSE, DeprecationWarning, stacklevel=3)
                if self.mode is spbn:
                    object.__setattr__(self, "mode", network_mode("maes"))
            object.__setattr__(self, "soft", None)

    @classmethod
    def for_mode(cls, mode: NetworkMode, **values: float) -> Parameters:
        """``mode``'s parameters: ``values``, else the mode's own defaults, else the thesis'.

        >>> Parameters.for_mode(network_mode("cst"), theta=0.5).describe()
        'φ=0.05 γ=0.2 δ=0.05 θ=0.5 cst'
        """
        given: dict[str, Any] = {**mode.defaults, **values}
        return cls(**given, mode=mode)

    def describe(self) -> str:
        """The mode's parameters in one line, for messages: ``φ=0.1 γ=0.01 δ=0.02 π=0.5 θ=1``."""
        text = " ".join(
            f"{SYMBOLS[name]}={getattr(self, name):g}" for name in self.mode.syntax.parameters
        )
        word = self.mode.describe()
        return f"{text} {word}" if word else text
