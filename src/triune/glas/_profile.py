"""Walk profiles: the rules of GLAS' walk and fitness, as one frozen value.

A profile is a choice among enumerated rules: what a stimulus no node holds does, whether a
node seeing its own stimulus moves on, where an end node moves on, what an intermediate node
does with a stimulus none of its children holds, and which fitness formula scores the walk.
The three shipped profiles are named instances (:data:`PUBLISHED`, :data:`THESIS`,
:data:`RESETTING`); any other combination is a new :class:`WalkProfile`. A name is read once,
where it enters (the command line, a file, a configuration), by :func:`walk_profile`; below
that, the walk, the table compiler, the compiled kernel and the exhaustive search read only the
rules.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray

from triune.errors import ValidationError


class UnknownStimulus(Enum):
    """What a stimulus that no node of the tree holds does."""

    WALK = "walk"
    """It is walked like any other (Algorithm 2)."""
    ROOT_ANSWERS = "root-answers"
    """The current node stays, and the root answers."""


class OwnStimulus(Enum):
    """What a start or intermediate node does with its own stimulus."""

    MOVES = "moves"
    """It moves to its first child holding it, as with any stimulus (Algorithm 2)."""
    STAYS = "stays"
    """It stays."""


class EndNode(Enum):
    """Where an end node moves on (when no start node holds the stimulus)."""

    TO_START = "to-start"
    """Back to its start node (Algorithm 2)."""
    THROUGH_START = "through-start"
    """To its start node, then on as that start node would move."""


class Unmatched(Enum):
    """What an intermediate node does with a stimulus none of its children holds (not its own)."""

    STAYS = "stays"
    """It stays."""
    MOVES_AS_END = "moves-as-end"
    """It moves on as an end node does: a context the tree has not learned ends the memory."""


class FitnessFormula(Enum):
    """How a walk's reward is scored."""

    PUBLISHED = "published"
    """ρ − (N + 1) + n_start / (N + 1)."""
    THESIS = "thesis"
    """ρ + ι − N, with ι = 1 − n_i / n_e (Expressions 5.1 and 5.2)."""


RULES: dict[str, type[Enum]] = {
    "unknown": UnknownStimulus,
    "own": OwnStimulus,
    "end": EndNode,
    "unmatched": Unmatched,
    "fitness": FitnessFormula,
}
"""Each rule of a profile, by its field name: the enumeration of its choices."""

Number = TypeVar("Number", float, NDArray[np.float64])


@dataclass(frozen=True)
class WalkProfile:
    """The rules a tree is walked and scored by.

    Two profiles with the same rules are the same profile, whatever their names.

    Attributes:
        name: How results and messages name it.
        unknown: What a stimulus no node holds does.
        own: What a start or intermediate node does with its own stimulus.
        end: Where an end node moves on.
        unmatched: What an intermediate node does with a stimulus none of its children holds.
        fitness: The fitness formula.

    Examples:
        >>> quick = WalkProfile("quick", end=EndNode.TO_START)
        >>> quick == PUBLISHED, quick.rules()
        (False, (True, True, False, False))
    """

    name: str = field(compare=False)
    unknown: UnknownStimulus = UnknownStimulus.ROOT_ANSWERS
    own: OwnStimulus = OwnStimulus.STAYS
    end: EndNode = EndNode.THROUGH_START
    unmatched: Unmatched = Unmatched.STAYS
    fitness: FitnessFormula = FitnessFormula.PUBLISHED

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValidationError(
                f"GLAS profile: name must be a non-empty string, got {self.name!r}"
            )
        for key, kind in RULES.items():
            value = getattr(self, key)
            if not isinstance(value, kind):
                raise ValidationError(
                    f"GLAS profile {self.name!r}: {key} must be a {kind.__name__}, got {value!r}"
                )

    def __str__(self) -> str:
        return self.name

    def rules(self) -> tuple[bool, bool, bool, bool]:
        """The walk's rules as the compiled kernel takes them.

        (the root answers unknown stimuli, a node stays on its own stimulus, an end node moves
        through its start node, an unmatched intermediate node moves as an end node does).
        """
        return (
            self.unknown is UnknownStimulus.ROOT_ANSWERS,
            self.own is OwnStimulus.STAYS,
            self.end is EndNode.THROUGH_START,
            self.unmatched is Unmatched.MOVES_AS_END,
        )

    def score(
        self, reward: Number, n: int, n_start: Any, n_intermediate: Any, n_events: int
    ) -> Number:
        """The fitness of a walk (a number, or one per tree when given arrays)."""
        if self.fitness is FitnessFormula.PUBLISHED:
            value: Number = reward - (n + 1) + n_start / (n + 1)
            return value
        iota = 1.0 - (n_intermediate / n_events if n_events else 0.0)
        return reward + iota - n

    def to_json(self) -> dict[str, str]:
        """Its name and rules, as JSON data."""
        return {"name": self.name, **{key: getattr(self, key).value for key in RULES}}

    @classmethod
    def from_json(cls, data: Any, source: str = "GLAS profile") -> WalkProfile:
        """From :meth:`to_json`'s data, or the name of a shipped profile."""
        if isinstance(data, str):
            return walk_profile(data, source)
        if not isinstance(data, dict):
            raise ValidationError(f"{source}: must be a profile's name or rules, got {data!r}")
        unknown = set(data) - {"name", *RULES}
        if unknown:
            raise ValidationError(f"{source}: unknown field {sorted(unknown)[0]!r}")
        rules: dict[str, Any] = {}
        for key, kind in RULES.items():
            if key not in data:
                raise ValidationError(f"{source}: field {key!r} is missing")
            choices = [member.value for member in kind]
            if data[key] not in choices:
                raise ValidationError(
                    f"{source}: field {key!r} must be one of {', '.join(choices)}, "
                    f"got {data[key]!r}"
                )
            rules[key] = kind(data[key])
        return cls(data.get("name", "custom"), **rules)


PUBLISHED = WalkProfile("published")
"""The semantics of the implementation behind the thesis' Figure 5.9 and its numbers."""
THESIS = WalkProfile(
    "thesis",
    unknown=UnknownStimulus.WALK,
    own=OwnStimulus.MOVES,
    end=EndNode.TO_START,
    fitness=FitnessFormula.THESIS,
)
"""Algorithm 2 and Expressions 5.1 and 5.2 as written."""
RESETTING = WalkProfile("resetting", unmatched=Unmatched.MOVES_AS_END)
"""The published walk and fitness, but an unmatched intermediate node moves on as an end node."""

PROFILES: tuple[WalkProfile, ...] = (PUBLISHED, THESIS, RESETTING)
"""The shipped profiles."""
PROFILE_NAMES: tuple[str, ...] = tuple(p.name for p in PROFILES)
"""Their names, as the command line and files give them."""


def walk_profile(name: str, source: str = "GLAS") -> WalkProfile:
    """The shipped profile named ``name``; else a :class:`~triune.errors.ValidationError`."""
    for profile in PROFILES:
        if profile.name == name:
            return profile
    raise ValidationError(
        f"{source}: unknown profile {name!r}; profiles: {', '.join(PROFILE_NAMES)}"
    )
