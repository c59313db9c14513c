"""A codelet's turn with its events: what the schedulers run while someone observes the mind."""

from __future__ import annotations

import time

from triune.core._codelet import Codelet
from triune.core._events import CodeletFailed, CodeletRan, CodeletSkipped
from triune.core._failure import CodeletFailure
from triune.core._host import MindHost
from triune.core._turn import NOT_HERE, Outcome


def take_observed_turn(codelet: Codelet, mind: MindHost, step: int | None) -> Outcome:
    """:meth:`~triune.core.Codelet.take_turn`, publishing on the mind's events how it went.

    Kept apart so that a mind nobody observes pays nothing for events. Memory writes
    during the turn are published with this codelet as their writer.
    """
    binding = codelet.binding
    writer = binding.writer if binding is not None and binding.mind is mind else None
    publish = mind.events.publish
    name = codelet.name
    if writer is not None:
        writer.codelet = name
    start = time.perf_counter()
    try:
        outcome = codelet.take_turn(mind, step)
    except (SystemExit, KeyboardInterrupt):
        publish(CodeletFailed, step, codelet=name, failure=codelet.last_error)
        raise
    finally:
        if writer is not None:
            writer.codelet = None
    if outcome is None:
        publish(CodeletRan, step, codelet=name, seconds=time.perf_counter() - start)
    elif isinstance(outcome, CodeletFailure):
        publish(CodeletFailed, step, codelet=name, failure=outcome)
    elif outcome is not NOT_HERE:
        publish(CodeletSkipped, step, codelet=name, reason=outcome)
    return outcome
