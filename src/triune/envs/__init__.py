"""Task environments: the explorer's world and, with the ``gym`` extra, the 1-2-AX task.

Importing this package registers ``triune/OneTwoAX-v0`` with Gymnasium when
Gymnasium is installed (``pip install 'triune[gym]'``).
"""

from triune.envs._onetwoax_rules import ACTIONS, STIMULI, correct_action, reward
from triune.envs.explorer import ExplorerWorld

__all__ = ["ACTIONS", "STIMULI", "ExplorerWorld", "correct_action", "reward"]

try:
    from triune.envs.onetwoax import ENV_ID, OneTwoAXEnv, register
except ImportError:  # Gymnasium is an optional extra
    pass
else:
    register()
    __all__ += ["ENV_ID", "OneTwoAXEnv", "register"]
