"""Simulated users.

BCI users and their profiles, the cost study of Figure 4.7, the users' agents and days of
their routine.
"""

from triune.assistive.users._bci import MAIN_MENU_OPTIONS, BciUser, wolpaw_bits
from triune.assistive.users._profile import (
    SHIPPED_PROFILES,
    Phase,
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
    Markov1Agent,
    NoAgent,
    OracleAgent,
    ThesisAgent,
    UserAgent,
    register_user_agent,
)
from triune.assistive.users._user_simulation import LAST_DAYS, Day, simulate_days, summary

__all__ = [
    "COST_MODELS",
    "LAST_DAYS",
    "MAIN_MENU_OPTIONS",
    "SCENARIOS",
    "SHIPPED_PROFILES",
    "SIMULATED_AGENTS",
    "BciUser",
    "Cost",
    "Day",
    "Markov1Agent",
    "MiddleOfMenu",
    "Move",
    "NoAgent",
    "OracleAgent",
    "Phase",
    "Scenario",
    "ScreenCosts",
    "ThesisAgent",
    "Trip",
    "UserAgent",
    "UserProfile",
    "cost",
    "costs",
    "drive",
    "large_menus",
    "load_profile",
    "parse_profile",
    "reach",
    "register_user_agent",
    "shipped_profile",
    "simulate",
    "simulate_days",
    "study",
    "summary",
    "wolpaw_bits",
]
