"""Names that moved to another package, and the old paths that still find them for a release.

Each package that lost names ends with ``def __getattr__(name): return moved_name(__name__,
name)``; the old path then imports the name from its new package and warns with a
:class:`DeprecationWarning` naming it. This table is the one place the moves are listed.
"""

from __future__ import annotations

import importlib
import warnings

MOVED: dict[str, dict[str, str]] = {
    "triune.core": dict.fromkeys(
        (
            "CycleRecord",
            "RecordedEvent",
            "TraceReader",
            "TraceRecorder",
            "Tracer",
            "Write",
            "format_cycle",
        ),
        "triune.trace",
    )
    | dict.fromkeys(
        ("PersistentMemoryObject", "RedisStore", "SharedMemoryObject", "SqliteStore"),
        "triune.stores",
    ),
    "triune.assistive": dict.fromkeys(
        (
            "BACKENDS",
            "ControllerInput",
            "EngineSuggestionAgent",
            "LearningAgent",
            "MindSuggestionAgent",
            "Moment",
            "Prediction",
            "RoutineCodelet",
            "RoutineLearner",
            "Suggester",
            "SuggestionAgent",
            "SuggestionOutput",
            "suggestion_agent",
        ),
        "triune.assistive.agent",
    )
    | dict.fromkeys(
        (
            "CHANNELS",
            "MAIN_OPTIONS",
            "Menu",
            "MenuScreen",
            "Option",
            "ScreenServer",
            "ScreenSession",
            "Selection",
            "World",
        ),
        "triune.assistive.screen",
    )
    | dict.fromkeys(
        (
            "BciUser",
            "COST_MODELS",
            "Cost",
            "Day",
            "Markov1Agent",
            "MiddleOfMenu",
            "Move",
            "NoAgent",
            "OracleAgent",
            "Phase",
            "SCENARIOS",
            "SHIPPED_PROFILES",
            "SIMULATED_AGENTS",
            "Scenario",
            "ScreenCosts",
            "ThesisAgent",
            "Trip",
            "UserAgent",
            "UserProfile",
            "cost",
            "costs",
            "load_profile",
            "parse_profile",
            "reach",
            "register_user_agent",
            "shipped_profile",
            "simulate_days",
            "study",
            "summary",
            "wolpaw_bits",
        ),
        "triune.assistive.users",
    )
    | dict.fromkeys(
        (
            "Agenda",
            "Building",
            "Controller",
            "Event",
            "PERFORM_GOTO",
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
        ),
        "triune.assistive.world",
    ),
}
"""Per old package, each moved name and the package that now holds it."""


def moved_name(package: str, name: str) -> object:
    """``name`` from its new package, with a warning; else the ``AttributeError`` Python gives.

    Raises:
        AttributeError: ``package`` never had ``name``.
    """
    new = MOVED.get(package, {}).get(name)
    if new is None:
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    warnings.warn(
        f"{package}.{name} moved to {new}.{name}; the old path goes in the next release",
        DeprecationWarning,
        stacklevel=3,
    )
    return getattr(importlib.import_module(new), name)
