"""Simulated users.

BCI users and their profiles, the cost study of Figure 4.7, the users' agents and days of
their routine.
"""

from triune.assistive.users._activity_log import ActivityLog, load_activity_log, load_mapping
from triune.assistive.users._bci import MAIN_MENU_OPTIONS, BciUser, wolpaw_bits
from triune.assistive.users._generate import (
    BCI_ACCURACY,
    CONCENTRATION,
    ORDERS,
    PHASE_DAYS,
    WANTS,
    WANTS_PER_DAY,
    generate_profiles,
)
from triune.assistive.users._profile import (
    SHIPPED_PROFILES,
    Phase,
    SimulatedUser,
    UserProfile,
    load_profile,
    parse_profile,
    shipped_profile,
)
from triune.assistive.users._study import (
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
    drive,
    large_menus,
    reach,
    simulate,
    study,
)
from triune.assistive.users._user_agents import (
    SIMULATED_AGENTS,
    BayesAgent,
    Markov1Agent,
    NgramAgent,
    NoAgent,
    OracleAgent,
    ThesisAgent,
    UserAgent,
    register_user_agent,
)
from triune.assistive.users._user_simulation import LAST_DAYS, Day, simulate_days, summary

from triune.assistive.users._pomdp_agent import WRONG_COST, PomdpAgent  # isort: skip
from triune.assistive.users._confidence import ConfidenceGate  # isort: skip
from triune.assistive.users._network_path import PATHS, ThroughNetwork, routed  # isort: skip

register_user_agent(PomdpAgent)

__all__ = [
    "BCI_ACCURACY",
    "CONCENTRATION",
    "COST_MODELS",
    "LAST_DAYS",
    "MAIN_MENU_OPTIONS",
    "ORDERS",
    "PATHS",
    "PHASE_DAYS",
    "SCENARIOS",
    "SHIPPED_PROFILES",
    "SIMULATED_AGENTS",
    "WANTS",
    "WANTS_PER_DAY",
    "WRONG_COST",
    "ActivityLog",
    "BayesAgent",
    "BciUser",
    "ConfidenceGate",
    "Cost",
    "Day",
    "Markov1Agent",
    "MiddleOfMenu",
    "Move",
    "NgramAgent",
    "NoAgent",
    "OracleAgent",
    "Phase",
    "PomdpAgent",
    "Scenario",
    "ScreenCosts",
    "SimulatedUser",
    "ThesisAgent",
    "ThroughNetwork",
    "Trip",
    "UserAgent",
    "UserProfile",
    "cost",
    "costs",
    "drive",
    "generate_profiles",
    "large_menus",
    "load_activity_log",
    "load_mapping",
    "load_profile",
    "parse_profile",
    "reach",
    "register_user_agent",
    "routed",
    "shipped_profile",
    "simulate",
    "simulate_days",
    "study",
    "summary",
    "wolpaw_bits",
]
