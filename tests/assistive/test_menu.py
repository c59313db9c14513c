"""The menu screen of Figure 4.3 and its three channels."""

from __future__ import annotations

import pytest

from triune.assistive.screen import MAIN_OPTIONS, MenuScreen, Selection
from triune.errors import ValidationError


class Room:
    """A world of fixed answers: a room with ``actions``, other rooms, a suggestion."""

    def __init__(self, actions: list[str], suggestion: str | None = None) -> None:
        self.actions = actions
        self.suggested = suggestion

    def actions_here(self) -> list[str]:
        return self.actions

    def destinations(self) -> list[str]:
        return ["COR1", "ROOM1", "ROOM2"]

    def suggestion(self) -> str | None:
        return self.suggested


def drive(screen: MenuScreen, commands: str) -> Selection | None:
    """Apply commands written m (move), s (select), c (cancel); return the last selection."""
    names = {"m": "move", "s": "select", "c": "cancel"}
    result = None
    for letter in commands:
        result = screen.command(names[letter])
    return result


def test_the_main_menu_is_figure_4_3_in_three_rows_the_box_at_the_top_left() -> None:
    view = MenuScreen(Room([])).view()
    assert [[o["label"] for o in row] for row in view["rows"]] == [
        ["Call for help", "Feeling", "Communicate"],
        ["Go to", "Do", "Accept Suggestion"],
        ["Manual go", "Manual manipulator", "Lock Screen"],
    ]
    assert view["box"] == 0 and view["interactions"] == 0 and len(MAIN_OPTIONS) == 9


def test_the_first_channel_moves_the_box_row_by_row_and_wraps_around() -> None:
    screen = MenuScreen(Room([]))
    drive(screen, "mmmm")
    assert screen.marked is not None and screen.marked.key == "DO"
    drive(screen, "mmmmm")  # nine moves in all: back at the top left
    assert screen.box == 0 and screen.interactions == 9


def test_what_the_real_screen_costs() -> None:
    # Reaching option k (0-based, from the top left) costs k moves and one selection.
    hall = Room(["WATER", "COFFEE", "OJ"], suggestion="COFFEE")
    screen = MenuScreen(hall)
    assert drive(screen, "mmmmms") == Selection("do", "COFFEE", suggested=True)
    assert screen.interactions == 6  # Accept Suggestion is option 5
    screen = MenuScreen(hall)
    assert drive(screen, "mmmms" + "mms") == Selection("do", "OJ")
    assert screen.interactions == 5 + 3  # Do is option 4, then OJ is option 2 of the DO menu
    screen = MenuScreen(hall)
    assert drive(screen, "mmms" + "ms") == Selection("go_to", "ROOM1")
    assert screen.interactions == 4 + 2


def test_a_selection_that_acts_ends_at_the_main_menu_with_the_box_at_the_top_left() -> None:
    screen = MenuScreen(Room(["WATER"]))
    drive(screen, "mmmms" + "s")
    assert screen.menu.name == "main" and screen.box == 0


def test_cancel_undoes_the_last_selection_and_the_box_is_where_it_was() -> None:
    screen = MenuScreen(Room(["WATER", "COFFEE"]))
    drive(screen, "mmmms")
    assert screen.menu.name == "do" and screen.box == 0
    drive(screen, "mc")
    assert screen.menu.name == "main" and screen.box == 4
    drive(screen, "c")  # nothing left to undo at the main menu: still one interaction
    assert screen.menu.name == "main" and screen.box == 4 and screen.interactions == 5 + 2 + 1


def test_accepting_without_a_suggestion_and_doing_where_there_is_nothing() -> None:
    screen = MenuScreen(Room([]))
    assert drive(screen, "mmmmms") is None
    assert screen.message == "No suggestion yet" and screen.menu.name == "main"
    screen = MenuScreen(Room([]))
    assert drive(screen, "mmmms") is None
    assert screen.menu.name == "do" and screen.message == "Nothing to do here"
    assert drive(screen, "ms") is None and screen.marked is None
    drive(screen, "c")
    assert screen.menu.name == "main"


@pytest.mark.parametrize(
    ("moves", "key"),
    [
        (0, "CALL_FOR_HELP"),
        (1, "FEELING"),
        (2, "COMMUNICATE"),
        (6, "MANUAL_GO"),
        (8, "LOCK_SCREEN"),
    ],
)
def test_options_outside_the_suggestion_system_are_requests(moves: int, key: str) -> None:
    screen = MenuScreen(Room([]))
    assert drive(screen, "m" * moves + "s") == Selection("request", key)


def test_an_unknown_channel_is_refused_by_name() -> None:
    with pytest.raises(ValidationError, match="channel must be one of move, select, cancel"):
        MenuScreen(Room([])).command("jump")
