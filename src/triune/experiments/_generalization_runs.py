"""The assistive-generalization experiment's runs: one generated user, one agent, one seed.

Every predicting agent's suggestion is its prediction itself (the direct path), so that the
accept rates compare predictions; ``learning-network`` is the triune agent as it reaches a
user, GLAS' prediction advising the thesis' network, beside it. A run also records, for each
want, the suggestion and the agent's confidence in it; shown again through a
:class:`~triune.assistive.users.ConfidenceGate` on the same wants and interface errors, they
give what each ``--min-confidence`` would have cost and saved, without running the agent
again (no agent here changes its suggestions with what was accepted).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from triune._extras import missing
from triune.assistive.agent import LearningAgent, Moment
from triune.assistive.users import (
    SIMULATED_AGENTS,
    ConfidenceGate,
    Day,
    UserAgent,
    parse_profile,
    simulate_days,
)
from triune.assistive.world import Agenda, Building, load_building


@dataclass(frozen=True)
class Contender:
    """An agent of the study: how it is made for a user, and what it needs.

    Attributes:
        name: How the tables name it.
        make: A fresh agent for a user of the building (its true profile given).
        predicting: Whether it says how sure it is (so a threshold can hold it back).
        extras: The extras it needs installed.
    """

    name: str
    make: Callable[[Building, Any], UserAgent]
    predicting: bool = False
    extras: tuple[str, ...] = ()


def _registered(name: str, predicting: bool = False) -> Contender:
    agent = SIMULATED_AGENTS[name]
    extras = tuple(getattr(agent, "extras", ()))
    return Contender(name, lambda b, p: agent.for_user(b, None, p), predicting, extras)


CONTENDERS = (
    _registered("none"),
    _registered("thesis"),
    _registered("markov1", True),
    _registered("ngram", True),
    _registered("pomdp", True),
    Contender("learning", lambda b, p: LearningAgent(b, through_network=False), True),
    Contender("learning-network", lambda b, p: LearningAgent(b)),
    _registered("bayes", True),
    _registered("oracle"),
)
"""Every agent, in the tables' order: the predicting ones on the direct path, and the triune
agent through its network beside them."""
AGENTS = tuple(c.name for c in CONTENDERS)
"""Their names."""
BY_NAME = {c.name: c for c in CONTENDERS}
"""Each by its name (a run's task names its agent, so that it crosses to another process)."""
THRESHOLDS = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
"""The ``--min-confidence`` values of the curve."""
FIELDS = ("accepted", "interactions", "suggested", "wants")
"""What each run gives per day, in this order."""


def available_agents() -> tuple[str, ...]:
    """The agents this machine can run (those whose extras are installed)."""
    return tuple(c.name for c in CONTENDERS if not missing(c.extras))


class ReplayAgent:
    """Suggests what a run suggested, with the confidence it had (for the threshold curve)."""

    name: ClassVar[str] = "replay"

    def __init__(self, suggestions: list[tuple[str | None, float]]) -> None:
        self.suggestions = suggestions
        self.confidence = 0.0
        self._next = 0

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: object = None
    ) -> UserAgent:
        """Made from a run's suggestions, not for a user."""
        return cls([])

    def suggest(self, moment: Moment) -> str | None:
        """The next recorded suggestion."""
        made, self.confidence = self.suggestions[self._next]
        self._next += 1
        return made

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Needs nothing."""


class Recorder:
    """Passes an agent's suggestions on, keeping each with the agent's confidence."""

    name: ClassVar[str] = "recorded"

    def __init__(self, agent: UserAgent) -> None:
        self.agent = agent
        self.suggestions: list[tuple[str | None, float]] = []

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: object = None
    ) -> UserAgent:
        """Made around an agent, not for a user (it records suggesting nothing)."""
        return cls(SIMULATED_AGENTS["none"].for_user(building, agenda))

    def suggest(self, moment: Moment) -> str | None:
        made = self.agent.suggest(moment)
        self.suggestions.append((made, float(getattr(self.agent, "confidence", 1.0))))
        return made

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        self.agent.observe(moment, want, accepted)


def days_array(days: list[Day]) -> np.ndarray:
    """Each day's :data:`FIELDS`, days × fields."""
    return np.asarray(
        [(d.accepted, d.interactions, d.suggested, d.wants) for d in days], dtype=np.float64
    )


def run_one(task: tuple[dict[str, Any], str, int, int]) -> dict[str, Any]:
    """One user, one agent, one seed: its days, and the threshold curve's runs."""
    data, name, seed, days = task
    building = load_building()
    profile = parse_profile(data, building, f"<generated user {data['name']}>")
    contender = BY_NAME[name]
    recorder = Recorder(contender.make(building, profile))
    out: dict[str, Any] = {
        "days": days_array(simulate_days(profile, building, recorder, days, seed))
    }
    if contender.predicting:
        curve = []
        for threshold in THRESHOLDS:
            gate = ConfidenceGate(ReplayAgent(recorder.suggestions), threshold)
            curve.append(days_array(simulate_days(profile, building, gate, days, seed)))
        out["curve"] = np.asarray(curve)
    return out
