"""The suggestion agent on the network's own engine, with no mind around it."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar, TextIO

from triune.assistive.agent._agent import TRACE_KEEP, SuggestionAgent
from triune.assistive.world import Agenda, Building, ObjectiveFeed, suggestion_of
from triune.bn import NetworkStepped, Parameters, StepResult
from triune.core import Event


class EngineSuggestionAgent(SuggestionAgent):
    """The agent on the network's own :meth:`~triune.bn.BehaviorNetwork.step`.

    The same network and the same steps as :class:`~triune.assistive.agent.MindSuggestionAgent`,
    without a mind: the fastest, for studies of thousands of runs. Arguments as
    :class:`~triune.assistive.agent.SuggestionAgent`'s.
    """

    backend: ClassVar[str] = "engine"

    def __init__(
        self,
        building: Building | None = None,
        *,
        agenda: Agenda | None = None,
        parameters: Parameters | None = None,
        stream: TextIO | None = None,
        keep: int = TRACE_KEEP,
    ) -> None:
        super().__init__(building, agenda=agenda, parameters=parameters, stream=stream, keep=keep)
        self.objectives = ObjectiveFeed(self.controller)
        self.last_result: StepResult | None = None
        """The latest step, with every term (``None`` before the first)."""
        self.network.events.subscribe(self._stepped, kinds=[NetworkStepped])

    def advise(self, weights: Mapping[str, float]) -> None:
        self.network.advise(weights)

    def _step_network(self) -> None:
        self.network.set_state(self.controller.state())
        new = self.objectives.new()
        if new:
            self.network.goals.add(once_only=new)
        self.network.step()

    def _stepped(self, event: Event) -> Any:
        assert isinstance(event, NetworkStepped)
        result = self.last_result = event.result
        self.trace.append(result.to_json() | {"step": self.steps})
        suggestion = suggestion_of(result.selected) if result.selected else None
        if suggestion is not None:
            self._suggested(suggestion, result.selected)
