"""Baselines for the 1-2-AX task, in one harness with on-line GLAS, and for episodic tasks.

Tabular Q-learning needs nothing more; the LSTMs (supervised, and from reward) need the
``baselines`` extra (``pip install 'triune[baselines]'``, which pins the CPU build
torch==2.13.0); popgym's tasks need the extra ``popgym``.
"""

from triune.baselines._criterion import Criterion, StreakCriterion
from triune.baselines._episodes import (
    EPISODIC_LEARNERS,
    SCORED,
    EpisodesResult,
    EpisodicLearner,
    make_task,
    run_episodes,
)
from triune.baselines._harness import (
    LOOPS_PER_EPOCH,
    STREAK,
    CriterionKind,
    RunResult,
    learners,
    run_glas,
    run_lstm,
    run_qlearning,
    standard_env,
)
from triune.baselines.qlearning import TabularQ

__all__ = [
    "EPISODIC_LEARNERS",
    "LOOPS_PER_EPOCH",
    "SCORED",
    "STREAK",
    "Criterion",
    "CriterionKind",
    "EpisodesResult",
    "EpisodicLearner",
    "RunResult",
    "StreakCriterion",
    "TabularQ",
    "learners",
    "make_task",
    "run_episodes",
    "run_glas",
    "run_lstm",
    "run_qlearning",
    "standard_env",
]
