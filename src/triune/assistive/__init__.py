"""The assistive suggestion agent (thesis chapter 4): a wheelchair user in a smart building."""

from triune.assistive._agenda import Agenda, Event, Rule, load_agenda, parse_agenda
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
from triune.assistive._controller import Controller, Suggester
from triune.assistive._menu import CHANNELS, MAIN_OPTIONS, Menu, MenuScreen, Option, Selection
from triune.assistive._screen_server import ScreenServer
from triune.assistive._session import ScreenSession

__all__ = [
    "CHANNELS",
    "MAIN_OPTIONS",
    "PERFORM_GOTO",
    "Agenda",
    "Building",
    "Controller",
    "ControllerInput",
    "Event",
    "Menu",
    "MenuScreen",
    "Option",
    "Room",
    "Rule",
    "ScreenServer",
    "ScreenSession",
    "Selection",
    "Suggester",
    "SuggestionAgent",
    "SuggestionOutput",
    "assemble",
    "at",
    "do_behavior",
    "done",
    "go_behavior",
    "load_agenda",
    "load_building",
    "on_path",
    "parse_agenda",
    "parse_building",
    "suggestion_of",
    "time_for",
]
