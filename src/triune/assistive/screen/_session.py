"""A user at the menu screen, with the suggestion agent behind it (thesis sections 4.4–4.5).

The session is the world the screen asks: the actions of the user's room, the rooms to go to,
and the agent's current suggestion. It turns the screen's selections into the controller's
world state (an action done, a trip planned) and moves the wheelchair along the planned path,
one room every ``travel_steps`` steps of the agent.

**The suggestion never changes under the user.** For a user of a brain–computer interface
each selection costs seconds and effort: a user who read "Accept Suggestion: COFFEE" and
moved to it must get coffee. So a suggestion, once shown, holds; the agent's newer choice
waits, and replaces it only at a safe moment: the main menu on the screen, the box at its
home position (the top left), and no input on any channel for ``hold`` seconds. In sweep
mode the moving box is not input, and the swap waits for the box to be home. A suggestion
ends when the user does an action (the menu is then at home anyway) or when the wheelchair
leaves the room. Where no suggestion is shown, the agent's choice is shown at once: it
replaces nothing the user read, and a command decided on the blank screen is refused by the
version (below).

**What the user sees has a version.** :attr:`ScreenSession.version` grows each time anything
the user sees changes (the menu, the box, the options, the suggestion, a message); a command
given with the version it was decided on is refused, doing nothing, when the screen has
changed since (:class:`~triune.errors.StaleViewError`).
"""

from __future__ import annotations

import json
import math
import time
from collections import deque
from collections.abc import Callable
from typing import Any, NamedTuple, TextIO

from triune.assistive.agent import Prediction, RoutineLearner, SuggestionAgent, prediction_advice
from triune.assistive.screen._menu import MenuScreen, Selection, action_label
from triune.assistive.world import Controller
from triune.errors import StaleViewError, ValidationError

EVENTS_KEEP = 1_000
"""How many recent events (selections, arrivals, suggestions) a session keeps."""
HOLD = 3.0
"""Seconds without input before a newer suggestion may replace the one shown."""
MAX_HOLD = 3600.0
"""The longest hold a session takes, in seconds."""
SHOWN_EVENTS = 8
"""How many recent events the view shows."""


class Suggested(NamedTuple):
    """A suggestion of the agent for the user's room, with the reason given for it."""

    action: str
    reason: str
    behavior: str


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
        hold: Seconds without input, at the main menu with the box at home, before the
            agent's newer suggestion replaces the one shown (0 to 3600).
        clock: Where the session reads the time, in seconds (``time.monotonic``; tests
            drive their own).

    Examples:
        >>> from triune.assistive.agent import MindSuggestionAgent
        >>> agent = MindSuggestionAgent()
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
        hold: float = HOLD,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        if agent.controller.room is None:
            raise ValidationError("screen session: say where the user is (controller.at) first")
        if travel_steps < 1:
            raise ValidationError(f"screen session: travel_steps must be >= 1, got {travel_steps}")
        if not (isinstance(hold, int | float) and 0 <= hold <= MAX_HOLD):
            raise ValidationError(
                f"screen session: hold must be from 0 to {MAX_HOLD:g} seconds, got {hold!r}"
            )
        self.agent = agent
        self.controller = agent.controller
        self.screen = MenuScreen(self, sweep=sweep)
        self.travel_steps = travel_steps
        self.log = log
        self.hold = float(hold)
        self.clock = clock
        self.step = 0
        self.events: deque[dict[str, Any]] = deque(maxlen=EVENTS_KEEP)
        """Every event so far, oldest first: ``{"step", "event", ...}``."""
        self.version = 0
        """Grows each time what the user sees changes (see the module's documentation)."""
        self._shown: Suggested | None = None
        self._waiting: Suggested | None = None  # the agent's newer choice, not yet shown
        self._last_input = -math.inf
        self._read = len(agent.suggestions)
        self._travelled = 0
        self.learner = learner
        self.today: list[str] = []
        """The actions done today, for the learner."""
        self.prediction: Prediction | None = None
        """The learner's prediction of the next action (``None`` without one)."""
        self._advise()
        self._seen = self._visible()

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
        """The action the screen suggests now (it holds until a safe moment; see above)."""
        return None if self._shown is None else self._shown.action

    def waiting(self) -> str | None:
        """The agent's newer suggestion, waiting for a safe moment to be shown (or ``None``)."""
        return None if self._waiting is None else self._waiting.action

    def safe_moment(self) -> bool:
        """Whether a newer suggestion may be shown now: main menu, box at home, no input lately."""
        return self.screen.at_home and self.clock() - self._last_input >= self.hold

    # -- the loop ------------------------------------------------------------------------------

    def tick(self) -> None:
        """One step: the agent deliberates, and the wheelchair goes on along its path."""
        self.agent.step()
        self.step += 1
        for made in self.agent.suggestions[self._read :]:
            if made["behavior"].endswith(f"_AT_{self.room}"):
                self._choose(made["suggestion"].removeprefix("SU_"), made["behavior"])
        self._read = len(self.agent.suggestions)
        if self._waiting is not None and (self._shown is None or self.safe_moment()):
            self._show(self._waiting)
        if self.controller.path:
            self._travelled += 1
            if self._travelled >= self.travel_steps:
                self._travelled = 0
                self.controller.at(self.controller.path[0])
                self._shown = self._waiting = None  # they were the last room's
                if self.screen.menu.name == "do":  # its actions were the last room's
                    self.screen.home(f"Arrived in {self.room}")
                self._event("arrived", room=self.room)
        self._publish()

    def _choose(self, action: str, behavior: str) -> None:
        """The agent's newest choice for this room: it waits unless it is what is shown."""
        if self._shown is not None and self._shown.action == action:
            self._waiting = None
            return
        reason = (
            self.prediction.reason()
            if self.prediction is not None and self.prediction.want == action
            else suggestion_reason(self.controller, action)
        )
        self._waiting = Suggested(action, reason, behavior)

    def _show(self, suggested: Suggested) -> None:
        self._shown, self._waiting = suggested, None
        self._event("suggestion", action=suggested.action, behavior=suggested.behavior)

    def run(self, steps: int) -> None:
        """Run ``steps`` ticks."""
        for _ in range(steps):
            self.tick()

    def sweep_tick(self) -> None:
        """One period of the automatic sweep (nothing unless the session sweeps)."""
        self.screen.sweep_tick()
        self._publish()

    def command(self, channel: str, version: int | None = None) -> Selection | None:
        """A command on one of the screen's three channels; its selection is carried out.

        Args:
            channel: ``move``, ``select`` or ``cancel``.
            version: The :attr:`version` of the view the command was decided on (``None``:
                the view now, as a program stepping the session itself knows it).

        Raises:
            StaleViewError: the screen changed since ``version``; nothing was done.
        """
        if version is not None and version != self.version:
            raise StaleViewError(
                f"screen: the command {channel!r} was meant for version {version} of the "
                f"screen, which has changed since (now version {self.version}); nothing was done"
            )
        self._last_input = self.clock()
        try:
            return self._carry_out(self.screen.command(channel))
        finally:
            self._publish()

    def _carry_out(self, selection: Selection | None) -> Selection | None:
        if selection is None:
            return None
        if selection.kind == "do":
            self.controller.mark_done(selection.value)
            self._shown = self._waiting = None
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
        self._publish()

    def _advise(self) -> None:
        if self.learner is None:
            return
        self.prediction = self.learner.predict(self.today)
        self.agent.advise(prediction_advice(self.prediction, self.agent.network.parameters))

    def view(self) -> dict[str, Any]:
        """Everything a user interface shows, as JSON, with the :attr:`version` it has."""
        return {**self._visible_view(), "step": self.step, "version": self.version}

    def _visible_view(self) -> dict[str, Any]:
        shown = self._shown
        recent = list(self.events)[-SHOWN_EVENTS:] if self.events else []
        return {
            **self.screen.view(),
            "room": self.room,
            "path": list(self.controller.path),
            "suggestion": None if shown is None else shown.action,
            "reason": "" if shown is None else shown.reason,
            "objectives": [a for a in self.controller.objectives if a not in self.controller.done],
            "done": sorted(self.controller.done),
            "events": recent,
        }

    def _visible(self) -> str:
        return json.dumps(self._visible_view(), sort_keys=True)

    def _publish(self) -> None:
        """Count a new version if what the user sees has changed."""
        visible = self._visible()
        if visible != self._seen:
            self._seen = visible
            self.version += 1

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
