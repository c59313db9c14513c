"""A codelet's turn: activation, threshold, then proc; what schedulers call to run a codelet."""

from __future__ import annotations

import time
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

    def take_turn(self, mind: Mind, step: int | None) -> None:
        """Run one turn in ``mind``: activation, threshold, then :meth:`proc` (schedulers call it).

        An on-change codelet whose inputs were not written since its last turn is skipped.
        What it raises is recorded in the mind; ``SystemExit`` and ``KeyboardInterrupt`` are
        recorded too, and then go on up in stepped mode (``step`` given).
        """
        if self._mind is not mind:  # removed earlier in this cycle
            return
        if self._on_change:
            changed = self._mind_bound().changed
            if not changed.is_set():
                return
            changed.clear()
        phase: Phase = "calculate_activation"
        try:
            if self._calc:
                self._activation = check_unit_interval(
                    self.calculate_activation(), self._name, "activation"
                )
            if self._activation < self._threshold:
                return
            phase = "proc"
            self.proc_count += 1
            self.proc()
        except Exception as exc:
            mind.record_failure(self, phase, exc, step)
        except (SystemExit, KeyboardInterrupt) as exc:
            mind.record_failure(self, phase, exc, step)
            if step is not None:
                raise

    def take_observed_turn(self, mind: Mind, step: int | None) -> None:
        """:meth:`take_turn`, publishing on the mind's events what happens in it.

        Kept apart so that a mind nobody observes pays nothing for events.
        """
        if self._mind is not mind:
            return
        binding = self._mind_bound()
        publish = binding.events.publish
        if self._on_change:
            changed = binding.changed
            if not changed.is_set():
                publish(CodeletSkipped, step, codelet=self._name, reason="no new input")
                return
            changed.clear()
        phase: Phase = "calculate_activation"
        try:
            if self._calc:
                self._activation = check_unit_interval(
                    self.calculate_activation(), self._name, "activation"
                )
            if self._activation < self._threshold:
                publish(CodeletSkipped, step, codelet=self._name, reason="below threshold")
                return
            phase = "proc"
            self.proc_count += 1
            binding.writer.codelet = self._name
            start = time.perf_counter()
            try:
                self.proc()
            finally:
                binding.writer.codelet = None
            publish(CodeletRan, step, codelet=self._name, seconds=time.perf_counter() - start)
        except Exception as exc:
            failure = mind.record_failure(self, phase, exc, step)
            publish(CodeletFailed, step, codelet=self._name, failure=failure)
        except (SystemExit, KeyboardInterrupt) as exc:
            failure = mind.record_failure(self, phase, exc, step)
            publish(CodeletFailed, step, codelet=self._name, failure=failure)
            if step is not None:
                raise

    def _mind_bound(self) -> Binding:
        binding = self._mind_binding
        assert binding is not None  # a codelet in a mind is bound to it
        return binding
