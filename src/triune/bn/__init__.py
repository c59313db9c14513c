"""The soft-preconditions behavior network: deliberative decision-making (thesis chapter 4).

:class:`BehaviorNetwork` is the engine (its exact step is written out in
``docs/bn.md``); the codelet binding puts a network into a :class:`~triune.Mind`,
one codelet per behavior.
"""

from triune.bn._mode_spbn import MAES, SPBN, MaesMode, SpbnMode  # registered first: the default

from triune.bn._mode_extended import EXTENDED, ExtendedMode  # isort: skip
from triune.bn._mode_cst import CST, CstMode  # isort: skip
from triune.bn._mode_dorer import DORER, DorerMode  # isort: skip
from triune.bn._carried import CarriedSelection, CarriesInSelection  # isort: skip
from triune.bn._behavior import Behavior
from triune.bn._check import NetworkCheck, NetworkWarning, check_network, network_warnings
from triune.bn._codelets import BehaviorCodelet, NetworkBinding, SelectionCodelet
from triune.bn._contribution import Contribution
from triune.bn._dynamics import (
    THETA_DECAY,
    TIE_TOLERANCE,
    Selection,
    Terms,
    behavior_terms,
    normalize,
    select,
    step_terms,
    weaker,
)
from triune.bn._explain import Explanation, explain
from triune.bn._files import load_network, parse_network, read_network_data, save_network
from triune.bn._goals import Goals
from triune.bn._kept_file import NETWORK_FILE, keep_network_file
from triune.bn._links import Links, compile_links
from triune.bn._modes import (
    FileSyntax,
    NetworkMode,
    modes,
    network_mode,
    register_mode,
    unregister_mode,
)
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters
from triune.bn._recorder import Recorder
from triune.bn._render import Link, Rendered, network_links, render, to_dot
from triune.bn._scenario import Effect, Scenario, TimelineEvent
from triune.bn._scenario_mind import scenario_mind
from triune.bn._simulated_world import SimulatedWorld
from triune.bn._simulation import SimulatedStep, Simulation
from triune.bn._step_result import NetworkStepped, StepResult, step_json
from triune.bn._timeline_input import TimelineInput
from triune.bn._world import ActionCodelet, GymWorld, World

__all__ = [
    "CST",
    "DORER",
    "EXTENDED",
    "MAES",
    "NETWORK_FILE",
    "SPBN",
    "THETA_DECAY",
    "TIE_TOLERANCE",
    "ActionCodelet",
    "Behavior",
    "BehaviorCodelet",
    "BehaviorNetwork",
    "CarriedSelection",
    "CarriesInSelection",
    "Contribution",
    "CstMode",
    "DorerMode",
    "Effect",
    "Explanation",
    "ExtendedMode",
    "FileSyntax",
    "Goals",
    "GymWorld",
    "Link",
    "Links",
    "MaesMode",
    "NetworkBinding",
    "NetworkCheck",
    "NetworkMode",
    "NetworkStepped",
    "NetworkWarning",
    "Parameters",
    "Recorder",
    "Rendered",
    "Scenario",
    "Selection",
    "SelectionCodelet",
    "SimulatedStep",
    "SimulatedWorld",
    "Simulation",
    "SpbnMode",
    "StepResult",
    "Terms",
    "TimelineEvent",
    "TimelineInput",
    "World",
    "behavior_terms",
    "check_network",
    "compile_links",
    "explain",
    "keep_network_file",
    "load_network",
    "modes",
    "network_links",
    "network_mode",
    "network_warnings",
    "normalize",
    "parse_network",
    "read_network_data",
    "register_mode",
    "render",
    "save_network",
    "scenario_mind",
    "select",
    "step_json",
    "step_terms",
    "to_dot",
    "unregister_mode",
    "weaker",
]
