"""The interaction-cost study of the thesis' section 4.6.1 (Figure 4.7): a bot user.

The bot has three objectives (distinct actions of the building's points of
interest) and starts in a random room. Wherever it is, it does the objectives
it can do there; otherwise it goes to the nearest room where it can do at least
one. It drives the menus of Figure 4.3 with a selection box that scans the
options one by one from the top left: one interaction per move and one to
select, so reaching the k-th option costs k, and, as in the thesis, reaching an
option is taken as reaching the middle of its menu: ``reach(n) = ceil(n / 2)``
(9 options: 5 interactions; 36: 18).

- Doing an action through the menus: "Do" in the 9-option main menu, then the
  action in the DO menu (9 options, or 36 in the third scenario): 5 + 5 or 5 + 18.
- With the suggestion agent: on arriving in a room, and after each action, the
  agent deliberates (at most ``deliberation`` steps of its network) until it
  makes a suggestion; if it is one of the bot's objectives available here, the
  bot takes it with "Accept Suggestion" (5); otherwise it goes through the menus.
- Navigation: "Go to" (5), then the destination in a menu of the building's
  rooms (12 rooms: 6) per trip. It is the same in every scenario, and reported apart.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from triune._seeding import derive_rng
from triune.assistive._building import Building
from triune.assistive._controller import Suggester

MAIN_MENU = 9
"""Options of the main menu (Figure 4.3)."""


def reach(options: int) -> int:
    """Interactions to reach and select the middle option of a menu of ``options``."""
    return math.ceil(options / 2)


@dataclass(frozen=True)
class Trip:
    """One bot run: its interactions and what happened.

    Attributes:
        actions: Interactions spent doing the objectives (menus or suggestions).
        navigation: Interactions spent choosing destinations.
        accepted: Objectives done by accepting a suggestion.
        offered: Suggestions the bot looked at (accepted or not).
        rooms: The rooms visited, in order.
    """

    actions: int
    navigation: int
    accepted: int
    offered: int
    rooms: tuple[str, ...]

    @property
    def total(self) -> int:
        """All interactions."""
        return self.actions + self.navigation


def draw_run(building: Building, rng: np.random.Generator) -> tuple[list[str], str]:
    """Three distinct objectives and a start room, at random."""
    actions = building.actions()
    objectives = [actions[i] for i in rng.choice(len(actions), size=3, replace=False)]
    start = building.room_names[int(rng.integers(0, len(building.rooms)))]
    return objectives, start


def simulate(
    building: Building,
    objectives: list[str],
    start: str,
    rng: np.random.Generator,
    *,
    suggestions: bool,
    do_options: int = 9,
    deliberation: int = 60,
) -> Trip:
    """One run of the bot user (see the module's documentation)."""
    remaining = list(objectives)
    room = start
    actions = navigation = accepted = offered = 0
    rooms = [room]
    agent = Suggester(building) if suggestions else None
    if agent is not None:
        agent.controller.at(room)
        agent.controller.add_objectives(objectives)
    menu_cost = reach(MAIN_MENU) + reach(do_options)
    while remaining:
        here = [a for a in remaining if a in building.room(room).pois]
        if not here:
            destination = building.nearest_offering(room, remaining)
            assert destination is not None  # every objective is offered somewhere
            navigation += reach(MAIN_MENU) + reach(len(building.rooms))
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
                    _, suggestion = agent.step()
                    if suggestion is not None:
                        break
                offered += suggestion is not None
                if suggestion is not None and suggestion[3:] in here:
                    chosen = suggestion[3:]
                    actions += reach(MAIN_MENU)
                    accepted += 1
            if chosen is None:
                chosen = here[int(rng.integers(0, len(here)))]
                actions += menu_cost
            here.remove(chosen)
            remaining.remove(chosen)
            if agent is not None:
                agent.controller.mark_done(chosen)
    return Trip(actions, navigation, accepted, offered, tuple(rooms))


@dataclass(frozen=True)
class Scenario:
    """A condition of the study."""

    name: str
    suggestions: bool
    do_options: int


SCENARIOS = (
    Scenario("no suggestion agent", False, 9),
    Scenario("suggestion agent", True, 9),
    Scenario("suggestion agent, 36 options", True, 36),
    Scenario("no suggestion agent, 36 options", False, 36),
)
"""The thesis' three scenarios (the first three), and the fourth the third is compared with."""


def study(building: Building, runs: int = 100, seed: int = 0) -> dict[str, list[Trip]]:
    """Every scenario on the same ``runs`` draws of objectives and start rooms."""
    out: dict[str, list[Trip]] = {s.name: [] for s in SCENARIOS}
    for i in range(runs):
        objectives, start = draw_run(building, derive_rng(seed, "assistive-study", str(i)))
        for s in SCENARIOS:
            rng = derive_rng(seed, "assistive-bot", str(i))  # the same choices in every scenario
            out[s.name].append(
                simulate(
                    building,
                    objectives,
                    start,
                    rng,
                    suggestions=s.suggestions,
                    do_options=s.do_options,
                )
            )
    return out
