"""The global workspace: consciousness as a spotlight and a broadcast (thesis 3.3.1)."""

from __future__ import annotations

import time
from typing import Any, Protocol, runtime_checkable

from triune.core._coalition import Coalition
from triune.core._codelet import Codelet
from triune.core._event_bus import EventBus
from triune.core._events import WorkspaceBroadcast
from triune.core._groups import Group
from triune.core._policy import Policy, choose
from triune.core._spotlight import Spotlight
from triune.errors import StateError


@runtime_checkable
class Coalesced(Protocol):
    """A mind as a global workspace sees it: its codelets, in coalitions, and its events.

    It stands alone rather than extending :class:`~triune.core.MindHost`: a protocol that
    derives from one in a compiled module no longer matches at run time.
    """

    events: EventBus

    @property
    def codelets(self) -> tuple[Codelet, ...]:
        """Every codelet, in order."""
        ...

    @property
    def is_running(self) -> bool:
        """Whether the mind is in real-time mode."""
        ...

    @property
    def step_count(self) -> int:
        """How many cognitive cycles have run in stepped mode."""
        ...

    def coalitions(self) -> tuple[Coalition, ...]:
        """The coalitions, now."""
        ...


class GlobalWorkspace(Codelet):
    """The spotlight codelet: picks a coalition and broadcasts its outputs to every codelet.

    Each run it computes the mind's coalitions, leaves out the ones that hold
    a global workspace or write nothing, scores each by its most activated
    codelet and picks one with ``policy`` (:attr:`Policy.MAX` by default; ties
    and random policies use this codelet's seeded generator). The winner's
    output memories become every codelet's :attr:`Codelet.broadcast`. The
    decision is kept in :attr:`spotlight` and :attr:`history`.

    Args:
        name: The codelet's name.
        policy: How the winning coalition is picked.
        history: How many past decisions :attr:`history` keeps.
        **options: Other :class:`Codelet` options (period, activation, ...).
    """

    default_group = Group.CONSCIOUSNESS

    def __init__(
        self,
        name: str = "global_workspace",
        *,
        policy: Policy | str = Policy.MAX,
        history: int = 1000,
        **options: Any,
    ) -> None:
        super().__init__(name, **options)
        self.policy = Policy.parse(policy, f"codelet {name!r}")
        self.spotlight: Spotlight | None = None
        """The latest decision, or ``None`` before the first run."""
        self._history_size = history
        self.history: list[Spotlight] = []
        """The latest decisions, oldest first."""
        self._cursor = 0
        self._checked: Coalesced | None = None

    def _coalesced(self) -> Coalesced:
        """The mind, once checked to form coalitions (the check costs tens of microseconds)."""
        mind: object = self.mind
        if self._checked is None or mind is not self._checked:
            if not isinstance(mind, Coalesced):
                raise StateError(
                    f"codelet {self.name!r} must be inserted in a mind (one that forms "
                    "coalitions) to broadcast"
                )
            self._checked = mind
        return self._checked

    def proc(self) -> None:
        """Pick a coalition and broadcast its outputs."""
        mind = self._coalesced()
        candidates = [
            co
            for co in mind.coalitions()
            if co.outputs and not any(isinstance(c, GlobalWorkspace) for c in co.codelets)
        ]
        if candidates:
            if self.policy is Policy.ITERATE:
                index = self._cursor % len(candidates)
                self._cursor = index + 1
            else:
                index = choose([co.activation for co in candidates], self.policy, self.rng)
            winner = candidates[index]
            contents = winner.outputs
            names, activation = winner.names, winner.activation
        else:
            contents, names, activation = (), (), 0.0
        for c in mind.codelets:
            c.receive_broadcast(contents)
        running = mind.is_running
        self.spotlight = Spotlight(
            step=None if running else mind.step_count,
            time=time.time() if running else None,
            coalition=names,
            activation=activation,
            contents=tuple(m.name for m in contents),
        )
        self.history.append(self.spotlight)
        mind.events.publish(
            WorkspaceBroadcast, self.spotlight.step, workspace=self.name, spotlight=self.spotlight
        )
        if len(self.history) > self._history_size:
            del self.history[: len(self.history) - self._history_size]
