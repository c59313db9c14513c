"""The suggestion agent: the controller feeding the behavior network, suggestions out.

:class:`SuggestionAgent` is what every agent does and holds; two classes run its network, step
for step the same: :class:`~triune.assistive.agent.MindSuggestionAgent` (a mind, as the thesis
describes it) and :class:`~triune.assistive.agent.EngineSuggestionAgent` (the network's own engine).
"""

from __future__ import annotations

import json
import warnings
from abc import ABCMeta, abstractmethod
from collections import deque
from collections.abc import Mapping
from typing import Any, ClassVar, TextIO

from triune._limits import brief
from triune.assistive.world import Agenda, Building, Controller, assemble, load_building
from triune.bn import Parameters
from triune.errors import ValidationError

TRACE_KEEP = 10_000
"""How many recent steps a :class:`SuggestionAgent` keeps in its trace by default."""

BACKENDS: dict[str, type[SuggestionAgent]] = {}
"""Each way to run an agent's network, by name: ``mind`` and ``engine``."""


def suggestion_agent(*args: Any, backend: str = "mind", **kwargs: Any) -> SuggestionAgent:
    """The agent of ``backend`` (``"mind"`` or ``"engine"``), made with the other arguments.

    Raises:
        ValidationError: an unknown backend.
    """
    if backend not in BACKENDS:
        raise ValidationError(
            f"suggestion agent: backend must be one of {', '.join(sorted(BACKENDS))}, "
            f"got {brief(backend)}"
        )
    return BACKENDS[backend](*args, **kwargs)


class _ByBackend(ABCMeta):
    """Deprecated, for one release: ``SuggestionAgent(..., backend=name)`` still makes one."""

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        if cls is SuggestionAgent:
            warnings.warn(
                "SuggestionAgent(...) is deprecated and goes in the next release: make a "
                "MindSuggestionAgent or an EngineSuggestionAgent, or call "
                "suggestion_agent(..., backend=...)",
                DeprecationWarning,
                stacklevel=2,
            )
            return suggestion_agent(*args, **kwargs)
        return super().__call__(*args, **kwargs)


class SuggestionAgent(metaclass=_ByBackend):
    """The assistive agent: what both of its backends do and hold.

    Each :meth:`step` gives the network the controller's world state (and any new objective,
    as a once-only goal) and runs it; a selected DO_<action>_AT_<room> is the suggestion
    SU_<action>. Two classes run it, step for step the same:

    - :class:`~triune.assistive.agent.MindSuggestionAgent`: a mind, as the thesis describes it;
    - :class:`~triune.assistive.agent.EngineSuggestionAgent`: the network's own engine, the fastest,
      for studies of thousands of runs.

    :func:`~triune.assistive.agent.suggestion_agent` makes either by its backend's name.

    Args:
        building: The building (the default one of Figure 4.4 if omitted).
        agenda: The user's agenda.
        parameters: The network's parameters (the defaults otherwise).
        stream: Where to write each suggestion as a JSON line.
        keep: How many recent steps :attr:`trace` keeps (so that the agent can run for
            days in bounded memory).

    Examples:
        >>> from triune.assistive.agent import MindSuggestionAgent
        >>> agent = MindSuggestionAgent()
        >>> agent.controller.at("HALL1")
        >>> agent.run(30)
        >>> agent.suggestions[0]["suggestion"]
        'SU_WATER'
    """

    backend: ClassVar[str]
    """The backend's name."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        BACKENDS[cls.backend] = cls

    def __init__(
        self,
        building: Building | None = None,
        *,
        agenda: Agenda | None = None,
        parameters: Parameters | None = None,
        stream: TextIO | None = None,
        keep: int = TRACE_KEEP,
    ) -> None:
        self.building = building or load_building()
        self.controller = Controller(self.building, agenda=agenda)
        self.network = assemble(self.building, parameters)
        self.stream = stream
        self.trace: deque[dict[str, Any]] = deque(maxlen=keep)
        """One object per recent step (at most ``keep``), as ``triune bn run --json`` prints
        them."""
        self.suggestions: list[dict[str, Any]] = []
        """Every suggestion so far: ``{"step", "suggestion", "behavior"}`` (steps from 0)."""
        self.steps = 0
        """How many steps the agent has run."""

    def step(self) -> str | None:
        """One step: sense the controller, step the network, publish.

        Returns:
            The suggestion made in this step (``"SU_<action>"``), or ``None``.
        """
        made = len(self.suggestions)
        self._step_network()
        self.steps += 1
        return self.suggestions[-1]["suggestion"] if len(self.suggestions) > made else None

    def run(self, steps: int) -> None:
        """Run ``steps`` steps."""
        for _ in range(steps):
            self.step()

    @abstractmethod
    def advise(self, weights: Mapping[str, float]) -> None:
        """A learner's advice for the network, from the next step on (``{}`` withdraws it).

        Each advised proposition (``DO_<action>``) is goal energy for the behaviors that add
        it (see ``docs/bn.md``).
        """

    @abstractmethod
    def _step_network(self) -> None:
        """Give the network the controller's state and run one step of it."""

    def _suggested(self, suggestion: str, behavior: str | None) -> None:
        entry = {"step": self.steps, "suggestion": suggestion, "behavior": behavior}
        self.suggestions.append(entry)
        if self.stream is not None:
            self.stream.write(json.dumps(entry) + "\n")
            self.stream.flush()
