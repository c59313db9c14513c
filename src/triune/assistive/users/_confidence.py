"""What the user keeps in control: a suggestion shown only when its agent is sure enough.

Patients value being in control (the thesis' specialists say so); a wrong suggestion costs a
BCI user the attention of reading it. :class:`ConfidenceGate` wraps a predicting agent and
shows its suggestion only when the agent's confidence in it (its ``confidence``: the share of
its counts, the profile's probability, GLAS' node's share) is at least ``min_confidence``.
"""

from __future__ import annotations

from typing import ClassVar, Protocol, cast

from triune._checks import finite
from triune.assistive.agent import Moment
from triune.assistive.users._user_agents import UserAgent
from triune.assistive.world import Agenda, Building
from triune.errors import ValidationError


class PredictingAgent(UserAgent, Protocol):
    """An agent that says how sure its latest suggestion was."""

    confidence: float
    """From 0 to 1: the latest suggestion's share of its counts, or its probability."""


class ConfidenceGate:
    """Shows ``agent``'s suggestions whose confidence is at least ``min_confidence``.

    Args:
        agent: A predicting agent (one with a ``confidence`` after each suggestion).
        min_confidence: From 0 (every suggestion) to 1 (only sure ones).

    Raises:
        ValidationError: ``agent`` says nothing of its confidence, or the threshold is not in
            [0, 1].
    """

    name: ClassVar[str] = "gated"

    def __init__(self, agent: UserAgent, min_confidence: float) -> None:
        if not hasattr(agent, "confidence"):
            raise ValidationError(
                f"--min-confidence: the agent {agent.name} makes no prediction to be sure of"
            )
        self.agent = cast(PredictingAgent, agent)
        self.min_confidence = finite(min_confidence, "agent", "--min-confidence", 0.0, 1.0)
        self.withheld = 0
        """How many suggestions it did not show."""

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: object = None
    ) -> UserAgent:
        """Not made for a user: a gate wraps an agent made for one."""
        raise ValidationError("a gate wraps an agent: ConfidenceGate(agent, min_confidence)")

    def suggest(self, moment: Moment) -> str | None:
        """The agent's suggestion when it is sure enough of it, else ``None``."""
        made = self.agent.suggest(moment)
        if made is not None and self.agent.confidence < self.min_confidence:
            self.withheld += 1
            return None
        return made

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """What the agent learns from the want."""
        self.agent.observe(moment, want, accepted)
