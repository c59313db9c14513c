"""Looking into a mind, saving it and taking it back: failures, snapshots, states."""

from __future__ import annotations

import json
import threading
from typing import TYPE_CHECKING, Any, cast

from triune.core._failure import CodeletFailure, FailureLog, Phase
from triune.core._mind_state import restore_mind, save_mind
from triune.core._real_time import RealTimeScheduler
from triune.core._snapshot import snapshot_mind
from triune.core._stepped import SteppedScheduler
from triune.errors import StateError

if TYPE_CHECKING:
    from triune.core._mind import Mind
    from triune.core._turn import Turns


class Inspection:
    """The part of :class:`~triune.core.Mind` that shows, saves and restores it."""

    _failures: FailureLog
    _stepper: SteppedScheduler
    _real_time: RealTimeScheduler
    _lock: threading.RLock

    # -- failures -------------------------------------------------------------------------------

    @property
    def errors(self) -> tuple[CodeletFailure, ...]:
        """The recorded failures, oldest first (at most ``error_log`` of them)."""
        return self._failures.entries

    @property
    def failure_count(self) -> int:
        """How many failures were recorded in all (including those the log dropped)."""
        return self._failures.count

    def record_failure(
        self, codelet: Turns, phase: Phase, exc: BaseException, step: int | None
    ) -> CodeletFailure:
        """Record what ``codelet`` raised (a scheduler calls this), on the log and the codelet.

        Args:
            codelet: The codelet that raised.
            phase: Where: ``"calculate_activation"`` or ``"proc"``.
            exc: What it raised.
            step: The cycle, in stepped mode; ``None`` in real time.

        Returns:
            The failure recorded.
        """
        return self._failures.record(codelet, phase, exc, step)

    def clear_errors(self) -> None:
        """Empty the failure log (codelets keep their counts and last error)."""
        self._failures.clear()

    # -- inspection -----------------------------------------------------------------------------

    def snapshot(self) -> dict[str, Any]:
        """Return the mind's state as JSON-compatible data; reading it changes nothing.

        Memory infos that are not JSON data are given as their ``repr``. A
        container shows its members, not a pick (a pick may draw at random).
        """
        with self._lock:
            return snapshot_mind(cast("Mind", self))

    def snapshot_json(self, indent: int | None = None) -> str:
        """:meth:`snapshot` as a JSON string (keys in a fixed order)."""
        return json.dumps(self.snapshot(), indent=indent)

    def state(self) -> dict[str, Any]:
        """Return everything a stepped mind needs to go on exactly, as JSON data.

        That is every memory (info, evaluation, version and timestamp; a container's members,
        policy and generator), the step, every codelet's generator, activation, threshold and
        counts, and what each codelet keeps of its own (:meth:`Codelet.state`). Infos may be
        JSON data, tuples, or objects of a type registered with
        :func:`~triune.core.state_type`; anything else is refused.

        Raises:
            StateError: the mind is running in real time.
            ValidationError: a value cannot be saved; the message names the memory or
                codelet and the value's type.
        """
        if self._real_time.running:
            raise StateError("stop the mind before saving its state")
        with self._lock:
            return save_mind(cast("Mind", self))

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a :meth:`state` of a mind wired the same way; it goes on exactly from there.

        Raises:
            StateError: the mind is running in real time.
            ValidationError: the state is of another format or version, or does not fit this
                mind (a memory or codelet it names is missing, or a value is malformed); the
                message names the field. Nothing is changed then.
        """
        if self._real_time.running:
            raise StateError("stop the mind before restoring a state")
        with self._lock:
            restore_mind(cast("Mind", self), state, self._stepper)
