"""The solution tree of GLAS (thesis section 5.3.2).

A tree of N nodes is three integer vectors of length N: ``parents`` (1-based,
as in the thesis: node 1 is the root, its parent is 0, and the parent of node
k is one of 1..k−1), ``stimuli`` and ``actions`` (codes). The root always holds
stimulus 0 ("unknown") and action 0 ("ignore"). Concatenated they are the
"solution tree" vector of 3N integers the optimizers search.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from triune._checks import is_whole
from triune._files import parse_json, read_text, write_whole
from triune._limits import brief
from triune.core import state_type
from triune.errors import FileFormatError, ValidationError

Ints = NDArray[np.intp]

ROOT = "root"
START = "start"
INTERMEDIATE = "intermediate"
END = "end"

MAX_CODES = 4096
"""The most stimulus codes, and the most action codes, a tree or an event sequence may use:
codes run from 0 to 4095 (the walk's tables hold a row per node and stimulus code)."""


def _codes(values: Sequence[int], field: str, owner: str) -> tuple[int, ...]:
    if isinstance(values, str | bytes) or not isinstance(values, Sequence | np.ndarray):
        raise ValidationError(f"{owner}: {field} must be a list of integers, got {brief(values)}")
    out = []
    for i, v in enumerate(values):
        if not is_whole(v):
            raise ValidationError(f"{owner}: {field}[{i}] must be an integer, got {brief(v)}")
        out.append(int(v))
    return tuple(out)


def _names(values: Sequence[str] | None, field: str, owner: str) -> tuple[str, ...] | None:
    if values is None:
        return None
    if isinstance(values, str) or not isinstance(values, Sequence):
        raise ValidationError(f"{owner}: {field} must be a list of names, got {brief(values)}")
    for i, v in enumerate(values):
        if not isinstance(v, str) or not v:
            raise ValidationError(f"{owner}: {field}[{i}] must be a non-empty name, got {brief(v)}")
    if len(set(values)) != len(values):
        raise ValidationError(f"{owner}: {field} lists a name twice: {brief(list(values))}")
    return tuple(values)


@state_type("triune.glas.solution_tree")
@dataclass(frozen=True, init=False)
class SolutionTree:
    """A GLAS solution tree: parents (1-based), stimuli and actions, with optional names.

    Args:
        parents: Parent of each node, 1-based; ``parents[0]`` is 0 (the root).
        stimuli: Stimulus code of each node; the root's is 0.
        actions: Action code of each node; the root's is 0.
        stimulus_names: Names of the stimulus codes (code i is ``stimulus_names[i]``).
        action_names: Names of the action codes.
        n_stimuli: How many stimulus codes exist; defaults to ``len(stimulus_names)``.
        n_actions: How many action codes exist; defaults to ``len(action_names)``.

    Raises:
        ValidationError: wrong lengths, a parent that is not an earlier node, a
            root that is not (0, 0, 0), or a code out of range.

    Examples:
        >>> tree = SolutionTree([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])
        >>> tree.kinds()
        ('root', 'start', 'start', 'intermediate', 'intermediate', 'end', 'end')
    """

    parents: tuple[int, ...]
    stimuli: tuple[int, ...]
    actions: tuple[int, ...]
    stimulus_names: tuple[str, ...] | None
    action_names: tuple[str, ...] | None
    n_stimuli: int | None
    n_actions: int | None

    def __init__(
        self,
        parents: Sequence[int],
        stimuli: Sequence[int],
        actions: Sequence[int],
        *,
        stimulus_names: Sequence[str] | None = None,
        action_names: Sequence[str] | None = None,
        n_stimuli: int | None = None,
        n_actions: int | None = None,
    ) -> None:
        owner = "solution tree"
        p = _codes(parents, "parents", owner)
        s = _codes(stimuli, "stimuli", owner)
        a = _codes(actions, "actions", owner)
        if not p:
            raise ValidationError(f"{owner}: a tree has at least one node (the root)")
        if not len(p) == len(s) == len(a):
            raise ValidationError(
                f"{owner}: parents, stimuli and actions must have the same length, got "
                f"{len(p)}, {len(s)} and {len(a)}"
            )
        if (p[0], s[0], a[0]) != (0, 0, 0):
            raise ValidationError(
                f"{owner}: the root (node 1) must be (parent 0, stimulus 0, action 0), "
                f"got ({p[0]}, {s[0]}, {a[0]})"
            )
        for k in range(1, len(p)):
            if not 1 <= p[k] <= k:
                raise ValidationError(
                    f"{owner}: node {k + 1} has parent {p[k]}; a parent must be an earlier "
                    f"node, 1..{k}"
                )
        s_names = _names(stimulus_names, "stimulus_names", owner)
        a_names = _names(action_names, "action_names", owner)
        n_s = n_stimuli if n_stimuli is not None else (len(s_names) if s_names else None)
        n_a = n_actions if n_actions is not None else (len(a_names) if a_names else None)
        for field, count in (("n_stimuli", n_s), ("n_actions", n_a)):
            if count is not None and not 1 <= count <= MAX_CODES:
                raise ValidationError(
                    f"{owner}: {field} must be from 1 to {MAX_CODES}, got {count}"
                )
        for field, codes, limit in (("stimuli", s, n_s), ("actions", a, n_a)):
            for k, code in enumerate(codes):
                if code < 0 or code >= (MAX_CODES if limit is None else limit):
                    allowed = f"0..{(MAX_CODES if limit is None else limit) - 1}"
                    raise ValidationError(
                        f"{owner}: {field}[{k}] (node {k + 1}) is {code}, out of range {allowed}"
                    )
        for name, names, limit in (("stimulus", s_names, n_s), ("action", a_names, n_a)):
            if names is not None and limit is not None and len(names) != limit:
                raise ValidationError(
                    f"{owner}: {len(names)} {name} names for {limit} {name} codes"
                )
        object.__setattr__(self, "parents", p)
        object.__setattr__(self, "stimuli", s)
        object.__setattr__(self, "actions", a)
        object.__setattr__(self, "stimulus_names", s_names)
        object.__setattr__(self, "action_names", a_names)
        object.__setattr__(self, "n_stimuli", n_s)
        object.__setattr__(self, "n_actions", n_a)

    @property
    def n(self) -> int:
        """The number of nodes N."""
        return len(self.parents)

    def kinds(self) -> tuple[str, ...]:
        """Each node's kind.

        ``root``, ``start`` (child of the root), ``end`` (no children, not a start node) or
        ``intermediate``.
        """
        has_children = [False] * self.n
        for k in range(1, self.n):
            has_children[self.parents[k] - 1] = True
        out = [ROOT]
        for k in range(1, self.n):
            if self.parents[k] == 1:
                out.append(START)
            elif has_children[k]:
                out.append(INTERMEDIATE)
            else:
                out.append(END)
        return tuple(out)

    def children(self, node: int) -> list[int]:
        """The children of 1-based ``node``, in order."""
        return [k + 1 for k in range(1, self.n) if self.parents[k] == node]

    def all_children(self) -> list[list[int]]:
        """Every node's children, in order, at once: entry ``k`` for 1-based node ``k + 1``."""
        out: list[list[int]] = [[] for _ in range(self.n)]
        for k in range(1, self.n):
            out[self.parents[k] - 1].append(k + 1)
        return out

    def start_of(self, node: int) -> int:
        """The start node above 1-based ``node`` (itself for a start node; 1 for the root)."""
        while node != 1 and self.parents[node - 1] != 1:
            node = self.parents[node - 1]
        return node

    def stimulus_name(self, code: int) -> str:
        """The name of a stimulus code (the code itself when there are no names)."""
        return self.stimulus_names[code] if self.stimulus_names else str(code)

    def action_name(self, code: int) -> str:
        """The name of an action code (the code itself when there are no names)."""
        return self.action_names[code] if self.action_names else str(code)

    def to_vector(self) -> list[int]:
        """The 3N-integer solution vector: parents, then stimuli, then actions."""
        return [*self.parents, *self.stimuli, *self.actions]

    @classmethod
    def from_vector(cls, vector: Sequence[int], **names: Any) -> SolutionTree:
        """The tree of a 3N-integer solution vector (``names`` as for the constructor).

        Raises:
            ValidationError: the length is not a multiple of 3, or the tree is invalid.
        """
        values = _codes(vector, "solution vector", "solution tree")
        if len(values) % 3 or not values:
            raise ValidationError(
                f"solution tree: a solution vector has 3N integers, got {len(values)}"
            )
        n = len(values) // 3
        return cls(values[:n], values[n : 2 * n], values[2 * n :], **names)

    def with_actions(self, actions: Sequence[int]) -> SolutionTree:
        """The same tree with other actions."""
        return SolutionTree(
            self.parents,
            self.stimuli,
            actions,
            stimulus_names=self.stimulus_names,
            action_names=self.action_names,
            n_stimuli=self.n_stimuli,
            n_actions=self.n_actions,
        )

    def with_names(
        self, stimulus_names: Sequence[str] | None, action_names: Sequence[str] | None
    ) -> SolutionTree:
        """The same tree with names (and the code ranges they imply)."""
        return SolutionTree(
            self.parents,
            self.stimuli,
            self.actions,
            stimulus_names=stimulus_names,
            action_names=action_names,
        )

    def to_json(self) -> dict[str, Any]:
        """The tree as JSON data (parents 1-based, names when known)."""
        out: dict[str, Any] = {
            "parents": list(self.parents),
            "stimuli": list(self.stimuli),
            "actions": list(self.actions),
        }
        if self.stimulus_names is not None:
            out["stimulus_names"] = list(self.stimulus_names)
        if self.action_names is not None:
            out["action_names"] = list(self.action_names)
        return out

    @classmethod
    def from_json(cls, data: Any, source: str = "<tree>") -> SolutionTree:
        """The tree of JSON data of :meth:`to_json`'s shape.

        Raises:
            FileFormatError: not that shape, or an invalid tree; the message names ``source``.
        """
        allowed = ("parents", "stimuli", "actions", "stimulus_names", "action_names")
        if not isinstance(data, dict):
            raise FileFormatError(f"{source}: a tree is a JSON object, got {type(data).__name__}")
        unknown = [k for k in data if k not in allowed]
        if unknown:
            raise FileFormatError(
                f"{source}: unknown key {brief(unknown[0])}; allowed: {', '.join(allowed)}"
            )
        missing = [k for k in allowed[:3] if k not in data]
        if missing:
            raise FileFormatError(f"{source}: the tree has no {missing[0]!r} list")
        try:
            return cls(
                data["parents"],
                data["stimuli"],
                data["actions"],
                stimulus_names=data.get("stimulus_names"),
                action_names=data.get("action_names"),
            )
        except ValidationError as exc:
            raise FileFormatError(f"{source}: {exc}") from None

    @classmethod
    def load(cls, path: str | Path) -> SolutionTree:
        """Read a tree from a JSON file.

        Raises:
            FileFormatError: unreadable, not JSON, or not a valid tree.
        """
        text = read_text(path)
        data = parse_json(text, str(path))
        return cls.from_json(data, str(path))

    def save(self, path: str | Path) -> None:
        """Write the tree as JSON, whole or not at all."""
        write_whole(path, json.dumps(self.to_json()) + "\n")
