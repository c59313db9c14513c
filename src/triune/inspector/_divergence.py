"""Where two recordings of a run part: the first step whose turns or writes differ."""

from __future__ import annotations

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
class Divergence:
    """The first step where two runs part, and what differs there (``a`` and ``b``)."""

    step: int
    differences: list[dict[str, Any]] = field(default_factory=list)
    """Up to :data:`LISTED`: ``what`` (``"codelet"``, ``"memory"`` or ``"run"``), ``name``,
    and what each run had (``a``, ``b``)."""
    count: int = 0
    """How many differences the step has in all."""

    def to_json(self) -> dict[str, Any]:
        """The divergence as JSON data."""
        return {"step": self.step, "differences": self.differences, "count": self.count}

    def sentence(self, a: str, b: str) -> str:
        """One line saying where ``a`` and ``b`` part and how."""
        first = self.differences[0]
        if first["what"] == "run":
            ended, going = (a, b) if first["a"] < first["b"] else (b, a)
            return (
                f"{a} and {b} agree up to step {self.step - 1}, where {ended} ends; {going} "
                f"goes on to step {max(first['a'], first['b'])}"
            )
        what = "turn" if first["what"] == "codelet" else "write of"
        here, there = _shown(first["a"]), _shown(first["b"])
        told = f"the {what} {first['name']} is {here} in {a}, {there} in {b}"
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
            out.append({"what": "codelet", "name": name, "a": here, "b": there})
    for name in sorted(a.writes.keys() | b.writes.keys()):
        here, there = a.writes.get(name), b.writes.get(name)
        if here != there:
            out.append(
                {
                    "what": "memory",
                    "name": name,
                    "a": NOT_WRITTEN if here is None else here[0],
                    "b": NOT_WRITTEN if there is None else there[0],
                    "writers": [
                        None if here is None else here[1],
                        None if there is None else there[1],
                    ],
                }
            )
    return out


def first_divergence(a: Iterable[StepDone], b: Iterable[StepDone]) -> Divergence | None:
    """The first step where runs ``a`` and ``b`` differ, or ``None`` where they never do.

    Steps are compared by number: a step only one run recorded differs in all it did. A run
    that ends first parts from the other at the step after its last.
    """
    last = {"a": 0, "b": 0}
    pairs = itertools.zip_longest(a, b)
    for here, there in pairs:
        if here is None or there is None:  # one run ended: the other's last step is counted
            going = there if here is None else here
            assert going is not None
            final = going.step
            for rest in pairs:
                final = (rest[0] or rest[1] or going).step
            ended = "a" if here is None else "b"
            ends = {"a": last["a"], "b": last["b"], ("b" if ended == "a" else "a"): final}
            stop = {"what": "run", "name": "last step", "a": ends["a"], "b": ends["b"]}
            return Divergence(last[ended] + 1, [stop], 1)
        last["a"], last["b"] = here.step, there.step
        if here.step != there.step:  # a step one run has and the other skipped
            step = min(here.step, there.step)
            only = StepDone(step, {}, {})
            found = (
                step_differences(here, only) if here.step == step else step_differences(only, there)
            )
        else:
            step, found = here.step, step_differences(here, there)
        if found:
            return Divergence(step, found[:LISTED], len(found))
    return None
