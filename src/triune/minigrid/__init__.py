"""The triune agent in MiniGrid's worlds (extra ``minigrid``): from what it sees alone.

Perception lays each egocentric view onto the agent's own map and turns it into
propositions; a behavior network assembled for the mission deliberates over exploring,
reaching the goal, picking up, dropping, opening and unlocking; motor plans each behavior's
next action on the map. Nothing reads the environment's internals.
"""

from triune.minigrid._agent import DELIBERATION, Decision, GridAgent
from triune.minigrid._assembly import assemble, behaviors
from triune.minigrid._episode import Episode, make_env, run_episode
from triune.minigrid._hidden import ObservationOnly, PastTheObservationError
from triune.minigrid._map import ACTION_NAMES, GridMap, view_cells
from triune.minigrid._mission import AT_GOAL, Mission, parse_mission
from triune.minigrid._oracle import oracle_steps
from triune.minigrid._perception import perceive
from triune.minigrid._reach import Reach
from triune.minigrid._things import Thing, decode

__all__ = [
    "ACTION_NAMES",
    "AT_GOAL",
    "DELIBERATION",
    "Decision",
    "Episode",
    "GridAgent",
    "GridMap",
    "Mission",
    "ObservationOnly",
    "PastTheObservationError",
    "Reach",
    "Thing",
    "assemble",
    "behaviors",
    "decode",
    "make_env",
    "oracle_steps",
    "parse_mission",
    "perceive",
    "run_episode",
    "view_cells",
]
