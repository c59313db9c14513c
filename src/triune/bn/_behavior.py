"""Behavior: one competence module of a behavior network (thesis Expression 4.2)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from triune.errors import ValidationError

LIST_FIELDS = ("preconditions", "soft_preconditions", "add", "delete")


def _propositions(value: object, owner: str, field_name: str) -> tuple[str, ...]:
    if isinstance(value, str) or not isinstance(value, Iterable):
        raise ValidationError(
            f"{owner}: field {field_name!r} must be a list of proposition names, got {value!r}"
        )
    items = tuple(value)
    seen: set[str] = set()
    for item in items:
        if not isinstance(item, str) or not item.strip():
            raise ValidationError(
                f"{owner}: field {field_name!r} must hold non-empty proposition names, got {item!r}"
            )
        if item in seen:
            raise ValidationError(f"{owner}: field {field_name!r} lists {item!r} twice")
        seen.add(item)
    return items


@dataclass(frozen=True, init=False)
class Behavior:
    """A behavior x = (c_x, s_x, a_x, d_x): what it needs, would like, adds and deletes.

    Attributes:
        name: Unique within a network.
        preconditions: c_x, propositions that must all be true for it to be executable.
        soft_preconditions: s_x, propositions that feed it energy as preconditions do,
            but never block it.
        add: a_x, propositions expected to become true when it runs.
        delete: d_x, propositions expected to become false when it runs.

    Raises:
        ValidationError: an empty name, a list that is not a list of non-empty
            names, a name listed twice, a proposition that is both a precondition
            and a soft precondition, or both added and deleted.

    Examples:
        >>> eat = Behavior("EAT", ["foundFood"], ["hungry"], add=["not_hungry"], delete=["hungry"])
        >>> eat.soft_preconditions
        ('hungry',)
    """

    name: str
    preconditions: tuple[str, ...]
    soft_preconditions: tuple[str, ...]
    add: tuple[str, ...]
    delete: tuple[str, ...]

    def __init__(
        self,
        name: str,
        preconditions: Iterable[str] = (),
        soft_preconditions: Iterable[str] = (),
        add: Iterable[str] = (),
        delete: Iterable[str] = (),
    ) -> None:
        if not isinstance(name, str) or not name.strip():
            raise ValidationError(f"behavior: a name must be a non-empty string, got {name!r}")
        owner = f"behavior {name!r}"
        object.__setattr__(self, "name", name)
        values = {
            "preconditions": preconditions,
            "soft_preconditions": soft_preconditions,
            "add": add,
            "delete": delete,
        }
        for field_name, value in values.items():
            object.__setattr__(self, field_name, _propositions(value, owner, field_name))
        both = set(self.preconditions) & set(self.soft_preconditions)
        if both:
            raise ValidationError(
                f"{owner}: {sorted(both)} are both preconditions and soft preconditions; "
                "a proposition is one or the other"
            )
        undone = set(self.add) & set(self.delete)
        if undone:
            raise ValidationError(f"{owner}: {sorted(undone)} are both added and deleted")

    def propositions(self) -> set[str]:
        """Every proposition the behavior mentions."""
        return {p for name in LIST_FIELDS for p in getattr(self, name)}
