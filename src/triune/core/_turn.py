"""A codelet's turn: activation, threshold, then proc; what schedulers call to run codelets."""

from __future__ import annotations

import threading
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence, Sized
from operator import attrgetter
from typing import Protocol, SupportsFloat

from triune._checks import unit_interval
from triune.core._failure import CodeletFailure, Phase
from triune.core._native import mypyc_attr


def check_unit_interval(value: object, codelet: str, field: str) -> float:
    """Return ``value`` as a float in [0, 1], else raise naming the codelet, field and value."""
    if type(value) is float and 0.0 <= value <= 1.0:  # every turn: no message built for it
        return value
    return unit_interval(value, f"codelet {codelet!r}", field)


NO_NEW_INPUT = "no new input"
"""Why an on-change codelet was skipped: no input was written since its last turn."""
BELOW_THRESHOLD = "below threshold"
"""Why a codelet was skipped: its activation was below its threshold."""
NOT_HERE = "not in this mind"
"""Why a codelet had no turn: it was removed earlier in the cycle."""

Outcome = str | CodeletFailure | None
"""How a turn went: ``None`` (proc ran), a reason it was skipped, or the failure recorded."""


class TurnHost(Protocol):
    """What a turn needs of the mind it is taken in: somewhere to record a failure."""

    def record_failure(
        self, codelet: TurnTaker, phase: Phase, exc: BaseException, step: int | None
    ) -> CodeletFailure:
        """Record what ``codelet`` raised and return the record."""
        ...


_ACTIVATION = attrgetter("_activation")
_THRESHOLD = attrgetter("_threshold")


@mypyc_attr(allow_interpreted_subclasses=True)
class TurnTaker(ABC):
    """Something that takes turns in a mind: a name, an activation, a threshold and counts.

    :class:`~triune.core.Codelet` is one; a scheduler calls :meth:`take_turn` (or
    :meth:`take_turns` for many, in order) and nothing else.

    Args:
        name: Its name, unique within a mind.
        activation: Its activation level, in [0, 1].
        threshold: :meth:`proc` runs only when the activation is at or above it; in [0, 1].
        on_change: Whether it runs only when one of its inputs was written since its last turn.
        computes_activation: Whether :meth:`calculate_activation` is to be called each turn
            (else the activation stays what it was set to).
    """

    def __init__(
        self,
        name: str,
        *,
        activation: SupportsFloat,
        threshold: SupportsFloat,
        on_change: bool,
        computes_activation: bool,
    ) -> None:
        self._name = name
        self._activation = check_unit_interval(activation, name, "activation")
        self._threshold = check_unit_interval(threshold, name, "threshold")
        self._on_change = bool(on_change)
        self._calc = computes_activation
        self._plain_host: TurnHost | None = None
        """The host, when the turn is the commonest one (activation kept, not on change)."""
        self._turn_host: TurnHost | None = None
        self._inputs_written: threading.Event | None = None
        self.proc_count = 0
        """How many times :meth:`proc` was called (failed calls included)."""
        self.error_count = 0
        """How many times the codelet raised."""
        self.last_error: CodeletFailure | None = None
        """The latest failure, or ``None`` if it never raised."""

    @abstractmethod
    def proc(self) -> None:
        """The turn's work, when the activation reaches the threshold."""

    @abstractmethod
    def calculate_activation(self) -> float:
        """The turn's activation (called only when ``computes_activation`` was given)."""

    @property
    def name(self) -> str:
        """The codelet's name, unique within its mind."""
        return self._name

    @property
    def activation(self) -> float:
        """The activation level, in [0, 1]."""
        return self._activation

    @activation.setter
    def activation(self, value: SupportsFloat) -> None:
        self._activation = check_unit_interval(value, self._name, "activation")

    @property
    def threshold(self) -> float:
        """:meth:`proc` runs only when activation >= threshold; in [0, 1]."""
        return self._threshold

    @threshold.setter
    def threshold(self, value: SupportsFloat) -> None:
        self._threshold = check_unit_interval(value, self._name, "threshold")

    @property
    def on_change(self) -> bool:
        """Whether the codelet runs only when an input changed since its last run."""
        return self._on_change

    def note_failure(self, failure: CodeletFailure) -> None:
        """Count a failure of this codelet and keep it as :attr:`last_error` (the mind calls it)."""
        self.error_count += 1
        self.last_error = failure

    def take_turn(self, host: TurnHost, step: int | None) -> Outcome:
        """Run one turn in ``host``: activation, threshold, then :meth:`proc` (schedulers call it).

        An on-change codelet whose inputs were not written since its last turn is skipped.
        What it raises is recorded in the mind; ``SystemExit`` and ``KeyboardInterrupt`` are
        recorded too, and then go on up in stepped mode (``step`` given).

        Returns:
            ``None`` when :meth:`proc` ran and returned; the reason it was skipped
            (:data:`NO_NEW_INPUT`, :data:`BELOW_THRESHOLD`, :data:`NOT_HERE` when it is no
            longer in ``host``); or the failure recorded.
        """
        if self._turn_host is not host:  # removed earlier in this cycle
            return NOT_HERE
        changed = self._inputs_written
        if self._on_change and changed is not None:
            if not changed.is_set():
                return NO_NEW_INPUT
            changed.clear()
        phase: Phase = "calculate_activation"
        try:
            if self._calc:
                self._activation = check_unit_interval(
                    self.calculate_activation(), self._name, "activation"
                )
            if self._activation < self._threshold:
                return BELOW_THRESHOLD
            phase = "proc"
            self.proc_count += 1
            self.proc()
        except Exception as exc:
            return host.record_failure(self, phase, exc, step)
        except (SystemExit, KeyboardInterrupt) as exc:
            failure = host.record_failure(self, phase, exc, step)
            if step is not None:
                raise
            return failure
        return None

    @staticmethod
    def take_turns(takers: Sequence[TurnTaker], host: TurnHost, step: int) -> None:
        """Give each of ``takers`` its turn in order, as :meth:`take_turn` would, in a cycle.

        The cycle nobody observes: no outcome is kept. The commonest turn (activation not
        computed, not on change) is taken here, without a call to :meth:`take_turn`.
        """
        for taker in takers:
            if taker._plain_host is not host:
                taker.take_turn(host, step)
            elif taker._activation >= taker._threshold:
                taker.proc_count += 1
                try:
                    taker.proc()
                except Exception as exc:
                    host.record_failure(taker, "proc", exc, step)
                except (SystemExit, KeyboardInterrupt) as exc:
                    host.record_failure(taker, "proc", exc, step)
                    raise

    @staticmethod
    def take_timed_turns(
        takers: Sequence[TurnTaker],
        host: TurnHost,
        step: int,
        written: Sized,
        clock: Callable[[], float],
    ) -> tuple[list[Outcome], list[float], list[int]]:
        """Each of ``takers``' turn, as :meth:`take_turns`, noting what a digest of them needs.

        Each turn's outcome, the ``clock`` when it ended and how many writes ``written`` holds
        then; the commonest turn is taken here, without a call to :meth:`take_turn`.
        """
        outcomes: list[Outcome] = []
        ends: list[float] = []
        counts: list[int] = []
        add_outcome, add_end, add_count = outcomes.append, ends.append, counts.append
        for taker in takers:
            if taker._plain_host is not host or taker._activation < taker._threshold:
                add_outcome(taker.take_turn(host, step))
            else:
                taker.proc_count += 1
                outcome: Outcome = None
                try:
                    taker.proc()
                except Exception as exc:
                    outcome = host.record_failure(taker, "proc", exc, step)
                except (SystemExit, KeyboardInterrupt) as exc:
                    host.record_failure(taker, "proc", exc, step)
                    raise
                add_outcome(outcome)
            add_end(clock())
            add_count(len(written))
        return outcomes, ends, counts

    def _enter(self, host: TurnHost | None, changed: threading.Event | None) -> None:
        """Take turns in ``host`` from now on (``None``: in no mind), waking on ``changed``."""
        self._turn_host = host
        self._plain_host = None if self._calc or self._on_change else host
        self._inputs_written = changed

    @staticmethod
    def levels_of(takers: Sequence[TurnTaker]) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The activations and the thresholds of ``takers``, in their order (read at once)."""
        return tuple(map(_ACTIVATION, takers)), tuple(map(_THRESHOLD, takers))
