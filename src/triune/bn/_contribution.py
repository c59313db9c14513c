"""One link's share of a behavior's activation at a step, for explanations."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Contribution:
    """One link's share of a term.

    Attributes:
        term: ``state``, ``goals``, ``protect``, ``backward``, ``forward`` or ``take``.
        proposition: The proposition of the link (for ``take``: the true
            preconditions of ``source`` that the behavior deletes, comma-separated).
        source: The behavior the energy comes from (``None`` for state and goals).
        amount: The signed contribution to the activation.
        note: How it was computed, or why it was zero.
    """

    term: str
    proposition: str
    source: str | None
    amount: float
    note: str = ""


def goal_note(goal: bool, advised: float) -> str:
    """How a goal link's energy was weighed: a goal, a learner's advice, or both."""
    if advised and goal:
        return f"(goal, and advice {advised:.4g})"
    return f"(advice {advised:.4g})" if advised else "(goal)"
