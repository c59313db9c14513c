"""Why a behavior was or was not selected at a step, for a network file the inspector runs.

The network runs in the mind; its explanation comes from the engine running a copy of the
same file, which gives the same numbers (the mind's run is the engine's, step for step), so
that the page shows exactly what ``triune bn explain`` prints. The copy keeps pace with what
it explains: beside a live mind it takes one step each time the mind does, and for a
recording it runs ahead in a thread of its own up to the recording's last step. An answer
is then a look-up: asking for a step the copy has not reached, or no longer keeps, is
refused at once (:class:`NotExplainedError`), never worked out by running the file again.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from triune.bn import NETWORK_FILE, Recorder, Scenario, Simulation, parse_network
from triune.core import Event, Mind, StepEnded
from triune.errors import FileFormatError, ValidationError
from triune.trace import TraceReader

KEEP = 10_000
"""How many recent steps an explainer keeps."""


class NotExplainedError(ValidationError):
    """A step the explainer has not reached yet, or will never explain; ``gone`` says which."""

    def __init__(self, message: str, *, gone: bool) -> None:
        super().__init__(message)
        self.gone = gone
        """Whether the step will never be explained (``True``) or is only not reached yet."""


Stepped = Scenario | Simulation
"""What an explainer steps: a network file's scenario, or its simulation (``--simulate``)."""


def recorded_network(reader: TraceReader) -> Callable[[], Stepped] | None:
    """What makes a fresh copy of the network a recording kept (``None``: it kept none).

    A run that closed its loop (``--simulate``) is copied as that simulation, with its seed.

    Raises:
        FileFormatError: the kept network is not a valid network file; nothing is made.
    """
    kept = reader.snapshots(NETWORK_FILE)
    if not kept:
        return None
    data = kept[-1][1]
    if not isinstance(data, dict) or not isinstance(data.get("source"), str):
        raise FileFormatError(f"{reader.path}: the network kept in the recording is malformed")
    source = f"{reader.path}: the recorded network {data['source']}"
    parse_network(data.get("network"), source)  # refused now, not at the first question
    seed = data.get("simulate")
    if seed is not None and not (
        isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0
    ):
        raise FileFormatError(f"{source}: simulate must be a seed (a whole number >= 0) or null")
    if seed is None:
        return lambda: parse_network(data["network"], source)
    return lambda: Simulation(parse_network(data["network"], source), seed)


class Explainer:
    """A copy of a network file's scenario, run on the engine, and the steps it kept.

    Steps are the engine's, from 0 (a mind's step t is the engine's step t − 1).

    Args:
        scenario: Makes a fresh scenario from the file (the same one the mind runs), or its
            :class:`~triune.bn.Simulation` when the mind's loop is closed by the file's world.
        keep: How many recent steps to keep.
    """

    def __init__(self, scenario: Callable[[], Stepped], keep: int = KEEP) -> None:
        self._lock = threading.Lock()
        self._stepped = scenario()
        made = self._stepped
        self._scenario = made if isinstance(made, Scenario) else made.scenario
        self._recorder = Recorder(self._scenario.network, follow=True, keep=keep)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._unfollow: Callable[[], None] | None = None

    @property
    def done(self) -> int:
        """How many steps the copy has run."""
        with self._lock:
            return self._scenario.network.step_count

    def kept(self) -> tuple[int, int] | None:
        """The first and last steps that can be explained now (``None``: none yet)."""
        with self._lock:
            return self._kept()

    def _kept(self) -> tuple[int, int] | None:
        done = self._scenario.network.step_count
        if not done:
            return None
        return done - len(self._recorder.results), done - 1

    def advance(self, steps: int = 1) -> None:
        """Run the copy ``steps`` steps further."""
        for _ in range(steps):
            with self._lock:
                self._stepped.step()

    def follow(self, mind: Mind) -> None:
        """Keep pace with ``mind``: one step each time it ends one (caught up with it first)."""
        self.advance(max(0, mind.step_count - self.done))

        def stepped(_event: Event) -> None:
            self.advance()

        self._unfollow = mind.events.subscribe(stepped, [StepEnded])

    def run_ahead(self, steps: int) -> None:
        """Run the copy to ``steps`` steps in a thread of its own (stopped by :meth:`close`)."""

        def run() -> None:
            while not self._stop.is_set() and self.done < steps:
                self.advance()

        self._thread = threading.Thread(target=run, name="triune:explainer", daemon=True)
        self._thread.start()

    def close(self) -> None:
        """Stop following the mind or running ahead."""
        if self._unfollow is not None:
            self._unfollow()
            self._unfollow = None
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self._recorder.close()

    def explain(self, behavior: str, step: int) -> dict[str, Any]:
        """Behavior ``behavior`` at engine step ``step`` (from 0), as ``bn explain --json``.

        Raises:
            ValidationError: no such behavior.
            NotExplainedError: the step is not reached yet or no longer kept.
        """
        with self._lock:
            names = self._scenario.network.names
            if behavior not in names:
                known = ", ".join(names[:50]) + (", ..." if len(names) > 50 else "")
                raise ValidationError(f"there is no behavior {behavior!r}; behaviors: {known}")
            kept = self._kept()
            if kept is None or step > kept[1]:
                reached = "no step yet" if kept is None else f"step {kept[1]}"
                raise NotExplainedError(
                    f"step {step} is not reached yet (the explainer is at {reached})",
                    gone=False,
                )
            if step < kept[0]:
                raise NotExplainedError(
                    f"step {step} is no longer kept (the explainer keeps steps {kept[0]} to "
                    f"{kept[1]})",
                    gone=True,
                )
            return self._recorder.explain(step, behavior).to_json()
