"""Mind: raw memory, coderack and groups, run in stepped or real-time mode."""

from __future__ import annotations

import threading
from collections.abc import Sequence
from typing import Any, TypeVar

from triune._checks import whole
from triune._seeding import derive_rng
from triune.core._binding import Binding
from triune.core._coalition import Coalition
from triune.core._codelet import Codelet, MemorySpec
from triune.core._coderack import Coderack
from triune.core._event_bus import EventBus
from triune.core._events import (
    CoalitionsFormed,
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    MemoryWritten,
    TurnsTaken,
)
from triune.core._failure import FailureLog
from triune.core._groups import GroupContents, Groups
from triune.core._memory import Memory, Observer, check_name
from triune.core._memory_container import MemoryContainer, written_value
from triune.core._memory_object import MemoryObject
from triune.core._mind_inspection import Inspection
from triune.core._mind_modes import RunsInModes
from triune.core._policy import Policy
from triune.core._real_time import RealTimeScheduler
from triune.core._stepped import SteppedScheduler
from triune.core._store import InProcessStore, MemoryStore
from triune.core._wiring import resolve, unwire, wire
from triune.errors import StateError, WiringError

C = TypeVar("C", bound=Codelet)


class Mind(RunsInModes, Inspection):
    """A cognitive agent's mind: its raw memory, its coderack and its groups.

    The mind is a description: memories, codelets, groups. Two schedulers run it:

    - **stepped** (the default, a :class:`~triune.core.SteppedScheduler`): :meth:`step`
      runs one cognitive cycle, in which
      each codelet of the coderack gets one turn, **in insertion order**. In its
      turn a codelet is skipped if it runs on change and no input changed; else
      its :meth:`~Codelet.calculate_activation` is called, and its
      :meth:`~Codelet.proc` runs if its activation is at or above its
      threshold. Codelets see the writes of the codelets before them in the same
      cycle. Codelets inserted or removed during a cycle take part from the next
      one. Timestamps are cycle numbers. With the same seed, two runs are
      identical cycle for cycle.
    - **real time** (a :class:`~triune.core.RealTimeScheduler`): :meth:`start` gives every
      codelet a thread that runs it at its own period, until :meth:`stop` (or leave
      ``with mind.running():``).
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
        self._rack = Coderack()
        self._groups = Groups()
        self._real_time = RealTimeScheduler(self)
        self._turn_writes: list[Memory] = []
        self._stepper = SteppedScheduler(self, self._rack, self._real_time, self._turn_writes)
        self._writer = threading.local()
        self.events = EventBus(on_change=self._observe)
        """What happens in the mind, as events: ``mind.events.subscribe(callback)``."""
        self.observed_turns = False
        """Whether some subscriber wants turn or write events: the schedulers then run the
        observed turns (nothing else costs anything until someone wants it)."""
        self.summarized_turns = False
        """Whether some subscriber wants :class:`~triune.core.TurnsTaken`: the stepped
        scheduler then times each turn and notes the memories it writes."""
        self._memory_observers: tuple[Observer, ...] = ()
        self._failures = FailureLog(error_log)
        self._lock = threading.RLock()

    # -- identity and time ------------------------------------------------------------------

    @property
    def seed(self) -> int | None:
        """The seed every generator of the mind derives from."""
        return self._seed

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
            self._groups.check(group, f"memory object {name!r}")
            memory = self._store.create_object(name, info, evaluation, self.now)
            self._groups.add_memory(memory, group)
        for observer in self._memory_observers:
            memory.add_observer(observer)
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
            self._groups.check(group, f"memory container {name!r}")
            rng = derive_rng(self._seed, "container", name)
            memory = self._store.create_container(name, parsed, rng, self.now)
            self._groups.add_memory(memory, group)
        for observer in self._memory_observers:
            memory.add_observer(observer)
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
                c.name
                for c in self._rack.order
                if any(m is memory for m in (*c.inputs, *c.outputs))
            ]
            if users:
                raise WiringError(
                    f"memory {name!r} is still used by codelets: {', '.join(users)}; "
                    "remove or rewire them first"
                )
            self._store.remove(name)
            self._groups.remove_memory(memory)

    # -- codelets -------------------------------------------------------------------------------

    @property
    def coderack(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._rack.order

    @property
    def codelets(self) -> tuple[Codelet, ...]:
        """Every codelet, in the order stepped mode runs them (insertion order)."""
        return self._rack.order

    def codelet(self, name: str) -> Codelet:
        """Return the codelet called ``name``.

        Raises:
            WiringError: there is none; the message lists the codelets.
        """
        return self._rack.get(name)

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
            if codelet.mind is not None:
                raise StateError(f"codelet {codelet.name!r} is already inserted in a mind")
            if codelet.name in self._rack:
                raise WiringError(
                    f"the mind already has a codelet called {codelet.name!r}; "
                    "give the new one another name"
                )
            chosen = group if group is not None else codelet.group
            self._groups.check(chosen, f"codelet {codelet.name!r}")
            anchor = None
            if before is not None:
                anchor = self.codelet(before if isinstance(before, str) else before.name)
            specs = (tuple(codelet.input_specs), tuple(codelet.output_specs))
            binding = Binding(
                self,
                specs=specs,
                memories=(
                    resolve(self._store, codelet, specs[0], "input"),
                    resolve(self._store, codelet, specs[1], "output"),
                ),
                rng=derive_rng(self._seed, "codelet", codelet.name),
                events=self.events,
                writer=self._writer,
            )
            codelet.group = chosen
            wire(codelet, binding)
            self._rack.add(codelet, before=anchor)
            self._groups.add_codelet(codelet)
            if self._real_time.running:
                self._real_time.add(codelet)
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
        self._real_time.remove(target)
        with self._lock:
            unwire(target)
            self._rack.remove(target)
            self._groups.remove_codelet(target)
            target.detach()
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
            binding = target.binding
            assert binding is not None  # it is in this mind
            new_inputs = (
                binding.inputs if inputs is None else resolve(self._store, target, inputs, "input")
            )
            new_outputs = (
                binding.outputs
                if outputs is None
                else resolve(self._store, target, outputs, "output")
            )
            unwire(target)
            if inputs is not None:
                binding.input_specs = tuple(inputs)
            if outputs is not None:
                binding.output_specs = tuple(outputs)
            binding.inputs, binding.outputs = new_inputs, new_outputs
            wire(target, binding)
            self._rack.rewired()

    def coalitions(self) -> tuple[Coalition, ...]:
        """The coalitions: connected components of the codelet–memory graph.

        Computed on demand, and again only after the wiring changes.
        """
        with self._lock:
            result, fresh = self._rack.coalitions()
        if fresh:
            self.events.publish(CoalitionsFormed, self._event_step(), coalitions=result)
        return result

    # -- groups ---------------------------------------------------------------------------------

    def create_group(self, name: str) -> None:
        """Create a user-defined group.

        Raises:
            WiringError: the group exists.
        """
        with self._lock:
            self._groups.create(name)

    @property
    def group_names(self) -> tuple[str, ...]:
        """The standard groups, then the user's, in creation order."""
        return self._groups.names

    def group(self, name: str) -> GroupContents:
        """Return the codelets and memories of group ``name``.

        Raises:
            ValidationError: no such group; the message lists the groups.
        """
        return self._groups.contents(name)

    def __repr__(self) -> str:
        return (
            f"<Mind seed={self._seed} {self.mode} step={self.step_count} "
            f"codelets={len(self._rack.order)} memories={len(self._store.names())}>"
        )

    # -- internals ------------------------------------------------------------------------------

    def _observe(self) -> None:
        events = self.events
        writes = events.wants(MemoryWritten)
        self.observed_turns = writes or events.wants(CodeletRan, CodeletSkipped, CodeletFailed)
        self.summarized_turns = events.wants(TurnsTaken)
        noting = self.summarized_turns and not self._real_time.running  # stepped cycles only
        observers = ((self._written,) if writes else ()) + (
            (self._turn_writes.append,) if noting else ()
        )
        if not noting:
            self._turn_writes.clear()
        if observers == self._memory_observers:
            return
        for memory in self.memories:
            for observer in self._memory_observers:
                memory.remove_observer(observer)
            for observer in observers:
                memory.add_observer(observer)
        self._memory_observers = observers

    def _written(self, memory: Memory) -> None:
        info, version = written_value(memory)
        self.events.publish(
            MemoryWritten,
            None if self._real_time.running else self._stepper.step_count,
            memory=memory.name,
            version=version,
            writer=getattr(self._writer, "codelet", None),
            value=info,
        )

    def _event_step(self) -> int | None:
        return None if self._real_time.running else self._stepper.step_count

    def memory_group(self, name: str) -> str | None:
        """The group of the memory called ``name``, or ``None`` if it has none."""
        return self._groups.of_memory(name)
