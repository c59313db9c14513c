"""A world state as given: true propositions, or truth values, checked for the network's mode."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from triune._checks import unit_interval
from triune._limits import brief
from triune.errors import ValidationError


def state_set(propositions: Iterable[str]) -> set[str]:
    """The names of ``propositions``: a collection of non-empty strings (not one string)."""
    if isinstance(propositions, str):
        raise ValidationError(
            f"world state must be a collection of propositions, got the string {propositions!r}"
        )
    out = set(propositions)
    for p in out:
        if not isinstance(p, str) or not p.strip():
            raise ValidationError(f"world state: propositions are non-empty strings, got {p!r}")
    return out


def truth_values(
    propositions: Iterable[str] | Mapping[str, float], graded: bool
) -> dict[str, float]:
    """Each proposition's truth value (1 for each one named in a list; zeros kept).

    Raises:
        ValidationError: a bad name, a value outside [0, 1], or a value
            between 0 and 1 (not ``graded``).
    """
    if not isinstance(propositions, Mapping):
        return dict.fromkeys(sorted(state_set(propositions)), 1.0)
    state_set(propositions.keys())
    values = {
        p: unit_interval(v, "world state", f"the truth of {brief(p)}")
        for p, v in propositions.items()
    }
    if not graded:
        partial = sorted(p for p, v in values.items() if v not in (0.0, 1.0))
        if partial:
            raise ValidationError(
                f"world state: truth values between 0 and 1 ({', '.join(partial)}) need an "
                "extended network (mode: extended)"
            )
    return values


NEGATION = "not "
"""In an extended or Dorer network ``"not p"`` is the negation of ``p``: its truth is 1 − τ(p)."""


def literal(name: str) -> tuple[str, bool]:
    """``"not p"`` as ``("p", True)``; any other name as itself, not negated."""
    rest = name[len(NEGATION) :].strip() if name.startswith(NEGATION) else ""
    return (rest, True) if rest else (name, False)


def truth_of(name: str, truth: Mapping[str, float]) -> float:
    """τ of a proposition in ``truth``, ``"not p"`` read as 1 − τ(p)."""
    base, negated = literal(name)
    value = truth.get(base, 0.0)
    return 1.0 - value if negated else value


def effect_changes(
    add: Iterable[str], delete: Iterable[str], negations: bool
) -> tuple[list[str], list[str]]:
    """What a behavior's effects make true and what false, in the world's propositions.

    With ``negations`` an add ``"not p"`` makes p false and a delete ``"not p"`` makes p true;
    without, every name is a proposition of its own.
    """
    if not negations:
        return list(add), list(delete)
    made_true: list[str] = []
    made_false: list[str] = []
    for name in add:
        base, negated = literal(name)
        (made_false if negated else made_true).append(base)
    for name in delete:
        base, negated = literal(name)
        (made_true if negated else made_false).append(base)
    return made_true, made_false
