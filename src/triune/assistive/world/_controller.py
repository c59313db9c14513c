"""The controller's side of the suggestion agent: what it tells the network (thesis 4.5)."""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterable

from triune.assistive.world._agenda import Agenda
from triune.assistive.world._assembly import PERFORM_GOTO, at, done, on_path
from triune.assistive.world._building import Building
from triune.bn import Goals
from triune.errors import ValidationError


class Controller:
    """Keeps the world state the network sees.

    - AT_<room> for the user's room;
    - PATH_<room> for every room still ahead on the planned path (the current
      room is not "ahead"), planned by uniform-cost search or given;
    - TIME_<action> for each action the agenda says it is time for;
    - DO_<action> for the actions done (which drops the once-only goals);
    - PERFORM_GOTO_SUGGESTION when GO suggestions are wanted (off, as in the thesis).

    The user's objectives are the once-only goals DO_<action>.
    """

    def __init__(
        self, building: Building, *, agenda: Agenda | None = None, perform_goto: bool = False
    ) -> None:
        self.building = building
        self.agenda = agenda or Agenda()
        self.perform_goto = perform_goto
        self.room: str | None = None
        self.path: list[str] = []
        self.time: dt.datetime | None = None
        self.done: set[str] = set()
        self.objectives: list[str] = []

    def at(self, room: str) -> None:
        """The user is in ``room`` (rooms of the path up to it are left behind)."""
        self.building.room(room)
        self.room = room
        if room in self.path:
            self.path = self.path[self.path.index(room) + 1 :]

    def plan_to(self, destination: str) -> list[str]:
        """Plan the cheapest path to ``destination``; return the rooms ahead."""
        if self.room is None:
            raise ValidationError("controller: say where the user is (at) before planning a path")
        self.path = self.building.path(self.room, destination)[1:]
        return list(self.path)

    def set_path(self, rooms: Iterable[str]) -> None:
        """Give the path explicitly (the rooms ahead, in order)."""
        rooms = list(rooms)
        for r in rooms:
            self.building.room(r)
        self.path = rooms

    def add_objectives(self, actions: Iterable[str]) -> None:
        """Add objectives: the once-only goals DO_<action>.

        Raises:
            ValidationError: an action no room of the building offers.
        """
        offered = set(self.building.actions())
        for action in actions:
            if action not in offered:
                known = ", ".join(self.building.actions())
                raise ValidationError(f"controller: no room offers {action!r}; actions: {known}")
            if action not in self.objectives:
                self.objectives.append(action)

    def mark_done(self, action: str) -> None:
        """The user did ``action``: DO_<action> becomes true."""
        self.done.add(action)

    def set_time(self, when: dt.datetime | None) -> None:
        """The current time, for the agenda."""
        self.time = when

    def state(self) -> set[str]:
        """The propositions true now."""
        out = {on_path(r) for r in self.path} | {done(a) for a in self.done}
        if self.room is not None:
            out.add(at(self.room))
        if self.time is not None:
            out |= self.agenda.propositions_at(self.time)
        if self.perform_goto:
            out.add(PERFORM_GOTO)
        return out

    def goals(self) -> Goals:
        """The objectives as once-only goals."""
        return Goals(once_only=[done(a) for a in self.objectives])


class ObjectiveFeed:
    """The controller's objectives not yet given to the network, each given once."""

    def __init__(self, controller: Controller) -> None:
        self.controller = controller
        self._given: set[str] = set()

    def new(self) -> list[str]:
        """The objectives added since the last call, as once-only goal propositions."""
        fresh = [a for a in self.controller.objectives if a not in self._given]
        self._given.update(fresh)
        return [done(a) for a in fresh]
