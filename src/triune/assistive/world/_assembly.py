"""Assembling the suggestion agent's behavior network from a building (thesis Algorithm 1).

As corrected (``docs/errata.md``): DO behaviors exist only
for the points of interest of each room, and their soft precondition is
TIME_<action> (the thesis prints TIME_<room>).
"""

from __future__ import annotations

from triune.assistive.world._building import Building
from triune.bn import Behavior, BehaviorNetwork, Parameters

PERFORM_GOTO = "PERFORM_GOTO_SUGGESTION"


def at(room: str) -> str:
    """The proposition that the user is in ``room``."""
    return f"AT_{room}"


def on_path(room: str) -> str:
    """The proposition that ``room`` is on the planned path."""
    return f"PATH_{room}"


def time_for(action: str) -> str:
    """The proposition that the agenda says it is time for ``action``."""
    return f"TIME_{action}"


def done(action: str) -> str:
    """The proposition (and once-only goal) that ``action`` was done."""
    return f"DO_{action}"


def go_behavior(building: Building, room: str) -> Behavior:
    """GO_<room>.

    Precondition PERFORM_GOTO_SUGGESTION, soft AT_<neighbor> for each neighbor, add
    AT_<room>, delete AT_<neighbor> for each neighbor.
    """
    neighbors = [at(n) for n in building.neighbors(room)]
    return Behavior(f"GO_{room}", [PERFORM_GOTO], neighbors, [at(room)], neighbors)


def do_behavior(room: str, action: str) -> Behavior:
    """DO_<action>_AT_<room>.

    Precondition AT_<room>, soft PATH_<room> and TIME_<action>, add DO_<action>.
    """
    return Behavior(
        f"DO_{action}_AT_{room}", [at(room)], [on_path(room), time_for(action)], [done(action)]
    )


def assemble(building: Building, parameters: Parameters | None = None) -> BehaviorNetwork:
    """The suggestion agent's network.

    A GO behavior per room, then a DO behavior per point of interest of each room, in the
    building's order.
    """
    behaviors = [go_behavior(building, r.name) for r in building.rooms]
    behaviors += [do_behavior(r.name, action) for r in building.rooms for action in r.pois]
    return BehaviorNetwork(behaviors, parameters or Parameters())


def suggestion_of(behavior: str) -> str | None:
    """SU_<action> for a selected DO_<action>_AT_<room>; ``None`` for any other behavior."""
    if not behavior.startswith("DO_") or "_AT_" not in behavior:
        return None
    return "SU_" + behavior[3 : behavior.rindex("_AT_")]
