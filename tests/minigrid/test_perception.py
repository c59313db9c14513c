"""Perception, the map, reach and the assembled network, on views made by hand."""

from __future__ import annotations

import numpy as np
import pytest

from triune.bn import Behavior
from triune.errors import ValidationError
from triune.minigrid import GridMap, Reach, Thing, behaviors, parse_mission, perceive

EMPTY, WALL, KEY, DOOR = (1, 0, 0), (2, 5, 0), (5, 4, 0), (4, 4, 2)  # yellow is colour 4
NORTH = 3


def view() -> np.ndarray:
    """Facing north: a wall two cells ahead with a locked yellow door in it, a yellow key
    ahead on the left; beyond the wall nothing is seen."""
    image = np.zeros((7, 7, 3), dtype=np.uint8)  # unseen
    image[:, 5:] = EMPTY
    image[:, 4] = WALL
    image[3, 4] = DOOR
    image[2, 5] = KEY
    return image


def observation() -> dict[str, object]:
    return {
        "image": view(),
        "direction": NORTH,
        "mission": "use the key to open the door and then get to the goal",
    }


def test_a_view_becomes_cells_of_the_map() -> None:
    grid = GridMap(observation())
    # facing north from (0, 0): ahead is −y, the right hand +x
    assert grid.thing((0, -2)) == Thing("door", "yellow", "locked")
    assert grid.thing((-1, -1)) == Thing("key", "yellow")
    assert {grid.thing((x, -2)) for x in (-3, -2, -1, 1, 2, 3)} == {Thing("wall")}
    assert grid.thing((0, -3)) is None and grid.thing((0, 1)) is None  # not seen
    assert len(grid.cells) == 7 + 7 + 7  # the wall's row, the key's row, the agent's row
    assert grid.carrying is None


def test_the_view_gives_exactly_these_propositions() -> None:
    grid = GridMap(observation())
    assert perceive(grid, Reach(grid)) == {
        "hands_free",
        "reachable(key,yellow)",
        "door(yellow,locked)",
        "frontier_reachable",  # the row behind the agent is not seen
    }


def test_reach_plans_the_fewest_actions_on_the_map() -> None:
    grid = GridMap(observation())
    reach = Reach(grid)
    # to face the key at (−1, −1): forward to (0, −1), then left to face west — two actions;
    # through (−1, 0) it takes three (left, forward, right)
    state, first = reach.toward_facing([(-1, -1)])  # type: ignore[misc]
    assert state == ((0, -1), 2) and first == 2  # west, and forward (action 2) first
    # facing the door needs one step forward; standing on an unseen cell is impossible
    assert reach.toward_facing([(0, -2)]) == (((0, -1), NORTH), 2)
    assert reach.toward_standing([(0, -3)]) is None
    assert ((0, -2), NORTH) not in reach.first  # a locked door is not entered


def test_the_network_for_a_locked_door_and_its_key() -> None:
    grid = GridMap(observation())
    mission = parse_mission(observation()["mission"])  # type: ignore[arg-type]
    assert [(b.name, b.preconditions, b.add, b.delete) for b in behaviors(mission, grid)] == [
        ("EXPLORE", ("frontier_reachable",), ("goal_reachable",), ()),
        ("GO_TO_GOAL", ("goal_reachable",), ("at_goal",), ()),
        (
            "PICK_UP(key,yellow)",
            ("reachable(key,yellow)", "hands_free", "door(yellow,locked)"),
            ("carrying(key,yellow)",),
            ("hands_free",),
        ),
        (
            "CLEAR(key,yellow)",
            ("reachable(key,yellow)", "hands_free", "in_the_way(key,yellow)"),
            ("frontier_reachable",),
            ("hands_free",),
        ),
        (
            "UNBLOCK(yellow,locked)",
            ("blocked(yellow,locked)", "hands_free"),
            ("door(yellow,locked)",),
            ("hands_free",),
        ),
        (
            "UNLOCK(yellow)",
            ("door(yellow,locked)", "carrying(key,yellow)"),
            ("frontier_reachable", "goal_reachable"),
            (),
        ),
    ]
    assert all(isinstance(b, Behavior) for b in behaviors(mission, grid))


def test_missions_set_their_goal_or_are_refused() -> None:
    assert parse_mission("get to the green goal square").goal == "at_goal"
    picked = parse_mission("pick up the purple ball")
    assert (picked.goal, picked.kind, picked.color) == ("carrying(ball,purple)", "ball", "purple")
    assert parse_mission("pick up the box").goal == "carrying(box,any)"
    doors = parse_mission("open the red door then the blue door")
    assert (doors.goal, doors.doors) == ("opened(blue)", ("red", "blue"))
    with pytest.raises(ValidationError, match="mission 'dance' is not one this agent"):
        parse_mission("dance")


def test_what_is_not_an_observation_is_refused() -> None:
    with pytest.raises(ValidationError, match="image must be 7 × 7 × 3"):
        GridMap({"image": np.zeros((5, 5, 3)), "direction": 0, "mission": ""})
    bad = view()
    bad[0, 0] = (11, 0, 0)
    with pytest.raises(ValidationError, match="cell kind 11"):
        GridMap({"image": bad, "direction": 0, "mission": ""})
