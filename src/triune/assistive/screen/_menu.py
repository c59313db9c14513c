"""The user's menu screen (thesis Figure 4.3), driven by three channels.

The main menu holds nine options in a 3×3 grid. A brain–computer interface gives the user
three channels: the first moves a selection box from option to option (from the top left,
row by row, wrapping around), the second selects the marked option, the third cancels, undoing
the last selection. Every command on a channel is one interaction.

"Do" opens a menu of the actions of the user's room, "Go to" one of the other rooms, "Accept
Suggestion" takes the agent's current suggestion. The other six options lead outside the
suggestion system (an assistant, a speller, manual control...): selecting one reports a
request that the application around the screen handles.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from triune.errors import ValidationError

MAIN_OPTIONS = (
    ("CALL_FOR_HELP", "Call for help"),
    ("FEELING", "Feeling"),
    ("COMMUNICATE", "Communicate"),
    ("GO_TO", "Go to"),
    ("DO", "Do"),
    ("ACCEPT_SUGGESTION", "Accept Suggestion"),
    ("MANUAL_GO", "Manual go"),
    ("MANUAL_MANIPULATOR", "Manual manipulator"),
    ("LOCK_SCREEN", "Lock Screen"),
)
"""The nine options of Figure 4.3, row by row: (key, label)."""

CHANNELS = ("move", "select", "cancel")
"""The three control channels, in the thesis' order."""


class World(Protocol):
    """What the screen asks of the world around it when it opens a menu."""

    def actions_here(self) -> Sequence[str]:
        """The actions the user can do in the current room."""
        ...

    def destinations(self) -> Sequence[str]:
        """The rooms the user can go to."""
        ...

    def suggestion(self) -> str | None:
        """The action the agent suggests now (``WATER`` for SU_WATER), or None."""
        ...


@dataclass(frozen=True)
class Option:
    """One cell of a menu: what selecting it means (``key``) and what the user reads."""

    key: str
    label: str


@dataclass(frozen=True)
class Menu:
    """A menu: ``main``, ``do`` or ``go_to``, with its options in reading order."""

    name: str
    title: str
    options: tuple[Option, ...]


@dataclass(frozen=True)
class Selection:
    """What a selection asks the world to do.

    ``kind`` is ``do`` (the action ``value``; ``suggested`` when it came from "Accept
    Suggestion"), ``go_to`` (the room ``value``) or ``request`` (one of the main options
    outside the suggestion system, its key in ``value``).
    """

    kind: str
    value: str
    suggested: bool = False


def action_label(action: str) -> str:
    """``DINNER`` reads Dinner, ``OJ`` and ``TV`` stay as they are."""
    words = action.split("_")
    return " ".join(w if len(w) <= 2 else w.capitalize() for w in words)


def main_menu() -> Menu:
    """The main menu of Figure 4.3."""
    return Menu("main", "Main menu", tuple(Option(k, label) for k, label in MAIN_OPTIONS))


@dataclass
class _Frame:
    menu: Menu
    box: int = 0


@dataclass
class MenuScreen:
    """The state of the screen: the open menus, the selection box and the interactions spent.

    Examples:
        >>> class Hall:
        ...     def actions_here(self): return ["WATER", "COFFEE", "OJ"]
        ...     def destinations(self): return ["COR1", "ROOM1"]
        ...     def suggestion(self): return "WATER"
        >>> screen = MenuScreen(Hall())
        >>> for _ in range(5):
        ...     screen.move()
        >>> screen.marked.label
        'Accept Suggestion'
        >>> screen.select()
        Selection(kind='do', value='WATER', suggested=True)
        >>> screen.interactions
        6
    """

    world: World
    interactions: int = 0
    message: str = ""
    sweep: bool = False
    """Automatic sweep: the box moves by itself (:meth:`sweep_tick`), the user only selects."""
    locked: bool = False
    """In sweep mode, whether Lock Screen has stopped the sweep (a select starts it again)."""
    periods: int = 0
    """Sweep periods elapsed: in sweep mode waiting for the box costs time, not commands."""
    _frames: list[_Frame] = field(default_factory=lambda: [_Frame(main_menu())])

    @property
    def menu(self) -> Menu:
        """The menu on the screen."""
        return self._frames[-1].menu

    @property
    def box(self) -> int:
        """The index of the marked option (0: top left)."""
        return self._frames[-1].box

    @property
    def marked(self) -> Option | None:
        """The marked option (None in an empty menu)."""
        options = self.menu.options
        return options[self.box] if options else None

    def command(self, channel: str) -> Selection | None:
        """Apply a command on one of the three channels by name (see :data:`CHANNELS`)."""
        if channel == "move":
            self.move()
            return None
        if channel == "select":
            return self.select()
        if channel == "cancel":
            self.cancel()
            return None
        raise ValidationError(
            f"screen: channel must be one of {', '.join(CHANNELS)}; got {channel!r}"
        )

    def move(self) -> None:
        """First channel: mark the next option, wrapping from the last to the first."""
        self.interactions += 1
        self.message = ""
        frame = self._frames[-1]
        if frame.menu.options:
            frame.box = (frame.box + 1) % len(frame.menu.options)

    def sweep_tick(self) -> None:
        """One sweep period: in sweep mode, and unless locked, the box moves on by itself."""
        if not self.sweep or self.locked:
            return
        self.periods += 1
        frame = self._frames[-1]
        if frame.menu.options:
            frame.box = (frame.box + 1) % len(frame.menu.options)

    def select(self) -> Selection | None:
        """Second channel: select the marked option; return what it asks the world to do.

        In sweep mode Lock Screen stops the sweep ("Stops automatic sweep system"), and a
        select while locked starts it again, selecting nothing.
        """
        self.interactions += 1
        self.message = ""
        if self.sweep and self.locked:
            self.locked = False
            self.message = "Sweep started"
            return None
        option = self.marked
        if self.sweep and option is not None and option.key == "LOCK_SCREEN":
            self.locked = True
            self.message = "Screen locked: select to start the sweep again"
            return None
        if option is None:
            return None
        if self.menu.name == "do":
            return self._done(Selection("do", option.key))
        if self.menu.name == "go_to":
            return self._done(Selection("go_to", option.key))
        if option.key == "DO":
            actions = self.world.actions_here()
            self._open(Menu("do", "Do", tuple(Option(a, action_label(a)) for a in actions)))
            if not actions:
                self.message = "Nothing to do here"
            return None
        if option.key == "GO_TO":
            rooms = self.world.destinations()
            self._open(Menu("go_to", "Go to", tuple(Option(r, r) for r in rooms)))
            return None
        if option.key == "ACCEPT_SUGGESTION":
            suggested = self.world.suggestion()
            if suggested is None:
                self.message = "No suggestion yet"
                return None
            return self._done(Selection("do", suggested, suggested=True))
        return self._done(Selection("request", option.key))

    def misselect(self, index: int) -> Selection | None:
        """A selection that went wrong: the option at ``index`` is selected, not the marked one.

        A brain–computer interface sometimes reads a selection as another; this is what the
        screen then does (one interaction, as any selection). The box stays where it was.
        """
        frame = self._frames[-1]
        if not 0 <= index < len(frame.menu.options):
            raise ValidationError(
                f"screen: the {frame.menu.name} menu has no option {index}; it has "
                f"{len(frame.menu.options)}"
            )
        marked, frame.box = frame.box, index
        try:
            return self.select()
        finally:
            frame.box = marked

    def cancel(self) -> None:
        """Third channel: undo the last selection, back to the menu it was made in.

        What a selection did in the world (an action, a trip) is not undone; at the main
        menu there is nothing to undo.
        """
        self.interactions += 1
        self.message = ""
        if len(self._frames) > 1:
            self._frames.pop()

    @property
    def at_home(self) -> bool:
        """Whether the screen is where :meth:`home` puts it: the main menu, the box top left."""
        return len(self._frames) == 1 and self.box == 0

    def home(self, message: str = "") -> None:
        """Back to the main menu, the box at the top left (no interaction: the world moved)."""
        self._frames = [_Frame(main_menu())]
        self.message = message

    def view(self) -> dict[str, Any]:
        """The screen as JSON: the menu, its options in a grid of three columns, the box."""
        options = [{"key": o.key, "label": o.label} for o in self.menu.options]
        return {
            "menu": self.menu.name,
            "title": self.menu.title,
            "options": options,
            "rows": [options[i : i + 3] for i in range(0, len(options), 3)],
            "box": self.box,
            "interactions": self.interactions,
            "message": self.message,
            "sweep": "locked" if self.sweep and self.locked else ("on" if self.sweep else "off"),
        }

    def _open(self, menu: Menu) -> None:
        self._frames.append(_Frame(menu))

    def _done(self, selection: Selection) -> Selection:
        self.home()  # a selection that acts ends at the main menu
        return selection
