"""Task environments: the explorer's worlds, the kitchen and, with ``gym``, the 1-2-AX task.

The 1-2-AX task's rules (its stimuli, actions, correct actions and rewards) need no extra.
Importing this package registers ``triune/OneTwoAX-v0`` and the variants
``triune/OneTwoAXLoops-v0``, ``triune/AXCPT-v0`` and ``triune/OneTwoThreeAX-v0`` with
Gymnasium when Gymnasium is installed (``pip install 'triune[gym]'``); only then are the
environment classes here.
"""

import importlib.util

from triune.envs._onetwoax_rules import (
    ACTIONS,
    LEFT,
    ONE,
    RIGHT,
    STIMULI,
    TWO,
    A,
    B,
    X,
    Y,
    correct_action,
    reward,
)
from triune.envs._variants import MAX_INNER_LOOPS, Task, ax_cpt, one_two_ax, one_two_three_ax
from triune.envs.explorer import ExplorerWorld
from triune.envs.forager import ForagerWorld
from triune.envs.kitchen import KitchenWorld

__all__ = [
    "ACTIONS",
    "LEFT",
    "MAX_INNER_LOOPS",
    "ONE",
    "RIGHT",
    "STIMULI",
    "TWO",
    "A",
    "B",
    "ExplorerWorld",
    "ForagerWorld",
    "KitchenWorld",
    "Task",
    "X",
    "Y",
    "ax_cpt",
    "correct_action",
    "one_two_ax",
    "one_two_three_ax",
    "reward",
]

if importlib.util.find_spec("gymnasium") is not None:  # the extra gym
    from triune.envs.onetwoax import ENV_ID, OneTwoAXEnv, register
    from triune.envs.working_memory import (
        ENV_IDS,
        AXCPTEnv,
        OneTwoAXLoopsEnv,
        OneTwoThreeAXEnv,
        TaskEnv,
    )
    from triune.envs.working_memory import register as register_variants

    register()
    register_variants()
    __all__ += [
        "ENV_ID",
        "ENV_IDS",
        "AXCPTEnv",
        "OneTwoAXEnv",
        "OneTwoAXLoopsEnv",
        "OneTwoThreeAXEnv",
        "TaskEnv",
        "register",
        "register_variants",
    ]
