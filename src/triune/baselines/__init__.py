"""Baselines for the 1-2-AX task, in one harness with on-line GLAS.

Tabular Q-learning needs nothing more; the LSTM needs the ``baselines`` extra
(``pip install 'triune[baselines]'``, which pins the CPU build torch==2.13.0).
"""

from triune.baselines._criterion import Criterion, StreakCriterion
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
    "LOOPS_PER_EPOCH",
    "STREAK",
    "Criterion",
    "CriterionKind",
    "RunResult",
    "StreakCriterion",
    "TabularQ",
    "learners",
    "run_glas",
    "run_lstm",
    "run_qlearning",
    "standard_env",
]
