"""The world's timeline of a network file, written into a mind's network memories."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from triune.bn._goals import Goals
from triune.bn._modes import NetworkMode, StateValue, network_mode
from triune.bn._scenario import TimelineEvent
from triune.core import Codelet, Group


class TimelineInput(Codelet):
    """Body interface: the world's timeline of a scenario, written into the network's memories.

    At its n-th turn it applies the timeline events of step n (from 0) to the state and goals
    memories, as :meth:`Scenario.step` applies them to the engine before step n.

    Args:
        timeline: The scenario's events.
        prefix: The network's memories' prefix.
        mode: The network's mode (what its state memory holds).
    """

    default_group = Group.BODY_INTERFACE

    def __init__(
        self,
        timeline: Sequence[TimelineEvent],
        prefix: str = "bn",
        *,
        mode: NetworkMode | None = None,
    ) -> None:
        super().__init__("timeline", outputs=[f"{prefix}.state", f"{prefix}.goals"])
        self.prefix = prefix
        self.mode = mode or network_mode("spbn")
        self.timeline = tuple(sorted(timeline, key=lambda e: e.step))
        self.steps = 0
        """How many steps it has applied the timeline for."""

    def proc(self) -> None:
        """Apply the events due at this step."""
        due = [e for e in self.timeline if e.step == self.steps]
        self.steps += 1
        for event in due:
            if event.set or event.unset:
                self.write(f"{self.prefix}.state", self._changed(event))
            if event.goals or event.remove_goals:
                goals: Goals = self.read(f"{self.prefix}.goals").copy()
                if event.goals:
                    goals.add(**event.goals)
                if event.remove_goals:
                    goals.remove(event.remove_goals)
                self.write(f"{self.prefix}.goals", goals)

    def _changed(self, event: TimelineEvent) -> StateValue:
        before = self.mode.truth_of(self.read(f"{self.prefix}.state"))
        truth = {**before, **dict.fromkeys(event.set, 1.0), **event.truth}
        return self.mode.state_value(
            {p: v for p, v in truth.items() if p not in event.unset and v > 0.0}
        )

    def state(self) -> dict[str, Any]:
        """What it keeps of its own: the steps applied."""
        return {"steps": self.steps}

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.steps = int(state["steps"])
