"""The interaction-cost study of the thesis' section 4.6.1 (Figure 4.7): a bot user.

The bot has three objectives (distinct actions of the building's points of interest) and
starts in a random room. Wherever it is, it does the objectives it can do there (in a random
order); otherwise it goes to the nearest room where it can do at least one. With the
suggestion agent, on arriving in a room and after each action, the agent deliberates (at most
``deliberation`` steps of its network) until it makes a suggestion; if it is one of the bot's
objectives available here, the bot accepts it; otherwise it goes through the Do menu.

What the bot does is recorded as :class:`Move` s; what they cost is a separate question,
answered by two cost models, so that both cost the very same runs:

- :class:`ScreenCosts`, the real menu screen (:class:`~triune.assistive.screen.MenuScreen`): the
  selection box starts at the top left and moves one option at a time, so reaching the k-th
  option (from 0) costs k moves and one selection. Accepting a suggestion costs 6 ("Accept
  Suggestion" is the sixth option), doing an action through the menus 5 ("Do") plus its
  place in the Do menu, choosing a destination 4 ("Go to") plus its place among the other
  rooms (in the building's order). The Do menu lists the room's actions in the building's
  order; in the 36-option scenarios it holds 36 options, the room's actions at places drawn
  at random for each run (the same draw in both 36-option scenarios) and options the bot
  never wants elsewhere, shown whole, three to a row, and scanned row by row as every menu
  is.
- :class:`MiddleOfMenu`, the thesis' simplification: reaching an option costs reaching the
  middle of its menu, ``reach(n) = ceil(n / 2)`` (9 options: 5 interactions; 36: 18; the 12
  rooms: 6), whatever the option.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from triune._seeding import derive_rng
from triune.assistive.agent import EngineSuggestionAgent
from triune.assistive.screen import MAIN_OPTIONS, MenuScreen
from triune.assistive.world import Building
from triune.errors import ValidationError

MAIN_MENU = len(MAIN_OPTIONS)
"""Options of the main menu (Figure 4.3)."""
LARGE_MENU = 36
"""Options of the Do menu in the thesis' third scenario (a 6 × 6 grid)."""


def reach(options: int) -> int:
    """Interactions to reach and select the middle option of a menu of ``options``."""
    return math.ceil(options / 2)


@dataclass(frozen=True)
class Move:
    """One thing the bot did at the screen.

    Attributes:
        kind: ``accept`` (took the suggestion), ``menu`` (did ``target`` through the Do
            menu) or ``go`` (chose the destination ``target``).
        room: The room the bot was in.
        target: The action done, or the destination.
    """

    kind: Literal["accept", "menu", "go"]
    room: str
    target: str


@dataclass(frozen=True)
class Trip:
    """One bot run: what it did, independent of what that costs.

    Attributes:
        moves: Everything it did at the screen, in order.
        offered: Suggestions the bot looked at (accepted or not).
        rooms: The rooms visited, in order.
        layout: For each room, its Do menu in the 36-option scenarios.
    """

    moves: tuple[Move, ...]
    offered: int
    rooms: tuple[str, ...]
    layout: Mapping[str, tuple[str, ...]] = field(default_factory=dict, compare=False)

    @property
    def accepted(self) -> int:
        """Objectives done by accepting a suggestion."""
        return sum(m.kind == "accept" for m in self.moves)


@dataclass(frozen=True)
class Cost:
    """What a trip costs in one model: interactions spent on actions and on navigation."""

    actions: int
    navigation: int

    @property
    def total(self) -> int:
        """All interactions."""
        return self.actions + self.navigation


class MiddleOfMenu:
    """The thesis' cost model: every option costs the middle of its menu.

    Args:
        building: The building (its rooms make the destination menu).
        do_options: Options of the Do menu (9, or 36 in the third scenario).
    """

    name = "the thesis' rule (the middle of every menu)"

    def __init__(self, building: Building, do_options: int) -> None:
        self.rooms = len(building.rooms)
        self.do_options = do_options

    def cost(self, move: Move, trip: Trip) -> int:
        """Interactions of ``move``."""
        if move.kind == "accept":
            return reach(MAIN_MENU)
        if move.kind == "menu":
            return reach(MAIN_MENU) + reach(self.do_options)
        return reach(MAIN_MENU) + reach(self.rooms)


class _Place:
    """The world a cost is measured in: one room's Do menu, destinations and suggestion."""

    def __init__(self, actions: Sequence[str], rooms: Sequence[str], suggested: str | None):
        self._actions = list(actions)
        self._rooms = list(rooms)
        self._suggested = suggested

    def actions_here(self) -> list[str]:
        return self._actions

    def destinations(self) -> list[str]:
        return self._rooms

    def suggestion(self) -> str | None:
        return self._suggested


class ScreenCosts:
    """The real screen's costs: the bot drives a :class:`MenuScreen` to each selection.

    Args:
        building: The building.
        large_menu: Use each trip's 36-option Do menus instead of the rooms' own actions.
    """

    name = "the menu screen"

    def __init__(self, building: Building, large_menu: bool) -> None:
        self.building = building
        self.large_menu = large_menu

    def cost(self, move: Move, trip: Trip) -> int:
        """Interactions of ``move``: moves of the selection box and selections, as counted."""
        rooms = [r for r in self.building.room_names if r != move.room]
        actions = (
            list(trip.layout[move.room])
            if self.large_menu
            else list(self.building.room(move.room).pois)
        )
        if move.kind == "accept":
            place, path = _Place(actions, rooms, move.target), ["ACCEPT_SUGGESTION"]
        elif move.kind == "menu":
            place, path = _Place(actions, rooms, None), ["DO", move.target]
        else:
            place, path = _Place(actions, rooms, None), ["GO_TO", move.target]
        return drive(MenuScreen(place), path)


def drive(screen: MenuScreen, keys: Sequence[str]) -> int:
    """Move the box to each option of ``keys`` in turn and select it; return the interactions.

    Raises:
        ValidationError: an option the menu on the screen does not hold.
    """
    for key in keys:
        for _ in range(len(screen.menu.options)):
            if screen.marked is not None and screen.marked.key == key:
                break
            screen.move()
        if screen.marked is None or screen.marked.key != key:
            raise ValidationError(f"screen: the {screen.menu.name} menu has no option {key!r}")
        screen.select()
    return screen.interactions


def cost(trip: Trip, model: MiddleOfMenu | ScreenCosts) -> Cost:
    """What ``trip`` costs in ``model``."""
    actions = sum(model.cost(m, trip) for m in trip.moves if m.kind != "go")
    navigation = sum(model.cost(m, trip) for m in trip.moves if m.kind == "go")
    return Cost(actions, navigation)


def draw_run(building: Building, rng: np.random.Generator) -> tuple[list[str], str]:
    """Three distinct objectives and a start room, at random."""
    actions = building.actions()
    objectives = [actions[i] for i in rng.choice(len(actions), size=3, replace=False)]
    start = building.room_names[int(rng.integers(0, len(building.rooms)))]
    return objectives, start


def large_menus(building: Building, rng: np.random.Generator) -> dict[str, tuple[str, ...]]:
    """For each room, a Do menu of 36 options with the room's actions at random places."""
    menus = {}
    for room in building.room_names:
        pois = list(building.room(room).pois)
        if len(pois) > LARGE_MENU:
            raise ValidationError(
                f"cost study: room {room} has {len(pois)} actions, more than {LARGE_MENU}"
            )
        menu = [f"OTHER_{k + 1}" for k in range(LARGE_MENU)]
        for action, place in zip(
            pois, rng.choice(LARGE_MENU, size=len(pois), replace=False).tolist(), strict=True
        ):
            menu[place] = action
        menus[room] = tuple(menu)
    return menus


def simulate(
    building: Building,
    objectives: list[str],
    start: str,
    rng: np.random.Generator,
    *,
    suggestions: bool,
    layout: Mapping[str, tuple[str, ...]] | None = None,
    deliberation: int = 60,
) -> Trip:
    """One run of the bot user (see the module's documentation)."""
    remaining = list(objectives)
    room = start
    moves: list[Move] = []
    offered = 0
    rooms = [room]
    agent = EngineSuggestionAgent(building) if suggestions else None
    if agent is not None:
        agent.controller.at(room)
        agent.controller.add_objectives(objectives)
    while remaining:
        here = [a for a in remaining if a in building.room(room).pois]
        if not here:
            destination = building.nearest_offering(room, remaining)
            assert destination is not None  # every objective is offered somewhere
            moves.append(Move("go", room, destination))
            if agent is not None:
                agent.controller.plan_to(destination)
                agent.controller.at(destination)
            room = destination
            rooms.append(room)
            continue
        while here:
            chosen = None
            if agent is not None:
                suggestion = None
                for _ in range(deliberation):
                    suggestion = agent.step()
                    if suggestion is not None:
                        break
                offered += suggestion is not None
                if suggestion is not None and suggestion[3:] in here:
                    chosen = suggestion[3:]
                    moves.append(Move("accept", room, chosen))
            if chosen is None:
                chosen = here[int(rng.integers(0, len(here)))]
                moves.append(Move("menu", room, chosen))
            here.remove(chosen)
            remaining.remove(chosen)
            if agent is not None:
                agent.controller.mark_done(chosen)
    return Trip(tuple(moves), offered, tuple(rooms), dict(layout or {}))


@dataclass(frozen=True)
class Scenario:
    """A condition of the study: with or without the agent, and the size of the Do menu."""

    name: str
    suggestions: bool
    large_menu: bool

    def models(self, building: Building) -> dict[str, MiddleOfMenu | ScreenCosts]:
        """Both cost models for this scenario, by key (``screen``, ``thesis``)."""
        return {
            "screen": ScreenCosts(building, self.large_menu),
            "thesis": MiddleOfMenu(building, LARGE_MENU if self.large_menu else 9),
        }


SCENARIOS = (
    Scenario("no suggestion agent", False, False),
    Scenario("suggestion agent", True, False),
    Scenario("suggestion agent, 36 options", True, True),
    Scenario("no suggestion agent, 36 options", False, True),
)
"""The thesis' three scenarios (the first three), and the fourth the third is compared with."""
COST_MODELS = {"screen": ScreenCosts.name, "thesis": MiddleOfMenu.name}
"""The cost models, by key."""


def study(building: Building, runs: int = 100, seed: int = 0) -> dict[str, list[Trip]]:
    """Every scenario on the same ``runs`` draws of objectives, start rooms and menu layouts."""
    out: dict[str, list[Trip]] = {s.name: [] for s in SCENARIOS}
    for i in range(runs):
        objectives, start = draw_run(building, derive_rng(seed, "assistive-study", str(i)))
        layout = large_menus(building, derive_rng(seed, "assistive-layout", str(i)))
        for s in SCENARIOS:
            rng = derive_rng(seed, "assistive-bot", str(i))  # the same choices in every scenario
            out[s.name].append(
                simulate(
                    building,
                    objectives,
                    start,
                    rng,
                    suggestions=s.suggestions,
                    layout=layout,
                )
            )
    return out


def costs(building: Building, trips: Mapping[str, list[Trip]], model: str) -> dict[str, list[Cost]]:
    """What every trip of every scenario costs in ``model`` (``screen`` or ``thesis``).

    Raises:
        ValidationError: an unknown model.
    """
    if model not in COST_MODELS:
        raise ValidationError(
            f"cost study: model must be one of {', '.join(COST_MODELS)}, got {model!r}"
        )
    out = {}
    for s in SCENARIOS:
        costing = s.models(building)[model]
        out[s.name] = [cost(t, costing) for t in trips[s.name]]
    return out
