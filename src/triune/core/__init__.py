"""The codelet runtime: memories, codelets, coalitions, the global workspace and the mind.

This is the core of the architecture of the thesis' chapter 3 (Figures 3.4 and
3.5). Everything else in triune is built from these pieces.
"""

from triune._moved import moved_name
from triune.core._binding import Binding
from triune.core._coalition import Coalition, find_coalitions
from triune.core._codelet import Codelet, MemorySpec
from triune.core._event import Event
from triune.core._event_bus import EventBus
from triune.core._events import (
    EVENT_TYPES,
    CoalitionsFormed,
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    MemoryWritten,
    StepBegun,
    StepEnded,
    Turn,
    TurnsTaken,
    WorkspaceBroadcast,
)
from triune.core._failure import CodeletFailure
from triune.core._function_codelet import FunctionCodelet, codelet
from triune.core._groups import Group, GroupContents
from triune.core._host import MindHost
from triune.core._memory import Memory, Observer, check_evaluation
from triune.core._memory_container import MemoryContainer, written_value
from triune.core._memory_object import Clock, MemoryObject, Reading
from triune.core._mind import Mind
from triune.core._observation import Observation
from triune.core._policy import Policy, choose
from triune.core._real_time import RealTimeScheduler
from triune.core._runtime import MindRuntime
from triune.core._spotlight import Spotlight
from triune.core._state_values import state_type
from triune.core._stepped import SteppedScheduler
from triune.core._store import InProcessStore, MemoryStore
from triune.core._turn import TurnTaker
from triune.core._workspace import GlobalWorkspace

__all__ = [
    "EVENT_TYPES",
    "Binding",
    "Clock",
    "Coalition",
    "CoalitionsFormed",
    "Codelet",
    "CodeletFailed",
    "CodeletFailure",
    "CodeletRan",
    "CodeletSkipped",
    "Event",
    "EventBus",
    "FunctionCodelet",
    "GlobalWorkspace",
    "Group",
    "GroupContents",
    "InProcessStore",
    "Memory",
    "MemoryContainer",
    "MemoryObject",
    "MemorySpec",
    "MemoryStore",
    "MemoryWritten",
    "Mind",
    "MindHost",
    "MindRuntime",
    "Observation",
    "Observer",
    "Policy",
    "Reading",
    "RealTimeScheduler",
    "Spotlight",
    "StepBegun",
    "StepEnded",
    "SteppedScheduler",
    "Turn",
    "TurnTaker",
    "TurnsTaken",
    "WorkspaceBroadcast",
    "check_evaluation",
    "choose",
    "codelet",
    "find_coalitions",
    "state_type",
    "written_value",
]


def __getattr__(name: str) -> object:  # the names that moved to triune.trace, for a release
    return moved_name(__name__, name)
