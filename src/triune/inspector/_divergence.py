"""Where two recordings of a run part: the first step whose turns or writes differ."""

from __future__ import annotations

import collections
import itertools
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

TURNS = ("codelet_ran", "codelet_skipped", "codelet_failed")
"""The kinds of event that are a codelet's turn."""
LISTED = 20
"""A divergence lists at most this many of its step's differences (it counts them all)."""
NO_TURN = "no turn"
NOT_WRITTEN = "not written"


@dataclass(frozen=True)
class StepDone:
    """What a step did: each codelet's outcome, each memory's last write (value, writer)."""

    step: int
    outcomes: Mapping[str, Any]
    writes: Mapping[str, tuple[Any, Any]]

    @classmethod
    def of(cls, summary: Mapping[str, Any]) -> StepDone:
        """A step's summary (as ``/steps/{t}`` answers it) without its times and values."""
        writes = {m: (w["value"], w["writer"]) for m, w in summary.get("writes", {}).items()}
        return cls(int(summary["step"]), dict(summary.get("outcomes", {})), writes)


@dataclass(frozen=True)
class DifferenceKind:
    """A kind of thing two runs can do differently in a step, and how a sentence names it."""

    what: str
    """Its name in the JSON (``what``)."""
    said: str
    """How a sentence names one ("the turn", then the codelet's name)."""

    def difference(self, name: str, a: Any, b: Any, **more: Any) -> dict[str, Any]:
        """One difference of this kind, as JSON data: what each run had."""
        return {"what": self.what, "name": name, "a": a, "b": b, **more}


TURN = DifferenceKind("codelet", "the turn")
WRITE = DifferenceKind("memory", "the write of")
KINDS = {kind.what: kind for kind in (TURN, WRITE)}


@dataclass(frozen=True)
class Divergence:
    """The first step where two runs part, and what differs there (``a`` and ``b``)."""

    step: int
    differences: list[dict[str, Any]] = field(default_factory=list)
    """Up to :data:`LISTED` of the step's differences (:meth:`DifferenceKind.difference`)."""
    count: int = 0
    """How many differences the step has in all."""
    ends: tuple[int, int] | None = None
    """When one run ended first, each run's last step (they agreed up to the shorter's)."""

    def to_json(self) -> dict[str, Any]:
        """The divergence as JSON data (a run that ended is a difference of ``what`` run)."""
        differences = self.differences
        if self.ends is not None:
            a, b = self.ends
            differences = [{"what": "run", "name": "last step", "a": a, "b": b}]
        return {"step": self.step, "differences": differences, "count": max(self.count, 1)}

    def sentence(self, a: str, b: str) -> str:
        """One line saying where ``a`` and ``b`` part and how."""
        if self.ends is not None:
            ended, going = (a, b) if self.ends[0] < self.ends[1] else (b, a)
            return (
                f"{a} and {b} agree up to step {self.step - 1}, where {ended} ends; {going} "
                f"goes on to step {max(self.ends)}"
            )
        first = self.differences[0]
        here, there = _shown(first["a"]), _shown(first["b"])
        told = f"{KINDS[first['what']].said} {first['name']} is {here} in {a}, {there} in {b}"
        more = self.count - 1
        others = f" (and {more} more difference{'s' if more > 1 else ''})" if more else ""
        return f"{a} and {b} part at step {self.step}: {told}{others}"


def _shown(value: Any) -> str:
    text = value if isinstance(value, str) else json.dumps(value, default=repr)
    return text if len(text) <= 60 else text[:57] + "..."


def step_differences(a: StepDone, b: StepDone) -> list[dict[str, Any]]:
    """What one step did differently in two runs: turns first, then writes, by name."""
    out = []
    for name in sorted(a.outcomes.keys() | b.outcomes.keys()):
        here, there = a.outcomes.get(name, NO_TURN), b.outcomes.get(name, NO_TURN)
        if here != there:
            out.append(TURN.difference(name, here, there))
    for name in sorted(a.writes.keys() | b.writes.keys()):
        here, there = (
            a.writes.get(name, (NOT_WRITTEN, None)),
            b.writes.get(name, (NOT_WRITTEN, None)),
        )
        if here != there:
            out.append(WRITE.difference(name, here[0], there[0], writers=[here[1], there[1]]))
    return out


def first_divergence(a: Iterable[StepDone], b: Iterable[StepDone]) -> Divergence | None:
    """The first step where runs ``a`` and ``b`` differ, or ``None`` where they never do.

    Steps are compared by number: a step only one run recorded differs in all it did. A run
    that ends first parts from the other at the step after its last.
    """
    last_a = last_b = 0
    pairs = itertools.zip_longest(a, b)
    for here, there in pairs:
        if here is None or there is None:  # one run ended: the other's last step is counted
            rest = (p[0] or p[1] for p in pairs)
            final = collections.deque(itertools.chain([here or there], rest), maxlen=1)[0]
            assert final is not None
            ends = (last_a, final.step) if here is None else (final.step, last_b)
            return Divergence(min(ends) + 1, ends=ends)
        last_a, last_b = here.step, there.step
        step = min(here.step, there.step)
        nothing = StepDone(step, {}, {})  # a step only one run has: it did all of it alone
        found = step_differences(
            here if here.step == step else nothing, there if there.step == step else nothing
        )
        if found:
            return Divergence(step, found[:LISTED], len(found))
    return None
