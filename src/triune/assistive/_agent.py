"""The suggestion agent as a mind (thesis sections 3.3.1 and 4.5).

- body interface: :class:`ControllerInput` writes the controller's world state
  and goals into the behavior network's memories at the start of each cycle;
- central executive: the network's behaviors as codelets (:class:`~triune.bn.NetworkBinding`);
- :class:`SuggestionOutput` turns a selected DO_<action>_AT_<room> into the
  suggestion SU_<action>, written to the ``suggestion`` memory object; the agent hears
  the write and appends it, as a JSON line, to a stream a user interface can follow.

The same agent also runs on the network's own engine, without a mind.
"""

from __future__ import annotations

import json
import warnings
from collections import deque
from collections.abc import Mapping
from typing import Any, TextIO

from triune._limits import brief
from triune.assistive._agenda import Agenda
from triune.assistive._assembly import assemble, suggestion_of
from triune.assistive._building import Building, load_building
from triune.assistive._controller import Controller, ObjectiveFeed
from triune.bn import NetworkBinding, NetworkStepped, Parameters, StepResult, step_json
from triune.core import Codelet, Event, Group, MemoryWritten, Mind
from triune.errors import ValidationError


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


TRACE_KEEP = 10_000
"""How many recent steps a :class:`SuggestionAgent` keeps in its trace by default."""

BACKENDS = ("mind", "engine")
"""How a :class:`SuggestionAgent` runs its network: as codelets of a mind, or on its own."""


class SuggestionAgent:
    """The assistive agent: the controller feeding the behavior network, suggestions out.

    Each step gives the network the controller's world state (and any new objective, as a
    once-only goal) and runs it; a selected DO_<action>_AT_<room> is the suggestion
    SU_<action>. Two backends run the very same network, step for step:

    - ``"mind"`` (the default): a :class:`~triune.core.Mind` whose body interface is the
      controller (:class:`ControllerInput`) and the suggestions (:class:`SuggestionOutput`,
      writing the ``suggestion`` memory), and whose central executive is the behaviors as
      codelets (:class:`~triune.bn.NetworkBinding`);
    - ``"engine"``: the network's own :meth:`~triune.bn.BehaviorNetwork.step`, with no mind
      around it: the fastest, for studies of thousands of runs.

    Args:
        building: The building (the default one of Figure 4.4 if omitted).
        backend: ``"mind"`` or ``"engine"``.
        agenda: The user's agenda.
        parameters: The network's parameters (the defaults otherwise).
        stream: Where to write each suggestion as a JSON line.
        seed: The mind's seed (the engine draws nothing at random).
        keep: How many recent steps :attr:`trace` keeps (so that the agent can run for
            days in bounded memory).

    Raises:
        ValidationError: an unknown backend.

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
        backend: str = "mind",
        agenda: Agenda | None = None,
        parameters: Parameters | None = None,
        stream: TextIO | None = None,
        seed: int = 0,
        keep: int = TRACE_KEEP,
    ) -> None:
        if backend not in BACKENDS:
            raise ValidationError(
                f"suggestion agent: backend must be one of {', '.join(BACKENDS)}, "
                f"got {brief(backend)}"
            )
        self.backend = backend
        self.building = building or load_building()
        self.controller = Controller(self.building, agenda=agenda)
        self.network = assemble(self.building, parameters)
        self.stream = stream
        self.trace: deque[dict[str, Any]] = deque(maxlen=keep)
        """One object per recent step (at most ``keep``), as ``triune bn run --json`` prints
        them."""
        self.suggestions: list[dict[str, Any]] = []
        """Every suggestion so far: ``{"step", "suggestion", "behavior"}`` (steps from 0)."""
        self._steps = 0
        self.mind: Mind | None = None
        """The mind (``"mind"`` backend), else ``None``."""
        self.binding: NetworkBinding | None = None
        """The network's codelets in the mind (``"mind"`` backend), else ``None``."""
        self.last_result: StepResult | None = None
        """The engine's latest step, with every term (``"engine"`` backend), else ``None``."""
        if backend == "mind":
            self._build_mind(seed, keep)
        else:
            self.objectives = ObjectiveFeed(self.controller)
            self.network.events.subscribe(self._engine_stepped, kinds=[NetworkStepped])

    def _build_mind(self, seed: int, keep: int) -> None:
        mind = self.mind = Mind(seed=seed)
        mind.create_memory_object("suggestion", None, group=Group.BODY_INTERFACE)
        binding = self.binding = NetworkBinding(
            mind, self.network, group=Group.CENTRAL_EXECUTIVE, keep=keep
        )
        mind.insert_codelet(ControllerInput(self.controller), before=binding.codelets[0])
        self.output = mind.insert_codelet(SuggestionOutput())
        mind.events.subscribe(self._suggestion_written, kinds=[MemoryWritten])

    def step(self) -> str | None:
        """One step: sense the controller, step the network, publish.

        Returns:
            The suggestion made in this step (``"SU_<action>"``), or ``None``.
        """
        made = len(self.suggestions)
        if self.binding is not None:
            assert self.mind is not None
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
        else:
            self.network.set_state(self.controller.state())
            new = self.objectives.new()
            if new:
                self.network.goals.add(once_only=new)
            self.network.step()
        self._steps += 1
        return self.suggestions[-1]["suggestion"] if len(self.suggestions) > made else None

    def advise(self, weights: Mapping[str, float]) -> None:
        """A learner's advice for the network, from the next step on (``{}`` withdraws it).

        Each advised proposition (``DO_<action>``) is goal energy for the behaviors that add
        it, on either backend (see ``docs/bn.md``).
        """
        if self.binding is not None:
            self.binding.advise(weights)
        else:
            self.network.advise(weights)

    def run(self, steps: int) -> None:
        """Run ``steps`` steps."""
        for _ in range(steps):
            self.step()

    def _engine_stepped(self, event: Event) -> None:
        assert isinstance(event, NetworkStepped)
        result = self.last_result = event.result
        self.trace.append(result.to_json() | {"step": self._steps})
        suggestion = suggestion_of(result.selected) if result.selected else None
        if suggestion is not None:
            self._suggested(suggestion, result.selected)

    def _suggestion_written(self, event: Event) -> None:
        assert isinstance(event, MemoryWritten)
        if event.memory == "suggestion" and self.binding is not None:
            self._suggested(event.value, self.binding.selected.info)

    def _suggested(self, suggestion: str, behavior: str | None) -> None:
        entry = {"step": self._steps, "suggestion": suggestion, "behavior": behavior}
        self.suggestions.append(entry)
        if self.stream is not None:
            self.stream.write(json.dumps(entry) + "\n")
            self.stream.flush()
