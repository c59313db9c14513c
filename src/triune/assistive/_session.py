"""A user at the menu screen, with the suggestion agent behind it (thesis sections 4.4–4.5).

The session is the world the screen asks: the actions of the user's room, the rooms to go to,
and the agent's current suggestion. It turns the screen's selections into the controller's
world state (an action done, a trip planned) and moves the wheelchair along the planned path,
one room every ``travel_steps`` steps of the agent.
"""

from __future__ import annotations

import json
from collections import deque
from typing import Any, TextIO

from triune.assistive._agent import SuggestionAgent
from triune.assistive._controller import Controller
from triune.assistive._menu import MenuScreen, Selection, action_label
from triune.assistive._routine import Prediction, RoutineLearner, prediction_advice
from triune.errors import ValidationError

EVENTS_KEEP = 1_000
"""How many recent events (selections, arrivals, suggestions) a session keeps."""


class ScreenSession:
    """The screen, the agent and the simulated wheelchair, stepped together.

    Args:
        agent: The suggestion agent; say where the user is (``agent.controller.at``) first.
        travel_steps: Agent steps the wheelchair takes to reach the next room of a trip.
        log: Where to write each event (selection, arrival, suggestion) as a JSON line.
        sweep: The automatic sweep mode: the box moves by itself (:meth:`sweep_tick`), the
            user only selects, and Lock Screen stops the sweep.
        learner: A routine learner: each action done joins the day's wants, its prediction
            after them advises the agent's network, and a suggestion it predicted gives its
            reason ("After WATER then COFFEE you wanted RADIO 9 of 10 times").

    Examples:
        >>> agent = SuggestionAgent()
        >>> agent.controller.at("HALL1")
        >>> session = ScreenSession(agent)
        >>> session.run(30)
        >>> session.suggestion()
        'WATER'
        >>> for channel in ["move"] * 5 + ["select"]:
        ...     _ = session.command(channel)
        >>> session.events[-1]["event"], session.events[-1]["action"], session.screen.interactions
        ('do', 'WATER', 6)
    """

    def __init__(
        self,
        agent: SuggestionAgent,
        *,
        travel_steps: int = 30,
        log: TextIO | None = None,
        sweep: bool = False,
        learner: RoutineLearner | None = None,
    ) -> None:
        if agent.controller.room is None:
            raise ValidationError("screen session: say where the user is (controller.at) first")
        if travel_steps < 1:
            raise ValidationError(f"screen session: travel_steps must be >= 1, got {travel_steps}")
        self.agent = agent
        self.controller = agent.controller
        self.screen = MenuScreen(self, sweep=sweep)
        self.travel_steps = travel_steps
        self.log = log
        self.step = 0
        self.events: deque[dict[str, Any]] = deque(maxlen=EVENTS_KEEP)
        """Every event so far, oldest first: ``{"step", "event", ...}``."""
        self._suggested: str | None = None
        self._reason = ""
        self._read = len(agent.suggestions)
        self._travelled = 0
        self.learner = learner
        self.today: list[str] = []
        """The actions done today, for the learner."""
        self.prediction: Prediction | None = None
        """The learner's prediction of the next action (``None`` without one)."""
        self._advise()

    # -- what the screen asks ------------------------------------------------------------------

    @property
    def room(self) -> str:
        """The user's room."""
        assert self.controller.room is not None  # checked at construction
        return self.controller.room

    def actions_here(self) -> list[str]:
        """The actions of the user's room, in the building's order."""
        return list(self.agent.building.room(self.room).pois)

    def destinations(self) -> list[str]:
        """Every other room, in the building's order."""
        return [r for r in self.agent.building.room_names if r != self.room]

    def suggestion(self) -> str | None:
        """The action the agent suggests in this room, until the user does something."""
        return self._suggested

    # -- the loop ------------------------------------------------------------------------------

    def tick(self) -> None:
        """One step: the agent deliberates, and the wheelchair goes on along its path."""
        self.agent.step()
        self.step += 1
        for made in self.agent.suggestions[self._read :]:
            action = made["suggestion"].removeprefix("SU_")
            if made["behavior"].endswith(f"_AT_{self.room}") and action != self._suggested:
                self._suggested = action
                self._reason = (
                    self.prediction.reason()
                    if self.prediction is not None and self.prediction.want == action
                    else suggestion_reason(self.controller, action)
                )
                self._event("suggestion", action=action, behavior=made["behavior"])
        self._read = len(self.agent.suggestions)
        if self.controller.path:
            self._travelled += 1
            if self._travelled >= self.travel_steps:
                self._travelled = 0
                self.controller.at(self.controller.path[0])
                self._suggested = None
                if self.screen.menu.name == "do":  # its actions were the last room's
                    self.screen.home(f"Arrived in {self.room}")
                self._event("arrived", room=self.room)

    def run(self, steps: int) -> None:
        """Run ``steps`` ticks."""
        for _ in range(steps):
            self.tick()

    def sweep_tick(self) -> None:
        """One period of the automatic sweep (nothing unless the session sweeps)."""
        self.screen.sweep_tick()

    def command(self, channel: str) -> Selection | None:
        """A command on one of the screen's three channels; its selection is carried out."""
        selection = self.screen.command(channel)
        if selection is None:
            return None
        if selection.kind == "do":
            self.controller.mark_done(selection.value)
            self._suggested = None
            self.today.append(selection.value)
            self._advise()
            self._event("do", action=selection.value, suggested=selection.suggested)
        elif selection.kind == "go_to":
            path = self.controller.plan_to(selection.value)
            self._travelled = 0
            self._event("go_to", room=selection.value, path=path)
        else:
            self._event("request", option=selection.value)
        return selection

    def new_day(self) -> None:
        """The day is over: the learner learns from it, and a new one begins."""
        if self.learner is not None:
            self.learner.record_day(self.today)
        self.today = []
        self._advise()

    def _advise(self) -> None:
        if self.learner is None:
            return
        self.prediction = self.learner.predict(self.today)
        self.agent.advise(prediction_advice(self.prediction, self.agent.network.parameters))

    def view(self) -> dict[str, Any]:
        """Everything a user interface shows, as JSON."""
        return {
            **self.screen.view(),
            "step": self.step,
            "room": self.room,
            "path": list(self.controller.path),
            "suggestion": self._suggested,
            "reason": self._reason if self._suggested is not None else "",
            "objectives": [a for a in self.controller.objectives if a not in self.controller.done],
            "done": sorted(self.controller.done),
            "events": list(self.events)[-8:],
        }

    def _event(self, kind: str, **fields: Any) -> None:
        entry = {"step": self.step, "event": kind, **fields}
        self.events.append(entry)
        if self.log is not None:
            self.log.write(json.dumps(entry) + "\n")
            self.log.flush()


def suggestion_reason(controller: Controller, action: str) -> str:
    """Why the agent suggests ``action``, in one short line, from what its network sees.

    An objective the user gave, the agenda's time for it, or else that the room offers it.
    """
    label = action_label(action)
    parts = []
    if action in controller.objectives and action not in controller.done:
        parts.append(f"you asked for {label}")
    if controller.time is not None and action in controller.agenda.actions_at(controller.time):
        parts.append(f"your agenda says it is time for {label}")
    if not parts:
        parts.append(f"{label} can be had here, in {controller.room}")
    text = "; ".join(parts)
    return text[:1].upper() + text[1:]
