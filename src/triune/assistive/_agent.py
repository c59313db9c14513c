"""The suggestion agent as a mind (thesis sections 3.3.1 and 4.5).

- body interface: :class:`ControllerInput` writes the controller's world state
  and goals into the behavior network's memories at the start of each cycle;
- central executive: the network's behaviors as codelets (:class:`~triune.bn.NetworkBinding`);
- :class:`SuggestionOutput` turns a selected DO_<action>_AT_<room> into the
  suggestion SU_<action>, written to the ``suggestion`` memory object and, as a
  JSON line, to a stream a user interface can follow.
"""

from __future__ import annotations

import json
from collections import deque
from typing import Any, TextIO

from triune.assistive._agenda import Agenda
from triune.assistive._assembly import assemble, suggestion_of
from triune.assistive._building import Building, load_building
from triune.assistive._controller import Controller, ObjectiveFeed
from triune.bn import NetworkBinding, Parameters, step_json
from triune.core import Codelet, Group, Mind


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
    """Turns each selected DO_<action>_AT_<room> into SU_<action>: a memory and a JSON line."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, stream: TextIO | None = None, prefix: str = "bn") -> None:
        super().__init__("suggestions", inputs=[f"{prefix}.selected"], outputs=["suggestion"])
        self.stream = stream
        self.prefix = prefix
        self.seen = 0
        self.made: list[dict[str, Any]] = []
        """Every suggestion so far: ``{"step", "suggestion", "behavior"}`` (steps from 0)."""

    def proc(self) -> None:
        """Publish the suggestion of the step, if the network selected a DO behavior."""
        selected = self.input(f"{self.prefix}.selected")
        if selected.version == self.seen:
            return
        self.seen = selected.version
        behavior = selected.info
        suggestion = suggestion_of(behavior) if behavior else None
        if suggestion is None:
            return
        mind = self.mind
        entry = {
            "step": (mind.step_count - 1) if mind is not None else None,
            "suggestion": suggestion,
            "behavior": behavior,
        }
        self.made.append(entry)
        self.write("suggestion", suggestion)
        if self.stream is not None:
            self.stream.write(json.dumps(entry) + "\n")
            self.stream.flush()


TRACE_KEEP = 10_000
"""How many recent steps a :class:`SuggestionAgent` keeps in its trace by default."""


class SuggestionAgent:
    """The assistive agent in a mind: controller, behaviors as codelets, suggestions out.

    Args:
        building: The building (the default one of Figure 4.4 if omitted).
        agenda: The user's agenda.
        parameters: The network's parameters (the defaults otherwise).
        stream: Where to write each suggestion as a JSON line.
        seed: The mind's seed.
        keep: How many recent steps :attr:`trace` keeps (so that the agent can run for
            days in bounded memory).

    Examples:
        >>> agent = SuggestionAgent()
        >>> agent.controller.at("HALL1")
        >>> agent.run(30)
        >>> agent.suggestions[0]["suggestion"]
        'SU_WATER'
    """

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
        self.building = building or load_building()
        self.controller = Controller(self.building, agenda=agenda)
        self.network = assemble(self.building, parameters)
        self.mind = Mind(seed=seed)
        self.mind.create_memory_object("suggestion", None, group=Group.BODY_INTERFACE)
        self.binding = NetworkBinding(
            self.mind, self.network, group=Group.CENTRAL_EXECUTIVE, keep=keep
        )
        first = self.binding.codelets[0]
        self.mind.insert_codelet(ControllerInput(self.controller), before=first)
        self.output = self.mind.insert_codelet(SuggestionOutput(stream))
        self.trace: deque[dict[str, Any]] = deque(maxlen=keep)
        """One object per recent step (at most ``keep``), as ``triune bn run --json`` prints
        them."""
        self._steps = 0

    @property
    def suggestions(self) -> list[dict[str, Any]]:
        """Every suggestion made so far."""
        return self.output.made

    def step(self) -> None:
        """One cognitive cycle: sense the controller, step the network, publish."""
        self.mind.step()
        selected, won = self.binding.history[-1]
        self.trace.append(
            step_json(
                self._steps,
                dict(self.binding.activation.info),
                self.binding.theta.info,
                selected,
                won,
                self.binding.state.info,
            )
        )
        self._steps += 1

    def run(self, steps: int) -> None:
        """Run ``steps`` cycles."""
        for _ in range(steps):
            self.step()
