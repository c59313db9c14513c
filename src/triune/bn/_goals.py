"""The goals of a behavior network: permanent, once-only and protected."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from triune._checks import finite
from triune._limits import brief
from triune.bn._truth import truth_of
from triune.errors import ValidationError

IMPORTANCE_LIMIT = 1e6
"""The largest importance a goal may have."""


def _names(values: Iterable[str], what: str) -> set[str]:
    if isinstance(values, str):
        raise ValidationError(f"goals: {what} must be a list of propositions, got {values!r}")
    out = set()
    for value in values:
        if not isinstance(value, str) or not value.strip():
            raise ValidationError(f"goals: {what} must hold non-empty propositions, got {value!r}")
        out.add(value)
    return out


class Goals:
    """What the agent wants to be true, and what it wants to keep true.

    - *permanent* goals are pursued forever;
    - *once-only* goals are pursued until they are observed true, then dropped
      for good (they move to :attr:`achieved`);
    - *protected* goals take energy from behaviors that would undo them while
      they are true (R(t) = P ∩ S(t)).

    G(t), the goals that feed energy, is the permanent goals plus the once-only
    goals not yet achieved.

    An extended network also reads each goal's *importance* (static, 1 unless given) and
    *relevance*: the name of a proposition whose truth value says how much the goal matters
    in the situation (a goal without one is always fully relevant).
    """

    def __init__(
        self,
        permanent: Iterable[str] = (),
        once_only: Iterable[str] = (),
        protected: Iterable[str] = (),
        *,
        importance: Mapping[str, float] | None = None,
        relevance: Mapping[str, str] | None = None,
    ) -> None:
        self.permanent: set[str] = _names(permanent, "permanent")
        self.once_only: set[str] = _names(once_only, "once_only")
        self.protected: set[str] = _names(protected, "protected")
        self.importance: dict[str, float] = _importance(importance)
        """Each goal's importance, where it is not 1 (an extended network reads it)."""
        self.relevance: dict[str, str] = _relevance(relevance)
        """Each goal's relevance proposition, where it has one (an extended network reads it)."""
        self.achieved: list[str] = []
        """Once-only goals dropped so far, in the order they were achieved (ties sorted)."""
        self.version = 0
        """Counts the changes, so that indexes built from the goals know when to rebuild."""

    def current(self) -> frozenset[str]:
        """G(t): the permanent goals and the once-only goals not yet achieved."""
        return frozenset(self.permanent | self.once_only)

    def drop_achieved(self, state: Iterable[str]) -> list[str]:
        """Drop the once-only goals that are true in ``state``; return them, sorted."""
        if not self.once_only:
            return []
        dropped = sorted(self.once_only.intersection(state))
        if dropped:
            self.once_only.difference_update(dropped)
            self.achieved.extend(dropped)
            self.version += 1
        return dropped

    def add(
        self,
        permanent: Iterable[str] = (),
        once_only: Iterable[str] = (),
        protected: Iterable[str] = (),
    ) -> None:
        """Add goals of each kind."""
        self.permanent |= _names(permanent, "permanent")
        self.once_only |= _names(once_only, "once_only")
        self.protected |= _names(protected, "protected")
        self.version += 1

    def remove(self, goals: Iterable[str]) -> None:
        """Remove goals from every kind (a name that is no goal is ignored)."""
        names = _names(goals, "goals to remove")
        self.permanent -= names
        self.once_only -= names
        self.protected -= names
        self.version += 1

    def strength(self, goal: str, truth: Mapping[str, float]) -> float:
        """A goal's importance times its relevance's truth value in ``truth`` (extended)."""
        relevance = self.relevance.get(goal)
        weight = 1.0 if relevance is None else truth_of(relevance, truth)
        return self.importance.get(goal, 1.0) * weight

    @property
    def extended(self) -> bool:
        """Whether the goals say anything only an extended network reads."""
        return bool(self.importance or self.relevance)

    def copy(self) -> Goals:
        """An independent copy."""
        other = Goals(
            self.permanent,
            self.once_only,
            self.protected,
            importance=self.importance,
            relevance=self.relevance,
        )
        other.achieved = list(self.achieved)
        return other

    def to_json(self) -> dict[str, object]:
        """The goals as JSON data, each list sorted (importance and relevance where given)."""
        out: dict[str, object] = {
            "permanent": sorted(self.permanent),
            "once_only": sorted(self.once_only),
            "protected": sorted(self.protected),
            "achieved": list(self.achieved),
        }
        if self.importance:
            out["importance"] = dict(sorted(self.importance.items()))
        if self.relevance:
            out["relevance"] = dict(sorted(self.relevance.items()))
        return out

    def __repr__(self) -> str:
        return (
            f"Goals(permanent={sorted(self.permanent)}, once_only={sorted(self.once_only)}, "
            f"protected={sorted(self.protected)})"
        )


def _importance(values: Mapping[str, float] | None) -> dict[str, float]:
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise ValidationError(f"goals: importance must map goals to numbers, got {brief(values)}")
    out = {}
    for goal, value in values.items():
        _names([goal], "importance")
        out[goal] = finite(
            value, "goals", f"the importance of {brief(goal)}", 0.0, IMPORTANCE_LIMIT
        )
    return {goal: value for goal, value in out.items() if value != 1.0}


def _relevance(values: Mapping[str, str] | None) -> dict[str, str]:
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise ValidationError(
            f"goals: relevance must map goals to proposition names, got {brief(values)}"
        )
    for goal, proposition in values.items():
        _names([goal], "relevance")
        _names([proposition], f"the relevance of {brief(goal)}")
    return dict(values)
