"""A codelet's turn: activation, threshold, then proc; what schedulers call to run a codelet."""

from __future__ import annotations

import time
from collections.abc import Sequence
from operator import attrgetter
from typing import TYPE_CHECKING

from triune._checks import unit_interval
from triune.core._events import CodeletFailed, CodeletRan, CodeletSkipped
from triune.core._failure import CodeletFailure, Phase

if TYPE_CHECKING:
    from triune.core._binding import Binding
    from triune.core._mind import Mind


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


_ACTIVATION = attrgetter("_activation")
_THRESHOLD = attrgetter("_threshold")


class Turns:
    """The part of :class:`~triune.core.Codelet` that takes turns; a scheduler calls it."""

    _mind_binding: Binding | None
    _mind: Mind | None
    _name: str
    _on_change: bool
    _calc: bool
    _activation: float
    _threshold: float
    proc_count: int
    error_count: int
    last_error: CodeletFailure | None

    if TYPE_CHECKING:  # the codelet's own, documented there

        @property
        def name(self) -> str: ...

        def calculate_activation(self) -> float: ...

        def proc(self) -> None: ...

    def take_turn(self, mind: Mind, step: int | None) -> Outcome:
        """Run one turn in ``mind``: activation, threshold, then :meth:`proc` (schedulers call it).

        An on-change codelet whose inputs were not written since its last turn is skipped.
        What it raises is recorded in the mind; ``SystemExit`` and ``KeyboardInterrupt`` are
        recorded too, and then go on up in stepped mode (``step`` given).

        Returns:
            ``None`` when :meth:`proc` ran and returned; the reason it was skipped
            (:data:`NO_NEW_INPUT`, :data:`BELOW_THRESHOLD`, :data:`NOT_HERE` when it is no
            longer in ``mind``); or the failure recorded.
        """
        if self._mind is not mind:  # removed earlier in this cycle
            return NOT_HERE
        if self._on_change:
            changed = self._mind_bound().changed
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
            return mind.record_failure(self, phase, exc, step)
        except (SystemExit, KeyboardInterrupt) as exc:
            failure = mind.record_failure(self, phase, exc, step)
            if step is not None:
                raise
            return failure
        return None

    def take_observed_turn(self, mind: Mind, step: int | None) -> Outcome:
        """:meth:`take_turn`, publishing on the mind's events how it went.

        Kept apart so that a mind nobody observes pays nothing for events. Memory writes
        during the turn are published with this codelet as their writer.
        """
        writer = self._mind_bound().writer if self._mind is mind else None
        publish = mind.events.publish
        if writer is not None:
            writer.codelet = self._name
        start = time.perf_counter()
        try:
            outcome = self.take_turn(mind, step)
        except (SystemExit, KeyboardInterrupt):
            publish(CodeletFailed, step, codelet=self._name, failure=self.last_error)
            raise
        finally:
            if writer is not None:
                writer.codelet = None
        if outcome is None:
            publish(CodeletRan, step, codelet=self._name, seconds=time.perf_counter() - start)
        elif isinstance(outcome, CodeletFailure):
            publish(CodeletFailed, step, codelet=self._name, failure=outcome)
        elif outcome is not NOT_HERE:
            publish(CodeletSkipped, step, codelet=self._name, reason=outcome)
        return outcome

    @staticmethod
    def levels_of(codelets: Sequence[Turns]) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """The activations and the thresholds of ``codelets``, in their order (read at once)."""
        return tuple(map(_ACTIVATION, codelets)), tuple(map(_THRESHOLD, codelets))

    def _mind_bound(self) -> Binding:
        binding = self._mind_binding
        assert binding is not None  # a codelet in a mind is bound to it
        return binding
