"""GLAS: Gated-Learning Action Selection (thesis chapters 5 and 6)."""

from triune.glas._annealing import SimulatedAnnealing
from triune.glas._events import Events, load_events, parse_events
from triune.glas._exhaustive import ExhaustiveResult, exhaustive, tree_count
from triune.glas._genetic import GeneticAlgorithm
from triune.glas._incremental import IncrementalLearner, LearningStep, insert_above, splice
from triune.glas._learn import (
    LearnResult,
    NodeResult,
    learn,
    sweep,
)
from triune.glas._methods import METHODS, Method, method
from triune.glas._optimizers import Optimizer, Problem, Result, polish
from triune.glas._profile import (
    PROFILE_NAMES,
    PROFILES,
    PUBLISHED,
    RESETTING,
    THESIS,
    EndNode,
    FitnessFormula,
    OwnStimulus,
    UnknownStimulus,
    Unmatched,
    WalkProfile,
    walk_profile,
)
from triune.glas._render import tree_dot, tree_text
from triune.glas._tree import SolutionTree
from triune.glas._walk import (
    Evaluation,
    Fitness,
    Tables,
    WalkResult,
    compile_tables,
    evaluate,
    fitness,
    walk,
    walk_tables,
)

__all__ = [
    "METHODS",
    "PROFILES",
    "PROFILE_NAMES",
    "PUBLISHED",
    "RESETTING",
    "THESIS",
    "EndNode",
    "Evaluation",
    "Events",
    "ExhaustiveResult",
    "Fitness",
    "FitnessFormula",
    "GeneticAlgorithm",
    "IncrementalLearner",
    "LearnResult",
    "LearningStep",
    "Method",
    "NodeResult",
    "Optimizer",
    "OwnStimulus",
    "Problem",
    "Result",
    "SimulatedAnnealing",
    "SolutionTree",
    "Tables",
    "UnknownStimulus",
    "Unmatched",
    "WalkProfile",
    "WalkResult",
    "compile_tables",
    "evaluate",
    "exhaustive",
    "fitness",
    "insert_above",
    "learn",
    "load_events",
    "method",
    "parse_events",
    "polish",
    "splice",
    "sweep",
    "tree_count",
    "tree_dot",
    "tree_text",
    "walk",
    "walk_profile",
    "walk_tables",
]

from triune.glas._body import Actuator, EnvironmentLink, EnvironmentStepped, Sensor
from triune.glas._executive import (
    ActionSelection,
    EpsilonGreedy,
    Iteration,
    LearnerCodelet,
    SequenceBuilder,
    TreeLearned,
    Walker,
)
from triune.glas._online import AgentConfig, OnlineAgent  # Gymnasium: only inside

__all__ += [
    "ActionSelection",
    "Actuator",
    "AgentConfig",
    "EnvironmentLink",
    "EnvironmentStepped",
    "EpsilonGreedy",
    "Iteration",
    "LearnerCodelet",
    "OnlineAgent",
    "Sensor",
    "SequenceBuilder",
    "TreeLearned",
    "Walker",
]
