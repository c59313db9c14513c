"""Scenarios: a behavior network with its world's timeline of changes, step by step."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from triune._checks import whole
from triune.bn._behavior import Behavior
from triune.bn._network import BehaviorNetwork
from triune.bn._step_result import StepResult

GOAL_KEYS = ("permanent", "once_only", "protected")
GOAL_WEIGHTS = ("importance", "relevance")
"""What an extended network's goals may say besides their kinds."""


@dataclass(frozen=True)
class TimelineEvent:
    """A change applied before the step with index ``step`` runs.

    Attributes:
        step: The step index (from 0).
        set: Propositions that become true (in an extended network: or get the truth
            values of ``truth``).
        unset: Propositions that become false.
        truth: In an extended network, the truth values ``set`` gives, by proposition.
        goals: Goals added, by kind (``permanent``, ``once_only``, ``protected``).
        remove_goals: Goals removed from every kind.
    """

    step: int
    set: tuple[str, ...] = ()
    unset: tuple[str, ...] = ()
    goals: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    remove_goals: tuple[str, ...] = ()
    truth: Mapping[str, float] = field(default_factory=dict)

    def apply(self, network: BehaviorNetwork) -> None:
        """Apply the change to ``network``."""
        if self.set or self.unset:
            network.update_state(set=self.changes(), unset=self.unset)
        if self.goals:
            network.goals.add(**self.goals)
        if self.remove_goals:
            network.goals.remove(self.remove_goals)

    def changes(self) -> tuple[str, ...] | dict[str, float]:
        """What ``set`` makes true: names, or their truth values where ``truth`` gives them."""
        if not self.truth:
            return self.set
        return {p: self.truth.get(p, 1.0) for p in self.set}

    def to_json(self) -> dict[str, Any]:
        """The event as it is written in a file (empty fields left out)."""
        out: dict[str, Any] = {"step": self.step}
        for key in ("set", "unset", "remove_goals"):
            if getattr(self, key):
                out[key] = list(getattr(self, key))
        if self.truth:
            out["set"] = {p: self.truth.get(p, 1.0) for p in self.set}
        if self.goals:
            out["goals"] = {k: list(v) for k, v in self.goals.items()}
        return out


MAX_DELAY = 1_000_000
"""The most steps a behavior's effects may wait before they happen."""


@dataclass(frozen=True)
class Effect:
    """What the world does when a behavior runs, in a simulation (``bn run --simulate``).

    Attributes:
        success: The probability that its effects happen (drawn from the simulation's seed).
        delay: Steps before they happen: 0 at the end of the step that selected it.
    """

    success: float = 1.0
    delay: int = 0


class Scenario:
    """A network with its world's timeline: what a network file describes.

    :meth:`step` applies the timeline events due at the next step, then steps
    the network.
    """

    def __init__(
        self,
        network: BehaviorNetwork,
        timeline: Sequence[TimelineEvent] = (),
        *,
        name: str | None = None,
        description: str | None = None,
        source: str | None = None,
        effects: Mapping[str, Effect] | None = None,
    ) -> None:
        self.network = network
        self.effects: dict[str, Effect] = dict(effects or {})
        """What the world does when a behavior runs, where the file says (else :class:`Effect`)."""
        self.timeline = tuple(sorted(timeline, key=lambda e: e.step))
        self.name = name
        self.description = description
        self.source = source

    def step(self) -> StepResult:
        """Apply the events of the next step, then run it."""
        now = self.network.step_count
        for event in self.timeline:
            if event.step == now:
                event.apply(self.network)
        return self.network.step()

    def run(self, steps: int) -> Iterator[StepResult]:
        """Run ``steps`` steps, yielding each result."""
        steps = whole(steps, "scenario", "steps")
        for _ in range(steps):
            yield self.step()

    def to_json(self) -> dict[str, Any]:
        """The scenario in the file format (the network as it is now)."""
        net = self.network
        p = net.parameters
        out: dict[str, Any] = {}
        if self.name is not None:
            out["name"] = self.name
        if self.description is not None:
            out["description"] = self.description
        out["mode"] = p.mode.name
        out["parameters"] = {k: getattr(p, k) for k in p.mode.syntax.parameters}
        if net.resources:
            out["resources"] = dict(net.resources)
        out["behaviors"] = [
            {
                "name": b.name,
                "preconditions": list(b.preconditions),
                "soft_preconditions": list(b.soft_preconditions),
                "add": _effects(b.add, b),
                "delete": _effects(b.delete, b),
                **({"uses": dict(b.uses)} if b.uses else {}),
                **(
                    {"world": {"success": w.success, "delay": w.delay}}
                    if (w := self.effects.get(b.name)) is not None
                    else {}
                ),
            }
            for b in net.behaviors
        ]
        truth = net.truth
        partial = any(v != 1.0 for v in truth.values())
        out["state"] = dict(sorted(truth.items())) if partial else sorted(net.state)
        out["goals"] = {k: sorted(getattr(net.goals, k)) for k in GOAL_KEYS}
        for key in GOAL_WEIGHTS:
            if getattr(net.goals, key):
                out["goals"][key] = dict(sorted(getattr(net.goals, key).items()))
        if self.timeline:
            out["timeline"] = [e.to_json() for e in self.timeline]
        return out


def _effects(names: tuple[str, ...], behavior: Behavior) -> list[str] | dict[str, float]:
    """An add or delete list as a file writes it: a mapping only where an expectation is not 1."""
    if all(behavior.expectation(p) == 1.0 for p in names):
        return list(names)
    return {p: behavior.expectation(p) for p in names}
