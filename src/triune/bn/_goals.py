"""The goals of a behavior network: permanent, once-only and protected."""

from __future__ import annotations

from collections.abc import Iterable

from triune.errors import ValidationError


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
    """

    def __init__(
        self,
        permanent: Iterable[str] = (),
        once_only: Iterable[str] = (),
        protected: Iterable[str] = (),
    ) -> None:
        self.permanent: set[str] = _names(permanent, "permanent")
        self.once_only: set[str] = _names(once_only, "once_only")
        self.protected: set[str] = _names(protected, "protected")
        self.achieved: list[str] = []
        """Once-only goals dropped so far, in the order they were achieved (ties sorted)."""
        self.version = 0
        """Counts the changes, so that indexes built from the goals know when to rebuild."""

    def current(self) -> frozenset[str]:
        """G(t): the permanent goals and the once-only goals not yet achieved."""
        return frozenset(self.permanent | self.once_only)

    def drop_achieved(self, state: Iterable[str]) -> list[str]:
        """Drop the once-only goals that are true in ``state``; return them, sorted."""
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

    def copy(self) -> Goals:
        """An independent copy."""
        other = Goals(self.permanent, self.once_only, self.protected)
        other.achieved = list(self.achieved)
        return other

    def to_json(self) -> dict[str, list[str]]:
        """The goals as JSON data, each list sorted."""
        return {
            "permanent": sorted(self.permanent),
            "once_only": sorted(self.once_only),
            "protected": sorted(self.protected),
            "achieved": list(self.achieved),
        }

    def __repr__(self) -> str:
        return (
            f"Goals(permanent={sorted(self.permanent)}, once_only={sorted(self.once_only)}, "
            f"protected={sorted(self.protected)})"
        )
