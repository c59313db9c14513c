"""The assistive agent's world.

The building, the user's agenda, the network assembled from them (thesis Algorithm 1), the
controller that tells the network where the user is, and drawings of both.
"""

from triune.assistive.world._agenda import Agenda, Event, load_agenda, parse_agenda
from triune.assistive.world._assembly import (
    PERFORM_GOTO,
    assemble,
    at,
    do_behavior,
    done,
    go_behavior,
    on_path,
    suggestion_of,
    time_for,
)
from triune.assistive.world._building import Building, Room, load_building, parse_building
from triune.assistive.world._controller import Controller, ObjectiveFeed
from triune.assistive.world._render import building_dot, network_dot

__all__ = [
    "PERFORM_GOTO",
    "Agenda",
    "Building",
    "Controller",
    "Event",
    "ObjectiveFeed",
    "Room",
    "assemble",
    "at",
    "building_dot",
    "do_behavior",
    "done",
    "go_behavior",
    "load_agenda",
    "load_building",
    "network_dot",
    "on_path",
    "parse_agenda",
    "parse_building",
    "suggestion_of",
    "time_for",
]
