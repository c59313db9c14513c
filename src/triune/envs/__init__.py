"""Task environments: the explorer's worlds, the kitchen and, with ``gym``, the 1-2-AX task.

The 1-2-AX task's rules (its stimuli, actions, correct actions and rewards) need no extra.
Importing this package registers ``triune/OneTwoAX-v0`` and the variants
``triune/OneTwoAXLoops-v0``, ``triune/AXCPT-v0`` and ``triune/OneTwoThreeAX-v0`` with
Gymnasium when Gymnasium is installed (``pip install 'triune[gym]'``). The names are the same
without it: the environment classes and the registering functions then raise
:class:`~triune.errors.MissingExtraError` when used, naming the extra.
"""

import importlib.util

from triune.envs._ids import ENV_ID, ENV_IDS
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
    "ENV_ID",
    "ENV_IDS",
    "LEFT",
    "MAX_INNER_LOOPS",
    "ONE",
    "RIGHT",
    "STIMULI",
    "TWO",
    "A",
    "AXCPTEnv",
    "B",
    "ExplorerWorld",
    "ForagerWorld",
    "KitchenWorld",
    "OneTwoAXEnv",
    "OneTwoAXLoopsEnv",
    "OneTwoThreeAXEnv",
    "Task",
    "TaskEnv",
    "X",
    "Y",
    "ax_cpt",
    "correct_action",
    "one_two_ax",
    "one_two_three_ax",
    "register",
    "register_variants",
    "reward",
]

if importlib.util.find_spec("gymnasium") is not None:  # the extra gym
    from triune.envs.onetwoax import OneTwoAXEnv, register
    from triune.envs.working_memory import (
        AXCPTEnv,
        OneTwoAXLoopsEnv,
        OneTwoThreeAXEnv,
        TaskEnv,
    )
    from triune.envs.working_memory import register as register_variants

    register()
    register_variants()
else:  # the same names, each refusing to be used without the extra
    from triune.envs._without_gym import stand_ins

    globals().update(
        stand_ins(
            classes=("OneTwoAXEnv", "TaskEnv", "AXCPTEnv", "OneTwoAXLoopsEnv", "OneTwoThreeAXEnv"),
            functions=("register", "register_variants"),
        )
    )
