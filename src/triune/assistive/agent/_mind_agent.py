"""The suggestion agent as a mind (thesis sections 3.3.1 and 4.5).

- body interface: :class:`ControllerInput` writes the controller's world state
  and goals into the behavior network's memories at the start of each cycle;
- central executive: the network's behaviors as codelets (:class:`~triune.bn.NetworkBinding`);
- :class:`SuggestionOutput` turns a selected DO_<action>_AT_<room> into the
  suggestion SU_<action>, written to the ``suggestion`` memory object; the agent hears
  the write and appends it, as a JSON line, to a stream a user interface can follow.

:class:`MindSuggestionAgent` is the agent so made; the same agent also runs on the network's
own engine, without a mind (:class:`~triune.assistive.agent.EngineSuggestionAgent`).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Mapping
from typing import ClassVar, TextIO

from triune.assistive.agent._agent import TRACE_KEEP, SuggestionAgent
from triune.assistive.world import Agenda, Building, Controller, ObjectiveFeed, suggestion_of
from triune.bn import NetworkBinding, Parameters, step_json
from triune.core import Codelet, Group, Memory, Mind


class ControllerInput(Codelet):
    """Body interface: the controller's state and objectives, into the network's memories."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, controller: Controller, prefix: str = "bn") -> None:
        super().__init__("controller", outputs=[f"{prefix}.state", f"{prefix}.goals"])
        self.controller = controller
        self.prefix = prefix
        self.objectives = ObjectiveFeed(controller)

    def proc(self) -> None:
        """Write the world state; add new objectives as once-only goals."""
        self.write(f"{self.prefix}.state", frozenset(self.controller.state()))
        new = self.objectives.new()
        if new:
            goals = self.output(f"{self.prefix}.goals")
            goals.info.add(once_only=new)
            self.write(f"{self.prefix}.goals", goals.info)


class SuggestionOutput(Codelet):
    """Turns each selected DO_<action>_AT_<room> into SU_<action>, in the ``suggestion`` memory.

    Args:
        stream: Deprecated, and gone in the next release: the :class:`SuggestionAgent`
            writes the stream now (given here, each suggestion is written to it too).
        prefix: The network's memories' prefix.
    """

    default_group = Group.BODY_INTERFACE

    def __init__(self, stream: TextIO | None = None, prefix: str = "bn") -> None:
        super().__init__("suggestions", inputs=[f"{prefix}.selected"], outputs=["suggestion"])
        if stream is not None:
            warnings.warn(
                "SuggestionOutput(stream) is deprecated and goes in the next release: give "
                "the stream to SuggestionAgent(stream=...)",
                DeprecationWarning,
                stacklevel=2,
            )
        self.stream = stream
        self.prefix = prefix
        self.seen = 0

    def proc(self) -> None:
        """Write the suggestion of the step, if the network selected a DO behavior."""
        selected = self.input(f"{self.prefix}.selected")
        if selected.version == self.seen:
            return
        self.seen = selected.version
        suggestion = suggestion_of(selected.info) if selected.info else None
        if suggestion is not None:
            self.write("suggestion", suggestion)
            if self.stream is not None:
                step = None if self.mind is None else self.mind.step_count - 1
                entry = {"step": step, "suggestion": suggestion, "behavior": selected.info}
                self.stream.write(json.dumps(entry) + "\n")


class MindSuggestionAgent(SuggestionAgent):
    """The agent as a :class:`~triune.core.Mind` (see the module's documentation).

    Its body interface is the controller (:class:`ControllerInput`) and the suggestions
    (:class:`SuggestionOutput`, writing the ``suggestion`` memory); its central executive is
    the behaviors as codelets (:class:`~triune.bn.NetworkBinding`). Arguments as
    :class:`~triune.assistive.agent.SuggestionAgent`'s, and ``seed``, the mind's seed.
    """

    backend: ClassVar[str] = "mind"

    def __init__(
        self,
        building: Building | None = None,
        *,
        agenda: Agenda | None = None,
        parameters: Parameters | None = None,
        stream: TextIO | None = None,
        seed: int = 0,
        keep: int = TRACE_KEEP,
    ) -> None:
        super().__init__(building, agenda=agenda, parameters=parameters, stream=stream, keep=keep)
        mind = self.mind = Mind(seed=seed)
        suggestion = mind.create_memory_object("suggestion", None, group=Group.BODY_INTERFACE)
        binding = self.binding = NetworkBinding(
            mind, self.network, group=Group.CENTRAL_EXECUTIVE, keep=keep
        )
        """The network's codelets in the mind."""
        mind.insert_codelet(ControllerInput(self.controller), before=binding.codelets[0])
        self.output = mind.insert_codelet(SuggestionOutput())
        suggestion.add_observer(self._suggestion_written)  # this memory only: no event bus

    def advise(self, weights: Mapping[str, float]) -> None:
        self.binding.advise(weights)

    def _step_network(self) -> None:
        self.mind.step()
        selected, won = self.binding.history[-1]
        b = self.binding
        self.trace.append(
            step_json(
                self.steps, dict(b.activation.info), b.theta.info, selected, won, b.state.info
            )
        )

    def _suggestion_written(self, suggestion: Memory) -> None:
        self._suggested(suggestion.info, self.binding.selected.info)
