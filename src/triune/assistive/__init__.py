"""The assistive suggestion agent (thesis chapter 4): a wheelchair user in a smart building."""

from triune.assistive._agenda import Agenda, Event, load_agenda, parse_agenda
from triune.assistive._agent import ControllerInput, SuggestionAgent, SuggestionOutput
from triune.assistive._assembly import (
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
from triune.assistive._building import Building, Room, load_building, parse_building
from triune.assistive._controller import Controller
from triune.assistive._deprecated import Suggester
from triune.assistive._menu import (
    CHANNELS,
    MAIN_OPTIONS,
    Menu,
    MenuScreen,
    Option,
    Selection,
    World,
)
from triune.assistive._render import building_dot, network_dot
from triune.assistive._screen_server import ScreenServer
from triune.assistive._session import ScreenSession
from triune.assistive._study import (
    COST_MODELS,
    SCENARIOS,
    Cost,
    MiddleOfMenu,
    Move,
    Scenario,
    ScreenCosts,
    Trip,
    cost,
    costs,
    reach,
    study,
)

__all__ = [
    "CHANNELS",
    "COST_MODELS",
    "MAIN_OPTIONS",
    "PERFORM_GOTO",
    "SCENARIOS",
    "Agenda",
    "Building",
    "Controller",
    "ControllerInput",
    "Cost",
    "Event",
    "Menu",
    "MenuScreen",
    "MiddleOfMenu",
    "Move",
    "Option",
    "Room",
    "Scenario",
    "ScreenCosts",
    "ScreenServer",
    "ScreenSession",
    "Selection",
    "Suggester",
    "SuggestionAgent",
    "SuggestionOutput",
    "Trip",
    "World",
    "assemble",
    "at",
    "building_dot",
    "cost",
    "costs",
    "do_behavior",
    "done",
    "go_behavior",
    "load_agenda",
    "load_building",
    "network_dot",
    "on_path",
    "parse_agenda",
    "parse_building",
    "reach",
    "study",
    "suggestion_of",
    "time_for",
]
