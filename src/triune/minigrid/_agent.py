"""The triune agent in a MiniGrid world: perceive, deliberate, act — from the observation alone.

Each step: the view is laid onto the agent's map; one search says what the agent can reach;
perception turns map and reach into propositions; when they change (or the behavior chosen
cannot go on), the behavior network, assembled for the mission and what has been seen,
deliberates until it selects a behavior; the motor plans that behavior's next action on the
map. A behavior's effect is what the map shows after it ran, so the loop closes through the
world.

The network runs in the thesis' mode (``spbn``) with its parameters: the behaviors here have
hard preconditions only, so the soft preconditions change nothing, and the spreading that
reaches a locked door's key through the door is the thesis' own.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from triune.bn import BehaviorNetwork, Parameters
from triune.minigrid._assembly import assemble
from triune.minigrid._map import GridMap
from triune.minigrid._mission import Mission, parse_mission
from triune.minigrid._motor import next_action
from triune.minigrid._perception import perceive, things
from triune.minigrid._reach import Reach

DELIBERATION = 100
"""The most network steps one decision may take."""


@dataclass
class Decision:
    """One selection: the step it was made at, the behavior, and the network steps it took."""

    step: int
    behavior: str | None
    network_steps: int
    state: frozenset[str] = field(default_factory=frozenset)


class GridAgent:
    """Perceives, deliberates and acts in one MiniGrid episode (see the module).

    Args:
        observation: The episode's first observation.
        parameters: The network's parameters (the thesis' by default).
    """

    def __init__(self, observation: Any, parameters: Parameters | None = None) -> None:
        self.map = GridMap(observation)
        self.mission: Mission = parse_mission(observation["mission"])
        self.parameters = parameters or Parameters()
        self.network: BehaviorNetwork | None = None
        self.behavior: str | None = None
        self.decisions: list[Decision] = []
        """Every selection, in order."""
        self.state: frozenset[str] = frozenset()
        self._seen: tuple[Any, ...] = ()

    def act(self) -> int:
        """The next action (a MiniGrid action number)."""
        reach = Reach(self.map)
        state = perceive(self.map, reach)
        seen = (tuple(things(self.map)), self.map.carrying)
        if self.network is None or seen != self._seen:
            self.network = assemble(self.mission, self.map, self.parameters)
            self._seen = seen
            self.behavior = None
        action = None
        if state == self.state and self.behavior is not None:
            action = next_action(self.behavior, self.map, reach)
        if action is None:
            self.state = state
            self.behavior = self._deliberate(state)
            action = None if self.behavior is None else next_action(self.behavior, self.map, reach)
        return 6 if action is None else action  # "done": nothing to do (the episode goes on)

    def observe(self, action: int, observation: Any) -> None:
        """After ``action``, the next observation."""
        self.map.update(action, observation)

    def _deliberate(self, state: frozenset[str]) -> str | None:
        network = self.network
        assert network is not None
        network.set_state(state)
        for k in range(DELIBERATION):
            result = network.step()
            if result.selected is not None:
                self.decisions.append(Decision(self.map.steps, result.selected, k + 1, state))
                return result.selected
        self.decisions.append(Decision(self.map.steps, None, DELIBERATION, state))
        return None
