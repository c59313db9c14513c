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

AGENTS = (
    "none",
    "thesis",
    "markov1",
    "ngram",
    "pomdp",
    "learning",
    "learning-network",
    "bayes",
    "oracle",
)
"""Every agent, in the tables' order."""
PREDICTING = ("markov1", "ngram", "pomdp", "learning", "bayes")
"""The agents with a confidence, whose suggestions a threshold can hold back."""
THRESHOLDS = (0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
"""The ``--min-confidence`` values of the curve."""
FIELDS = ("accepted", "interactions", "suggested", "wants")
"""What each run gives per day, in this order."""


def available_agents() -> tuple[str, ...]:
    """The agents this machine can run (``pomdp`` needs the extra ``pomdp``)."""
    return tuple(a for a in AGENTS if a != "pomdp" or not missing(["pomdp"]))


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


def make_agent(name: str, building: Building, profile: Any) -> UserAgent:
    """The agent ``name`` for ``profile``: predicting agents on the direct path."""
    if name == "learning":
        return LearningAgent(building, through_network=False)
    if name == "learning-network":
        return LearningAgent(building)
    return SIMULATED_AGENTS[name].for_user(building, None, profile)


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
    recorder = Recorder(make_agent(name, building, profile))
    out: dict[str, Any] = {
        "days": days_array(simulate_days(profile, building, recorder, days, seed))
    }
    if name in PREDICTING:
        curve = []
        for threshold in THRESHOLDS:
            gate = ConfidenceGate(ReplayAgent(recorder.suggestions), threshold)
            curve.append(days_array(simulate_days(profile, building, gate, days, seed)))
        out["curve"] = np.asarray(curve)
    return out
