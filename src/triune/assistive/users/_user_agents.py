"""The agents a simulated user is helped by: what each suggests before a want.

- ``none`` suggests nothing;
- ``thesis`` is the thesis' agent (:class:`~triune.assistive.agent.EngineSuggestionAgent`):
  it knows the user's room, the time and the agenda, and deliberates until it suggests;
- ``markov1`` suggests the want that has most often followed the last one (the first want
  of a day: the most frequent first want), counted over every day so far;
- ``ngram`` counts what followed each of the last one, two and three wants (and the day's
  start) over the last 14 days, and suggests the most frequent follower of the longest of
  them seen at least twice (back-off, as prediction by partial matching does);
- ``learning`` is GLAS and the thesis' network together
  (:class:`~triune.assistive.agent.LearningAgent`);
- ``bayes`` knows the user's true profile and suggests the want it makes most probable: no
  agent that does not know the coming want can do better on average, so it is the ceiling
  every other is read against;
- ``oracle`` suggests the true next want: an upper bound no real agent can reach.

``markov1``, ``ngram`` and ``bayes`` suggest their prediction directly (as ``oracle`` does);
``learning`` puts GLAS' prediction into the thesis' network as advice.

Each is a class of the :class:`UserAgent` protocol, registered by its name
(:func:`register_user_agent`): a new agent is one class.
"""

from __future__ import annotations

from collections import Counter, deque
from collections.abc import Mapping
from typing import ClassVar, Protocol, TypeVar

from triune.assistive.agent import WINDOW, EngineSuggestionAgent, LearningAgent, Moment
from triune.assistive.users._profile import SimulatedUser
from triune.assistive.world import Agenda, Building
from triune.errors import ValidationError

DELIBERATION = 50
"""The most steps the thesis' agent deliberates before each want."""
NGRAM_ORDER = 3
"""The longest context ``ngram`` counts (the day's start counting as a want)."""
NGRAM_LEAST = 2
"""How often ``ngram`` must have seen a context to predict from it."""


class UserAgent(Protocol):
    """What the simulation asks of an agent."""

    name: ClassVar[str]
    """How the command line and the studies name it."""

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> UserAgent:
        """A fresh agent for a user of ``building`` with ``agenda``.

        ``profile`` is the user's true profile: only ``bayes`` reads it.
        """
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
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> UserAgent:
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
    confidence: float = 1.0
    """How sure its latest suggestion is: always."""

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
        self.confidence = 0.0
        """The share of its counts its latest suggestion had (0: it suggested nothing)."""

    def suggest(self, moment: Moment) -> str | None:
        """The most frequent follower of the last want (ties: the first in name order)."""
        seen = self.counts.get(moment.history[-1] if moment.history else None)
        return self._confident(seen)

    def _confident(self, seen: Counter[str] | None) -> str | None:
        """The most counted of ``seen``, and its share as the confidence."""
        if not seen:
            self.confidence = 0.0
            return None
        best = _most(seen)
        self.confidence = seen[best] / sum(seen.values())
        return best

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Count the want after the last one."""
        last = moment.history[-1] if moment.history else None
        self.counts.setdefault(last, Counter())[want] += 1


def _most(counts: Mapping[str, float]) -> str:
    """The want counted most (ties: the first in name order)."""
    return min(counts, key=lambda want: (-counts[want], want))


class NgramAgent(_NeedsNothing):
    """Variable-order counting with back-off over the last ``window`` days.

    Before each want it looks at the day's start and wants so far, and tries the contexts of
    the last ``order``, ``order`` − 1, …, 1 tokens (the day's start is a token), then none
    (every want's frequency): the first context seen at least ``least`` times in the window
    gives its most frequent follower (ties: the first in name order).

    Args:
        order: The longest context, in wants (the day's start counting as one).
        least: How often a context must have been seen to be used.
        window: How many days back it counts, today included.
    """

    name: ClassVar[str] = "ngram"

    def __init__(self, order: int = NGRAM_ORDER, least: int = NGRAM_LEAST, window: int = WINDOW):
        self.order, self.least, self.window = order, least, window
        self.days: deque[tuple[int, list[str]]] = deque()
        """The days in the window: (day, its wants so far)."""
        self.confidence = 0.0
        """The share its latest suggestion had of its context's counts (0: none)."""

    def counts(self, context: tuple[str | None, ...]) -> Counter[str]:
        """What followed ``context`` (``None``: the day's start) in the window."""
        k = len(context)
        out: Counter[str] = Counter()
        for _, wants in self.days:
            tokens: list[str | None] = [None, *wants]
            for i in range(max(k, 1), len(tokens)):  # the day's start follows nothing
                if tuple(tokens[i - k : i]) == context:
                    out[tokens[i]] += 1  # type: ignore[index]
        return out

    def suggest(self, moment: Moment) -> str | None:
        """The most frequent follower of the longest context seen often enough."""
        self._forget_before(moment.day)
        tokens: tuple[str | None, ...] = (None, *moment.history)
        for k in range(min(self.order, len(tokens)), -1, -1):
            seen = self.counts(tokens[len(tokens) - k :] if k else ())
            if sum(seen.values()) >= (self.least if k else 1):
                best = _most(seen)
                self.confidence = seen[best] / sum(seen.values())
                return best
        self.confidence = 0.0
        return None

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Add the want to the day's."""
        self._forget_before(moment.day)
        if not self.days or self.days[-1][0] != moment.day:
            self.days.append((moment.day, []))
        self.days[-1][1].append(want)

    def _forget_before(self, day: int) -> None:
        """Drop the days that are no longer in the window that ends on ``day``."""
        while self.days and self.days[0][0] <= day - self.window:
            self.days.popleft()


class BayesAgent:
    """Knows the user's true profile: suggests the want it makes most probable.

    For a real activity log there is no true profile: its odds are the counts of the whole
    log (an in-sample ceiling, :meth:`~triune.assistive.users.ActivityLog.odds`).

    Args:
        profile: The user's profile (the routine of each day), or an activity log.
    """

    name: ClassVar[str] = "bayes"

    def __init__(self, profile: SimulatedUser) -> None:
        self.profile = profile
        self.confidence = 0.0
        """The probability of its latest suggestion."""

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> UserAgent:
        if profile is None:
            raise ValidationError("the agent bayes needs the user's profile (it is the ceiling)")
        return cls(profile)

    def suggest(self, moment: Moment) -> str | None:
        """The most probable next want after the day's wants so far (ties: name order)."""
        odds = self.profile.odds(moment.history, moment.day)
        best = _most(odds)
        self.confidence = float(odds[best])
        return best

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Needs nothing."""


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
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> UserAgent:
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


for _agent in (
    NoAgent,
    ThesisAgent,
    Markov1Agent,
    NgramAgent,
    LearningAgent,
    BayesAgent,
    OracleAgent,
):
    register_user_agent(_agent)
