"""GLAS: Gated-Learning Action Selection (thesis chapters 5 and 6)."""

from triune.glas._events import Events, load_events, parse_events
from triune.glas._exhaustive import ExhaustiveResult, exhaustive, tree_count
from triune.glas._learn import Job, LearnResult, NodeResult, learn, parse_nodes, run_job
from triune.glas._optimizers import (
    METHODS,
    GeneticAlgorithm,
    Method,
    Optimizer,
    Problem,
    Result,
    SimulatedAnnealing,
    method,
    polish,
)
from triune.glas._tree import SolutionTree
from triune.glas._walk import (
    PROFILES,
    Evaluation,
    Fitness,
    Profile,
    Tables,
    WalkResult,
    compile_tables,
    evaluate,
    fitness,
    fitness_value,
    walk,
    walk_tables,
)

__all__ = [
    "METHODS",
    "PROFILES",
    "Evaluation",
    "Events",
    "ExhaustiveResult",
    "Fitness",
    "GeneticAlgorithm",
    "Job",
    "LearnResult",
    "Method",
    "NodeResult",
    "Optimizer",
    "Problem",
    "Profile",
    "Result",
    "SimulatedAnnealing",
    "SolutionTree",
    "Tables",
    "WalkResult",
    "compile_tables",
    "evaluate",
    "exhaustive",
    "fitness",
    "fitness_value",
    "learn",
    "load_events",
    "method",
    "parse_events",
    "parse_nodes",
    "polish",
    "run_job",
    "tree_count",
    "walk",
    "walk_tables",
]
