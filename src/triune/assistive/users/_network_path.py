"""One path for every prediction: into the thesis' network as advice, as the triune agent's.

The triune agent (``learning``) does not show GLAS' prediction itself: the prediction is goal
energy for the predicted want's DO behaviors, and the thesis' network, deliberating along
the path to the nearest room offering it, makes the suggestion. :class:`ThroughNetwork` puts
any predicting agent's prediction on that same path: the agent's suggestion, weighted by its
confidence, is the network's advice, so that comparing ``markov1``, ``ngram``, ``pomdp`` or
``bayes`` with ``learning`` compares predictions, not paths. The network still weighs what the
prediction cannot see (an agenda's times, the room the user is in): it may make no
suggestion where the prediction was one, and one of the room's wants where there was none.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar, Protocol, cast, runtime_checkable

from triune.assistive.agent import (
    EngineSuggestionAgent,
    Moment,
    travel_toward,
    want_advice,
)
from triune.assistive.users._confidence import PredictingAgent
from triune.assistive.users._user_agents import DELIBERATION, UserAgent
from triune.assistive.world import Agenda, Building
from triune.errors import ValidationError


class ThroughNetwork:
    """``agent``'s prediction as advice into the thesis' network; the network suggests.

    Args:
        agent: A predicting agent (one with a ``confidence`` after each suggestion).
        building: The building.
        agenda: The user's agenda.
        deliberation: The most steps the network deliberates before each want.

    Raises:
        ValidationError: ``agent`` makes no prediction to advise with, or is the triune agent
            already (whose prediction takes this path of itself).
    """

    name: ClassVar[str] = "through-network"

    def __init__(
        self,
        agent: UserAgent,
        building: Building,
        agenda: Agenda | None = None,
        deliberation: int = DELIBERATION,
    ) -> None:
        if not hasattr(agent, "confidence"):
            raise ValidationError(
                f"--through-network: the agent {agent.name} makes no prediction to advise with"
            )
        if isinstance(agent, RoutesItself):
            raise ValidationError(
                f"--through-network: the agent {agent.name} advises the network already"
            )
        self.agent = cast(PredictingAgent, agent)
        self.building = building
        self.network = EngineSuggestionAgent(building, agenda=agenda)
        self.deliberation = deliberation
        self.confidence = 0.0
        """How sure the agent was of its latest prediction."""

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: object = None
    ) -> UserAgent:
        """Not made for a user: it wraps an agent made for one."""
        raise ValidationError("ThroughNetwork wraps an agent: ThroughNetwork(agent, building)")

    def suggest(self, moment: Moment) -> str | None:
        """The network's suggestion, advised by the agent's prediction."""
        predicted = self.agent.suggest(moment)
        self.confidence = self.agent.confidence
        network = self.network
        network.advise(want_advice(predicted, self.confidence, network.network.parameters))
        network.controller.set_time(moment.time)
        network.controller.at(moment.room)
        network.controller.set_path([])
        made = network.step()
        return travel_toward(
            network, self.building, moment.room, predicted, self.deliberation, made
        )

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """What the agent learns from the want."""
        self.agent.observe(moment, want, accepted)


@runtime_checkable
class RoutesItself(Protocol):
    """An agent that takes a path of its own accord.

    The triune agent is one: its prediction advises its own network.
    """

    name: ClassVar[str]

    def take_path(self, through_network: bool) -> None:
        """Show the prediction itself, or give it to the agent's network as advice."""
        ...


@dataclass(frozen=True)
class PredictionPath:
    """How a predicting agent's prediction reaches the user.

    Attributes:
        name: How ``--path`` names it.
        through_network: Whether the prediction is advice into the thesis' network.
        wrap: What the path makes of an agent that does not take a path itself.
    """

    name: str
    through_network: bool
    wrap: Callable[[UserAgent, Building, Agenda | None], UserAgent]

    def route(self, agent: UserAgent, building: Building, agenda: Agenda | None) -> UserAgent:
        """``agent`` with its prediction reaching the user by this path.

        Raises:
            ValidationError: an agent that makes no prediction.
        """
        if not hasattr(agent, "confidence"):
            raise ValidationError(f"--path: the agent {agent.name} makes no prediction")
        if isinstance(agent, RoutesItself):
            agent.take_path(self.through_network)
            return agent
        return self.wrap(agent, building, agenda)


DIRECT = PredictionPath("direct", False, lambda agent, building, agenda: agent)
"""The prediction is the suggestion (the counting agents' own path)."""
NETWORK = PredictionPath("network", True, ThroughNetwork)
"""The prediction advises the thesis' network, which suggests (the triune agent's path)."""
PREDICTION_PATHS = {p.name: p for p in (DIRECT, NETWORK)}
"""Each path by its name."""
PATHS = tuple(PREDICTION_PATHS)
"""Their names, as ``--path`` takes them."""


def routed(agent: UserAgent, path: str, building: Building, agenda: Agenda | None) -> UserAgent:
    """``agent`` with its prediction reaching the user by the path named ``path``.

    Raises:
        ValidationError: an unknown path, or an agent that makes no prediction.
    """
    if path not in PREDICTION_PATHS:
        raise ValidationError(f"--path must be one of {', '.join(PATHS)}, got {path!r}")
    return PREDICTION_PATHS[path].route(agent, building, agenda)
