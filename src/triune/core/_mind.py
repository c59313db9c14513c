"""Mind: raw memory, coderack and groups, run in stepped or real-time mode."""

from __future__ import annotations

import json
import logging
import threading
import time
import traceback
from collections import deque
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any, TypeVar

from triune._checks import whole
from triune._jsonable import to_jsonable
from triune._seeding import derive_rng
from triune.core._coalition import Coalition, find_coalitions
from triune.core._codelet import Codelet, CodeletFailure, MemorySpec, Phase, check_unit_interval
from triune.core._events import (
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    EventBus,
    MemoryWritten,
    StepBegun,
    StepEnded,
)
from triune.core._groups import Group, GroupContents
from triune.core._memory import Memory, check_name
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import MemoryObject
from triune.core._policy import Policy
from triune.core._realtime import RealTimeRunner
from triune.core._snapshot import describe_codelet, describe_memory
from triune.core._store import InProcessStore, MemoryStore
from triune.errors import StateError, StopTimeoutError, ValidationError, WiringError

log = logging.getLogger("triune.mind")

C = TypeVar("C", bound=Codelet)


class Mind:
    """A cognitive agent's mind: its raw memory, its coderack and its groups.

    The mind is a description that runs in one of two modes:

    - **stepped** (the default): :meth:`step` runs one cognitive cycle, in which
      each codelet of the coderack gets one turn, **in insertion order**. In its
      turn a codelet is skipped if it runs on change and no input changed; else
      its :meth:`~Codelet.calculate_activation` is called, and its
      :meth:`~Codelet.proc` runs if its activation is at or above its
      threshold. Codelets see the writes of the codelets before them in the same
      cycle. Codelets inserted or removed during a cycle take part from the next
      one. Timestamps are cycle numbers. With the same seed, two runs are
      identical cycle for cycle.
    - **real time**: :meth:`start` gives every codelet a thread that runs it at
      its own period, until :meth:`stop` (or leave ``with mind.running():``).
      Timestamps are seconds since the epoch.

    A codelet that raises does not stop the mind: the failure is recorded in
    :attr:`errors` and on the codelet, and logged on the ``triune`` logger.

    Args:
        seed: Seeds every generator of the mind (codelets' :attr:`~Codelet.rng`,
            containers' tie-breaking), each derived from the seed and the owner's
            name. ``None`` draws fresh entropy.
        store: Where memories live; in process by default.
        error_log: How many failures :attr:`errors` keeps (the oldest go first).

    Examples:
        >>> from triune import Mind, codelet
        >>> mind = Mind(seed=1)
        >>> x = mind.create_memory_object("x", info=1)
        >>> y = mind.create_memory_object("y")
        >>> _ = mind.insert_codelet(codelet(inputs=["x"], outputs=["y"])(lambda v: v + 1))
        >>> mind.run(steps=2)
        >>> y.info
        2
    """

    def __init__(
        self,
        seed: int | None = 0,
        *,
        store: MemoryStore | None = None,
        error_log: int = 1000,
    ) -> None:
        if seed is not None:
            seed = whole(seed, "mind", "seed (or None)")
        error_log = whole(error_log, "mind", "error_log", 1)
        self._seed = seed
        self._store = store if store is not None else InProcessStore()
        self._codelets: dict[str, Codelet] = {}
        self._order: tuple[Codelet, ...] = ()
        self._group_codelets: dict[str, list[Codelet]] = {g.value: [] for g in Group}
        self._group_memories: dict[str, list[Memory]] = {g.value: [] for g in Group}
        self._memory_group: dict[str, str | None] = {}
        self._step = 0
        self._runner: RealTimeRunner | None = None
        self.run_turn = self._execute
        """Runs one codelet's turn: the plain turn, or the one that publishes events."""
        self._writer = threading.local()
        self.events = EventBus(on_active=self._observe)
        """What happens in the mind, as events: ``mind.events.subscribe(callback)``."""
        self._lingering: list[tuple[Codelet, threading.Thread]] = []
        self._errors: deque[CodeletFailure] = deque(maxlen=error_log)
        self._failure_count = 0
        self._error_lock = threading.Lock()
        self._lock = threading.RLock()
        self._wiring_version = 0
        self._coalitions: tuple[int, tuple[Coalition, ...]] = (-1, ())

    # -- identity and time ------------------------------------------------------------------

    @property
    def seed(self) -> int | None:
        """The seed every generator of the mind derives from."""
        return self._seed

    @property
    def step_count(self) -> int:
        """How many cognitive cycles have run in stepped mode."""
        return self._step

    @property
    def is_running(self) -> bool:
        """Whether the mind is in real-time mode."""
        return self._runner is not None

    @property
    def mode(self) -> str:
        """``"stepped"`` or ``"real_time"``."""
        return "real_time" if self._runner is not None else "stepped"

    def now(self) -> float:
        """The mind's clock: the cycle number in stepped mode, epoch seconds in real time."""
        return time.time() if self._runner is not None else float(self._step)

    # -- memories -------------------------------------------------------------------------------

    @property
    def raw_memory(self) -> MemoryStore:
        """The store holding every memory of the mind."""
        return self._store

    def create_memory_object(
        self, name: str, info: Any = None, evaluation: float = 0.0, *, group: str | None = None
    ) -> MemoryObject:
        """Create a memory object in the mind's raw memory and return it.

        Raises:
            WiringError: a memory with that name exists.
            ValidationError: the name is empty, the evaluation is not a finite
                number, or the group does not exist.
        """
        check_name(name, "memory object")
        with self._lock:
            self._check_group(group, f"memory object {name!r}")
            memory = self._store.create_object(name, info, evaluation, self.now)
            self._file_memory(memory, group)
        if self.events.active:
            memory.add_observer(self._written)
        return memory

    def create_memory_container(
        self, name: str, policy: Policy | str = Policy.MAX, *, group: str | None = None
    ) -> MemoryContainer:
        """Create a memory container in the mind's raw memory and return it.

        Its generator is derived from the mind's seed and the container's name.

        Raises:
            WiringError: a memory with that name exists.
            ValidationError: bad name, policy or group.
        """
        check_name(name, "memory container")
        parsed = Policy.parse(policy, f"memory container {name!r}")
        with self._lock:
            self._check_group(group, f"memory container {name!r}")
            rng = derive_rng(self._seed, "container", name)
            memory = self._store.create_container(name, parsed, rng, self.now)
            self._file_memory(memory, group)
        return memory

    def memory(self, name: str) -> Memory:
        """Return the memory called ``name``.

        Raises:
            WiringError: there is none; the message lists the memories.
        """
        return self._store.memory(name)

    @property
    def memories(self) -> tuple[Memory, ...]:
        """Every memory, in creation order."""
        return tuple(self._store.memory(n) for n in self._store.names())

    def remove_memory(self, name: str) -> None:
        """Remove a memory that no codelet uses.

        Raises:
            WiringError: there is no such memory, or codelets still read or write it.
        """
        with self._lock:
            memory = self._store.memory(name)
            users = [
                c.name for c in self._order if any(m is memory for m in (*c.inputs, *c.outputs))
            ]
            if users:
                raise WiringError(
                    f"memory {name!r} is still used by codelets: {', '.join(users)}; "
                    "remove or rewire them first"
                )
            self._store.remove(name)
            group = self._memory_group.pop(name, None)
            if group is not None:
                self._group_memories[group].remove(memory)

    # -- codelets -------------------------------------------------------------------------------

    @property
    def coderack(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._order

    @property
    def codelets(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._order

    def codelet(self, name: str) -> Codelet:
        """Return the codelet called ``name``.

        Raises:
            WiringError: there is none; the message lists the codelets.
        """
        try:
            return self._codelets[name]
        except KeyError:
            known = ", ".join(self._codelets) or "none"
            raise WiringError(f"there is no codelet {name!r}; codelets: {known}") from None

    def insert_codelet(
        self, codelet: C, group: str | None = None, *, before: Codelet | str | None = None
    ) -> C:
        """Wire ``codelet`` to its memories and add it to the coderack; return it.

        Allowed while running: the codelet starts in its own thread at once.

        Args:
            codelet: The codelet, not inserted in any mind yet.
            group: Its group; defaults to the codelet's own ``group`` (if any).
            before: Put it before this codelet in the stepped order (default: last).

        Raises:
            WiringError: an input or output names a memory the mind does not
                have (the message names the codelet and the memory), or the name
                is taken.
            StateError: the codelet is already in a mind.
            ValidationError: the group does not exist.
        """
        with self._lock:
            if codelet._mind is not None:
                raise StateError(f"codelet {codelet.name!r} is already inserted in a mind")
            if codelet.name in self._codelets:
                raise WiringError(
                    f"the mind already has a codelet called {codelet.name!r}; "
                    "give the new one another name"
                )
            chosen = group if group is not None else codelet.group
            self._check_group(chosen, f"codelet {codelet.name!r}")
            anchor = None
            if before is not None:
                anchor = self.codelet(before if isinstance(before, str) else before.name)
            inputs = self._resolve(codelet, codelet._input_specs, "input")
            outputs = self._resolve(codelet, codelet._output_specs, "output")
            self._wire(codelet, inputs, outputs)
            codelet.group = chosen
            codelet._mind = self
            codelet._rng = derive_rng(self._seed, "codelet", codelet.name)
            if anchor is None:
                self._codelets[codelet.name] = codelet
            else:
                items = list(self._codelets.items())
                at = [name for name, _ in items].index(anchor.name)
                items.insert(at, (codelet.name, codelet))
                self._codelets = dict(items)
            self._order = tuple(self._codelets.values())
            if chosen is not None:
                self._group_codelets[chosen].append(codelet)
            self._wiring_version += 1
            runner = self._runner
        if runner is not None:
            runner.add(codelet)
        return codelet

    def remove_codelet(self, codelet: Codelet | str) -> Codelet:
        """Take a codelet out of the coderack and unwire it; return it.

        Allowed while running: its thread is stopped (a codelet may remove itself).

        Raises:
            WiringError: the mind has no such codelet.
        """
        with self._lock:
            target = self.codelet(codelet if isinstance(codelet, str) else codelet.name)
            if isinstance(codelet, Codelet) and target is not codelet:
                raise WiringError(f"codelet {codelet.name!r} is not in this mind")
            runner = self._runner
        if runner is not None:
            runner.remove(target)
        with self._lock:
            self._unwire(target)
            del self._codelets[target.name]
            self._order = tuple(self._codelets.values())
            if target.group is not None:
                self._group_codelets[target.group].remove(target)
            target._mind = None
            target._broadcast = ()
            self._wiring_version += 1
        return target

    def rewire(
        self,
        codelet: Codelet | str,
        *,
        inputs: Sequence[MemorySpec] | None = None,
        outputs: Sequence[MemorySpec] | None = None,
    ) -> None:
        """Change a codelet's inputs and/or outputs (``None`` keeps them).

        Raises:
            WiringError: no such codelet, or a name the mind does not have;
                nothing changes then.
        """
        with self._lock:
            target = self.codelet(codelet if isinstance(codelet, str) else codelet.name)
            new_inputs = (
                target._inputs if inputs is None else self._resolve(target, inputs, "input")
            )
            new_outputs = (
                target._outputs if outputs is None else self._resolve(target, outputs, "output")
            )
            self._unwire(target)
            if inputs is not None:
                target._input_specs = tuple(inputs)
            if outputs is not None:
                target._output_specs = tuple(outputs)
            self._wire(target, new_inputs, new_outputs)
            self._wiring_version += 1

    def coalitions(self) -> tuple[Coalition, ...]:
        """The coalitions: connected components of the codelet–memory graph.

        Computed on demand, and again only after the wiring changes.
        """
        version, cached = self._coalitions
        if version == self._wiring_version:
            return cached
        with self._lock:
            result = find_coalitions(self._order)
            self._coalitions = (self._wiring_version, result)
        return result

    # -- groups ---------------------------------------------------------------------------------

    def create_group(self, name: str) -> None:
        """Create a user-defined group.

        Raises:
            WiringError: the group exists.
        """
        check_name(name, "group")
        with self._lock:
            if name in self._group_codelets:
                raise WiringError(f"group {name!r} already exists")
            self._group_codelets[name] = []
            self._group_memories[name] = []

    @property
    def group_names(self) -> tuple[str, ...]:
        """The standard groups, then the user's, in creation order."""
        return tuple(self._group_codelets)

    def group(self, name: str) -> GroupContents:
        """Return the codelets and memories of group ``name``.

        Raises:
            ValidationError: no such group; the message lists the groups.
        """
        self._check_group(name, "group lookup")
        return GroupContents(
            name, tuple(self._group_codelets[name]), tuple(self._group_memories[name])
        )

    # -- failures -------------------------------------------------------------------------------

    @property
    def errors(self) -> tuple[CodeletFailure, ...]:
        """The recorded failures, oldest first (at most ``error_log`` of them)."""
        with self._error_lock:
            return tuple(self._errors)

    @property
    def failure_count(self) -> int:
        """How many failures were recorded in all (including those the log dropped)."""
        return self._failure_count

    def clear_errors(self) -> None:
        """Empty the failure log (codelets keep their counts and last error)."""
        with self._error_lock:
            self._errors.clear()

    # -- stepped mode ---------------------------------------------------------------------------

    def step(self) -> int:
        """Run one cognitive cycle and return its number (1 for the first).

        Raises:
            StateError: the mind is running in real time.
        """
        if self._runner is not None:
            raise StateError("the mind is running in real time; stop() it before stepping")
        self._step += 1
        step = self._step
        execute = self.run_turn
        events = self.events
        observed = events.active
        if observed:
            events.publish(StepBegun, step)
        for c in self._order:
            if c._mind is self:
                execute(c, step)
        if observed:
            events.publish(StepEnded, step)
        return step

    def run(self, steps: int) -> None:
        """Run ``steps`` cognitive cycles.

        Raises:
            ValidationError: ``steps`` is not a non-negative integer.
            StateError: the mind is running in real time.
        """
        steps = whole(steps, "mind.run", "steps")
        for _ in range(steps):
            self.step()

    # -- real-time mode -------------------------------------------------------------------------

    def start(self) -> None:
        """Start real-time mode: every codelet runs in its own thread at its own period.

        Raises:
            StateError: already running, or a codelet is still inside a run that outlasted
                the last :meth:`stop` (starting now would run it twice at once).
        """
        with self._lock:
            if self._runner is not None:
                raise StateError("the mind is already running in real time")
            self._lingering = [(c, t) for c, t in self._lingering if t.is_alive()]
            if self._lingering:
                names = ", ".join(c.name for c, _ in self._lingering)
                raise StateError(
                    f"cannot start: {names} still inside the run that outlasted the last stop(); "
                    "call stop() again to wait for it"
                )
            self._runner = RealTimeRunner(self)
            order = self._order
            runner = self._runner
        runner.start(order)

    def stop(self, timeout: float = 1.0) -> None:
        """Stop real-time mode and join every codelet thread, within ``timeout`` seconds.

        Stopping a mind that is not running only waits for the codelets an earlier stop gave
        up on (see :meth:`start`).

        Raises:
            StopTimeoutError: some codelets were still inside a run when the time
                was up (they stop when that run returns); the mind is stopped anyway.
        """
        runner = self._runner
        if runner is None:
            self._wait_for_lingering(timeout)
            return
        try:
            runner.stop(timeout)
        finally:
            with self._lock:
                self._lingering = list(runner.lingering)
                self._runner = None

    def _wait_for_lingering(self, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        for _, thread in self._lingering:
            thread.join(max(0.0, deadline - time.monotonic()))
        self._lingering = [(c, t) for c, t in self._lingering if t.is_alive()]
        if self._lingering:
            raise StopTimeoutError(
                f"real-time mode: after {timeout:g} s these codelets were still inside a run: "
                f"{', '.join(c.name for c, _ in self._lingering)}"
            )

    @contextmanager
    def running(self, timeout: float = 1.0) -> Iterator[Mind]:
        """Run in real time for the duration of a ``with`` block."""
        self.start()
        try:
            yield self
        finally:
            self.stop(timeout)

    # -- inspection -----------------------------------------------------------------------------

    def snapshot(self) -> dict[str, Any]:
        """Return the mind's state as JSON-compatible data; reading it changes nothing.

        Memory infos that are not JSON data are given as their ``repr``. A
        container shows its members, not a pick (a pick may draw at random).
        """
        with self._lock:
            order = self._order
            memories = self.memories
            coalitions = self.coalitions()
        return {
            "mode": self.mode,
            "seed": self._seed,
            "step": self._step,
            "memories": [describe_memory(m, self._memory_group.get(m.name)) for m in memories],
            "codelets": [describe_codelet(c) for c in order],
            "coalitions": [list(co.names) for co in coalitions],
            "groups": {
                name: {
                    "codelets": [c.name for c in self._group_codelets[name]],
                    "memories": [m.name for m in self._group_memories[name]],
                }
                for name in self._group_codelets
            },
            "failure_count": self._failure_count,
            "errors": [to_jsonable(f) for f in self.errors],
        }

    def snapshot_json(self, indent: int | None = None) -> str:
        """:meth:`snapshot` as a JSON string (keys in a fixed order)."""
        return json.dumps(self.snapshot(), indent=indent)

    def __repr__(self) -> str:
        return (
            f"<Mind seed={self._seed} {self.mode} step={self._step} "
            f"codelets={len(self._order)} memories={len(self._store.names())}>"
        )

    # -- internals ------------------------------------------------------------------------------

    def _execute(self, c: Codelet, step: int | None) -> None:
        if c._on_change:
            changed = c._changed
            if not changed.is_set():
                return
            changed.clear()
        phase: Phase = "calculate_activation"
        try:
            if c._calc:
                c._activation = check_unit_interval(c.calculate_activation(), c._name, "activation")
            if c._activation < c._threshold:
                return
            phase = "proc"
            c.proc_count += 1
            c.proc()
        except Exception as exc:
            self._record_failure(c, phase, exc, step)
        except (SystemExit, KeyboardInterrupt) as exc:
            # Recorded like any failure. In stepped mode it then goes on up to the caller of
            # step(), who asked to stop (the rest of that cycle does not run); in real time
            # no one is there to stop, and the codelet's thread goes on.
            self._record_failure(c, phase, exc, step)
            if step is not None:
                raise

    def _observe(self, active: bool) -> None:
        self.run_turn = self._execute_observed if active else self._execute
        for memory in self.memories:
            if isinstance(memory, MemoryObject):
                if active:
                    memory.add_observer(self._written)
                else:
                    memory.remove_observer(self._written)

    def _written(self, memory: Memory) -> None:
        assert isinstance(memory, MemoryObject)
        info, _, version, _ = memory.read()
        step = None if self._runner is not None else self._step
        writer = getattr(self._writer, "codelet", None)
        self.events.publish(
            MemoryWritten, step, memory=memory.name, version=version, writer=writer, value=info
        )

    def _execute_observed(self, c: Codelet, step: int | None) -> None:
        # _execute, publishing what happens: kept apart so that a mind nobody observes
        # pays nothing for events.
        publish = self.events.publish
        if c._on_change:
            changed = c._changed
            if not changed.is_set():
                publish(CodeletSkipped, step, codelet=c._name, reason="no new input")
                return
            changed.clear()
        phase: Phase = "calculate_activation"
        try:
            if c._calc:
                c._activation = check_unit_interval(c.calculate_activation(), c._name, "activation")
            if c._activation < c._threshold:
                publish(CodeletSkipped, step, codelet=c._name, reason="below threshold")
                return
            phase = "proc"
            c.proc_count += 1
            self._writer.codelet = c._name
            start = time.perf_counter()
            try:
                c.proc()
            finally:
                self._writer.codelet = None
            publish(CodeletRan, step, codelet=c._name, seconds=time.perf_counter() - start)
        except Exception as exc:
            failure = self._record_failure(c, phase, exc, step)
            publish(CodeletFailed, step, codelet=c._name, failure=failure)
        except (SystemExit, KeyboardInterrupt) as exc:
            failure = self._record_failure(c, phase, exc, step)
            publish(CodeletFailed, step, codelet=c._name, failure=failure)
            if step is not None:
                raise

    def _record_failure(
        self, c: Codelet, phase: Phase, exc: BaseException, step: int | None
    ) -> CodeletFailure:
        failure = CodeletFailure(
            codelet=c.name,
            phase=phase,
            type=type(exc).__name__,
            message=str(exc),
            traceback="".join(traceback.format_exception(exc)),
            step=step,
            time=None if step is not None else time.time(),
        )
        with self._error_lock:
            self._errors.append(failure)
            self._failure_count += 1
            c.error_count += 1
            c.last_error = failure
            first = c.error_count == 1
        if first:
            log.warning("%s", failure)
        else:
            log.debug("%s", failure)
        return failure

    def _check_group(self, group: str | None, owner: str) -> None:
        if group is not None and group not in self._group_codelets:
            known = ", ".join(self._group_codelets)
            raise ValidationError(
                f"{owner}: there is no group {group!r}; groups: {known} "
                "(create your own with Mind.create_group)"
            )

    def _file_memory(self, memory: Memory, group: str | None) -> None:
        self._memory_group[memory.name] = group
        if group is not None:
            self._group_memories[group].append(memory)

    def _resolve(
        self, codelet: Codelet, specs: Sequence[MemorySpec], kind: str
    ) -> tuple[Memory, ...]:
        resolved = []
        for spec in specs:
            name = spec if isinstance(spec, str) else spec.name
            if name not in self._store:
                known = ", ".join(self._store.names()) or "none"
                raise WiringError(
                    f"codelet {codelet.name!r} asks for {kind} {name!r}, but the mind has no "
                    f"memory called {name!r}; memories: {known}"
                )
            memory = self._store.memory(name)
            if not isinstance(spec, str) and spec is not memory:
                raise WiringError(
                    f"codelet {codelet.name!r}: {kind} {name!r} is not this mind's memory "
                    f"of that name; create memories with the mind that runs the codelet"
                )
            resolved.append(memory)
        return tuple(resolved)

    def _wire(
        self, codelet: Codelet, inputs: tuple[Memory, ...], outputs: tuple[Memory, ...]
    ) -> None:
        codelet._inputs = inputs
        codelet._outputs = outputs
        codelet._input_map = {m.name: m for m in inputs}
        codelet._output_map = {m.name: m for m in outputs}
        if codelet.on_change:
            for m in inputs:
                m.add_observer(codelet._mark_changed)
            codelet._changed.set()

    def _unwire(self, codelet: Codelet) -> None:
        if codelet.on_change:
            for m in codelet._inputs:
                m.remove_observer(codelet._mark_changed)
