"""Names kept for one release after they moved, each with a deprecation warning."""

from __future__ import annotations

import warnings

from triune.assistive.agent._engine_agent import EngineSuggestionAgent
from triune.assistive.world import Agenda, Building
from triune.bn import Parameters, StepResult


class Suggester:
    """Deprecated, and gone in the next release: use ``SuggestionAgent(backend="engine")``.

    The agent on the network's own engine; :meth:`step` returns the step's result and the
    suggestion made.
    """

    def __init__(
        self,
        building: Building,
        *,
        agenda: Agenda | None = None,
        parameters: Parameters | None = None,
    ) -> None:
        warnings.warn(
            "Suggester is deprecated and goes in the next release: use "
            "SuggestionAgent(building, backend='engine'), whose step() returns the suggestion",
            DeprecationWarning,
            stacklevel=2,
        )
        self.agent = EngineSuggestionAgent(building, agenda=agenda, parameters=parameters)
        self.controller = self.agent.controller
        self.network = self.agent.network

    def step(self) -> tuple[StepResult, str | None]:
        """One step; returns its result and the suggestion made (``None`` if none)."""
        suggestion = self.agent.step()
        result = self.agent.last_result
        assert result is not None
        return result, suggestion
