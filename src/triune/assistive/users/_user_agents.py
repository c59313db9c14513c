"""The agents a simulated user is helped by: what each suggests before a want.

- ``none`` suggests nothing;
- ``thesis`` is the thesis' agent (:class:`~triune.assistive.agent.EngineSuggestionAgent`):
  it knows the user's room, the time and the agenda, and deliberates until it suggests;
- ``markov1`` suggests the want that has most often followed the last one (the first want
  of a day: the most frequent first want), counted over every day so far;
- ``learning`` is GLAS and the thesis' network together
  (:class:`~triune.assistive.agent.LearningAgent`);
- ``oracle`` suggests the true next want: an upper bound.

Each is a class of the :class:`UserAgent` protocol, registered by its name
(:func:`register_user_agent`): a new agent is one class.
"""

from __future__ import annotations

from collections import Counter
from typing import ClassVar, Protocol, TypeVar

from triune.assistive.agent import EngineSuggestionAgent, LearningAgent, Moment
from triune.assistive.world import Agenda, Building
from triune.errors import ValidationError

DELIBERATION = 50
"""The most steps the thesis' agent deliberates before each want."""


class UserAgent(Protocol):
    """What the simulation asks of an agent."""

    name: ClassVar[str]
    """How the command line and the studies name it."""

    @classmethod
    def for_user(cls, building: Building, agenda: Agenda | None) -> UserAgent:
        """A fresh agent for a user of ``building`` with ``agenda``."""
        ...

    def suggest(self, moment: Moment) -> str | None:
        """The action it suggests before the want, or ``None``."""
        ...

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """What the user wanted and whether the suggestion was taken."""
        ...


SIMULATED_AGENTS: dict[str, type[UserAgent]] = {}
"""Each agent a simulation can use, by name (``SIMULATED_AGENTS[name].for_user(...)``)."""
Agent = TypeVar("Agent", bound=type[UserAgent])


def register_user_agent(agent: Agent) -> Agent:
    """Make the agent class known by its ``name`` (a class decorator)."""
    if agent.name in SIMULATED_AGENTS and SIMULATED_AGENTS[agent.name] is not agent:
        raise ValidationError(f"simulated agents: {agent.name!r} is registered already")
    SIMULATED_AGENTS[agent.name] = agent
    return agent


class _NeedsNothing:
    """An agent made without the building or the agenda."""

    @classmethod
    def for_user(cls, building: Building, agenda: Agenda | None) -> UserAgent:
        agent: UserAgent = cls()  # type: ignore[assignment]
        return agent


class NoAgent(_NeedsNothing):
    """Suggests nothing."""

    name: ClassVar[str] = "none"

    def suggest(self, moment: Moment) -> str | None:
        """Nothing."""
        return None

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Learns nothing."""


class OracleAgent(_NeedsNothing):
    """Suggests the true next want."""

    name: ClassVar[str] = "oracle"

    def suggest(self, moment: Moment) -> str | None:
        """The want itself."""
        return moment.want

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Needs nothing."""


class Markov1Agent(_NeedsNothing):
    """Suggests the most frequent next want after the last one, counted over the days."""

    name: ClassVar[str] = "markov1"

    def __init__(self) -> None:
        self.counts: dict[str | None, Counter[str]] = {}
        """Per last want (``None``: the day's start), how often each want came next."""

    def suggest(self, moment: Moment) -> str | None:
        """The most frequent follower of the last want (ties: the first in name order)."""
        seen = self.counts.get(moment.history[-1] if moment.history else None)
        if not seen:
            return None
        return min(seen, key=lambda want: (-seen[want], want))

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Count the want after the last one."""
        last = moment.history[-1] if moment.history else None
        self.counts.setdefault(last, Counter())[want] += 1


class ThesisAgent:
    """The thesis' agent: the user's room, the time and the agenda, and its network.

    As in the thesis, PERFORM_GOTO_SUGGESTION stays false: with it true the GO behaviors,
    always executable, win the selections, and in a trial (a routine of coffee, water and
    radio from ROOM3, two days) the network made no suggestion in 50 steps before any want.
    The simulation moves the wheelchair itself. Each day starts afresh (nothing done yet);
    the network's activations go on from the day before.

    Args:
        building: The building.
        agenda: The user's agenda.
        deliberation: The most steps it deliberates before each want.
    """

    name: ClassVar[str] = "thesis"

    def __init__(
        self, building: Building, agenda: Agenda | None = None, deliberation: int = DELIBERATION
    ) -> None:
        self.agent = EngineSuggestionAgent(building, agenda=agenda)
        self.deliberation = deliberation
        self._day = 0

    @classmethod
    def for_user(cls, building: Building, agenda: Agenda | None) -> UserAgent:
        return cls(building, agenda)

    def suggest(self, moment: Moment) -> str | None:
        """Deliberate until the network suggests (at most ``deliberation`` steps)."""
        controller = self.agent.controller
        if moment.day != self._day:
            self._day = moment.day
            controller.done.clear()
        controller.at(moment.room)
        controller.set_time(moment.time)
        for _ in range(self.deliberation):
            made = self.agent.step()
            if made is not None:
                return made.removeprefix("SU_")
        return None

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """The want is done."""
        self.agent.controller.mark_done(want)


for _agent in (NoAgent, ThesisAgent, Markov1Agent, LearningAgent, OracleAgent):
    register_user_agent(_agent)
