"""Network modes: how a behavior network steps, behind one shape.

A mode owns a whole step: what a world state is (true propositions, or truth values), what a
network of the mode may say (its part of the file format), the inputs a step reads, every term
of every behavior (all at once for the engine, one behavior at a time for a codelet), the
selection, the once-only goals a step drops, and what an explanation says. The engine
(:class:`~triune.bn.BehaviorNetwork`) and the codelet binding (:class:`~triune.bn.NetworkBinding`)
hold the same mode object and ask it; neither asks which mode it is.

Modes are registered by name (:func:`register_mode`); a name is read once, where it enters (a
file's ``mode``, the command line), by :func:`network_mode`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

from triune.bn._dynamics import normalize
from triune.errors import ValidationError

if TYPE_CHECKING:
    from triune.bn._behavior import Behavior
    from triune.bn._contribution import Contribution
    from triune.bn._dynamics import Selection, Terms
    from triune.bn._goals import Goals
    from triune.bn._links import Floats, Links
    from triune.bn._step_result import StepResult

StateValue = frozenset[str] | dict[str, float]
"""What a network's state memory holds: the true propositions, or truth values."""
Uses = Sequence[tuple[tuple[int, int], ...]]
"""Per behavior, the (resource index, amount) pairs it occupies while it runs."""
BehaviorTerms = tuple[float, float, float, float, float, float]
"""One behavior's state, goals, protect, backward, forward and take terms."""
THESIS_PARAMETERS = ("phi", "gamma", "delta", "pi", "theta")
"""φ, γ, δ, π and θ: the parameters the thesis' step reads."""


@dataclass(frozen=True)
class FileSyntax:
    """What a network file of a mode may say beyond behaviors' names and links.

    Attributes:
        parameters: The fields of ``parameters`` the mode reads.
        truth_values: The state, timeline ``set`` and effects may give truth values in [0, 1].
        resources: The file may declare resources, and behaviors ``uses``.
        expectations: Behaviors may give their effects expectations.
        goal_strengths: Goals may have importance and relevance.
        negations: A proposition written ``"not p"`` is the negation of ``p``.
    """

    parameters: tuple[str, ...] = THESIS_PARAMETERS
    truth_values: bool = False
    resources: bool = False
    expectations: bool = False
    goal_strengths: bool = False
    negations: bool = False


class ExplainedNetwork(Protocol):
    """What an explanation reads of the network that ran the step (a ``BehaviorNetwork``)."""

    @property
    def links(self) -> Links: ...

    @property
    def goals(self) -> Goals: ...

    @property
    def resources(self) -> dict[str, int]: ...

    def behavior(self, name: str) -> Behavior: ...


class NetworkMode(ABC):
    """How a behavior network steps (see the module's documentation).

    Subclass it, give it a ``name``, and :func:`register_mode` an instance; a mode holds no
    state of its own (the inputs it computes are handed back to it).
    """

    name: ClassVar[str]
    """How files and the command line name the mode."""
    soft_preconditions: ClassVar[bool] = True
    """Whether soft preconditions make links (``False``: Maes' 1989 network)."""
    syntax: ClassVar[FileSyntax] = FileSyntax()
    """What the mode's files may say."""
    defaults: ClassVar[Mapping[str, float]] = {}
    """Parameters a file of the mode takes when it does not give them (else the thesis')."""
    normalizes: ClassVar[bool] = True
    """Whether a step scales the activations down to a total of n·π (Expression 4.9)."""
    carries: ClassVar[bool] = False
    """Whether a step reads what the last step carried over (:meth:`carried`), beyond the
    activations and θ_now."""

    def __repr__(self) -> str:
        return f"<network mode {self.name}>"

    # -- the world state -----------------------------------------------------------------

    @abstractmethod
    def truth_values(self, propositions: Iterable[str] | Mapping[str, float]) -> dict[str, float]:
        """Each proposition's truth value (1 for each one named in a list), checked."""

    @abstractmethod
    def state_value(self, propositions: Iterable[str] | Mapping[str, float]) -> StateValue:
        """What a state memory holds for ``propositions``."""

    @abstractmethod
    def truth_of(self, value: StateValue) -> dict[str, float]:
        """The truth values a state memory's value stands for."""

    def step_truth(self, truth: Mapping[str, float]) -> dict[str, float] | None:
        """What a step's result keeps of the truth values (``None``: the state says it all)."""
        return None

    # -- what a network may hold -----------------------------------------------------------

    @abstractmethod
    def check_behaviors(self, behaviors: Sequence[Behavior], resources: Mapping[str, int]) -> None:
        """Refuse behaviors that say what the mode does not read (or cannot run)."""

    def check_goals(self, goals: Goals, resources: Mapping[str, int]) -> None:  # noqa: B027
        """Refuse goals or resources the mode does not read (a mode reading all: nothing)."""

    # -- a step ---------------------------------------------------------------------------

    @abstractmethod
    def drop_achieved(self, goals: Goals, truth: Mapping[str, float]) -> list[str]:
        """Drop from ``goals`` the once-only goals achieved in ``truth``; return them."""

    @abstractmethod
    def inputs(
        self,
        links: Links,
        truth: Mapping[str, float],
        goals: Goals,
        advice: Mapping[str, float],
        kept: Any = None,
    ) -> Any:
        """What a step reads of the state, the goals and the advice, over ``links``.

        ``kept``: inputs this mode computed for the same links and the same state, whose parts
        that depend on the state alone may be reused.
        """

    @abstractmethod
    def terms(self, links: Links, alpha: Floats, inputs: Any, carry: Any = None) -> Terms:
        """Every term of every behavior from the previous activations ``alpha``.

        ``carry``: what the last step carried over (:attr:`Selection.carry`; ``None`` before
        the first step), for a mode that :attr:`carries`.
        """

    @abstractmethod
    def behavior_terms(
        self, links: Links, y: int, alpha: Floats, inputs: Any, carry: Any = None
    ) -> BehaviorTerms:
        """Behavior ``y``'s terms, link by link: :meth:`terms`'s values for ``y`` to the bit."""

    def proposal(self, alpha_y: float, terms: BehaviorTerms, inputs: Any) -> float:
        """What a behavior's codelet proposes from its previous activation and its terms.

        The thesis' sum α_y + state + goals − protect + backward + forward − take, added in
        that order (the engine's ``raw``).
        """
        state, goals, protect, backward, forward, take = terms
        return alpha_y + state + goals - protect + backward + forward - take

    def inertia(self, parameters: Any) -> float:
        """How much of its last activation a behavior's raw sum keeps (1: all of it)."""
        return 1.0

    def settle(self, raw: Floats, alpha: Floats, carry: Any, pi: float) -> Floats:
        """The activations the selection reads, from every codelet's proposal (Expression 4.9)."""
        return normalize(raw, pi)[2]

    @abstractmethod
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
        """The behaviors that become active, from the scaled activations.

        ``carry`` is what the last step carried over and ``raw`` the step's proposals (the
        engine's ``terms.raw``), for a mode that :attr:`carries`; its selection's ``carry``
        is what this step carries over.
        """

    @abstractmethod
    def selected_value(self, names: Sequence[str], selection: Selection) -> Any:
        """What a selection memory holds after ``selection``."""

    @abstractmethod
    def ran(self, value: Any) -> list[str]:
        """The behaviors a selection memory's value says ran."""

    def carried(self, value: Any) -> Any:
        """What a selection memory's value carries over to the next step (``None``: nothing)."""
        return None

    # -- explanations ---------------------------------------------------------------------

    @abstractmethod
    def explain(
        self, network: ExplainedNetwork, result: StepResult, y: int
    ) -> tuple[list[Contribution], list[str], str]:
        """Behavior ``y`` at ``result``: its links' contributions, missing preconditions, why.

        Returns the contributions of its links, the preconditions it missed, and why it was
        selected (or ran) or not.
        """

    def describe(self) -> str:
        """A word for messages after the parameters (empty for the thesis' network)."""
        return self.name


_MODES: dict[str, NetworkMode] = {}


def register_mode(mode: NetworkMode) -> NetworkMode:
    """Make ``mode`` known by its name (files and the command line can then name it).

    Raises:
        ValidationError: ``mode`` is not a :class:`NetworkMode`, or another mode has its name.
    """
    if not isinstance(mode, NetworkMode):
        raise ValidationError(f"network modes: expected a NetworkMode, got {mode!r}")
    known = _MODES.get(mode.name)
    if known is not None and known is not mode:
        raise ValidationError(f"network modes: a mode named {mode.name!r} is registered already")
    _MODES[mode.name] = mode
    return mode


def unregister_mode(name: str) -> None:
    """Forget the mode called ``name`` (a test's own mode, once it is done)."""
    _MODES.pop(name, None)


def modes() -> dict[str, NetworkMode]:
    """Every registered mode, by name, in the order registered."""
    return dict(_MODES)


def network_mode(name: str, source: str = "parameters: mode") -> NetworkMode:
    """The registered mode called ``name``; else a :class:`~triune.errors.ValidationError`."""
    mode = _MODES.get(name) if isinstance(name, str) else None
    if mode is None:
        raise ValidationError(f"{source} must be one of {', '.join(_MODES)}, got {name!r}")
    return mode
