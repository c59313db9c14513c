"""The assistive suggestion agent (thesis chapter 4): a wheelchair user in a smart building."""

from triune.assistive._agenda import Agenda, Event, load_agenda, parse_agenda
from triune.assistive._agent import BACKENDS, SuggestionAgent, suggestion_agent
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
from triune.assistive._bci import BciUser, wolpaw_bits
from triune.assistive._building import Building, Room, load_building, parse_building
from triune.assistive._controller import Controller
from triune.assistive._deprecated import Suggester
from triune.assistive._engine_agent import EngineSuggestionAgent
from triune.assistive._learning_agent import LearningAgent
from triune.assistive._menu import (
    CHANNELS,
    MAIN_OPTIONS,
    Menu,
    MenuScreen,
    Option,
    Selection,
    World,
)
from triune.assistive._mind_agent import ControllerInput, MindSuggestionAgent, SuggestionOutput
from triune.assistive._moment import Moment
from triune.assistive._profile import (
    SHIPPED_PROFILES,
    Phase,
    UserProfile,
    load_profile,
    parse_profile,
    shipped_profile,
)
from triune.assistive._render import building_dot, network_dot
from triune.assistive._routine import Prediction, RoutineLearner
from triune.assistive._routine_codelet import RoutineCodelet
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
from triune.assistive._user_agents import (
    SIMULATED_AGENTS,
    Markov1Agent,
    NoAgent,
    OracleAgent,
    ThesisAgent,
    UserAgent,
    register_user_agent,
)
from triune.assistive._user_simulation import Day, simulate_days, summary

__all__ = [
    "BACKENDS",
    "CHANNELS",
    "COST_MODELS",
    "MAIN_OPTIONS",
    "PERFORM_GOTO",
    "SCENARIOS",
    "SHIPPED_PROFILES",
    "SIMULATED_AGENTS",
    "Agenda",
    "BciUser",
    "Building",
    "Controller",
    "ControllerInput",
    "Cost",
    "Day",
    "EngineSuggestionAgent",
    "Event",
    "LearningAgent",
    "Markov1Agent",
    "Menu",
    "MenuScreen",
    "MiddleOfMenu",
    "MindSuggestionAgent",
    "Moment",
    "Move",
    "NoAgent",
    "Option",
    "OracleAgent",
    "Phase",
    "Prediction",
    "Room",
    "RoutineCodelet",
    "RoutineLearner",
    "Scenario",
    "ScreenCosts",
    "ScreenServer",
    "ScreenSession",
    "Selection",
    "Suggester",
    "SuggestionAgent",
    "SuggestionOutput",
    "ThesisAgent",
    "Trip",
    "UserAgent",
    "UserProfile",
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
    "load_profile",
    "network_dot",
    "on_path",
    "parse_agenda",
    "parse_building",
    "parse_profile",
    "reach",
    "register_user_agent",
    "shipped_profile",
    "simulate_days",
    "study",
    "suggestion_agent",
    "suggestion_of",
    "summary",
    "time_for",
    "wolpaw_bits",
]
