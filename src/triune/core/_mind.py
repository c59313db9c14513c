"""Mind: raw memory, coderack and groups, run in stepped or real-time mode."""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any, TypeVar

from triune._seeding import derive_rng
from triune.core._binding import Binding
from triune.core._coalition import Coalition
from triune.core._codelet import Codelet, MemorySpec
from triune.core._events import CoalitionsFormed
from triune.core._groups import GroupContents, Groups
from triune.core._memory import check_name
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import MemoryObject
from triune.core._mind_state import restore_mind, save_mind
from triune.core._policy import Policy
from triune.core._runtime import MindRuntime
from triune.core._snapshot import snapshot_mind
from triune.core._store import MemoryStore
from triune.core._wiring import resolve, unwire, wire
from triune.errors import StateError, WiringError

C = TypeVar("C", bound=Codelet)


class Mind(MindRuntime):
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
        super().__init__(seed, store=store, error_log=error_log)
        self._groups = Groups()

    # -- looking in and saving ----------------------------------------------------------------

    def snapshot(self) -> dict[str, Any]:
        """Return the mind's state as JSON-compatible data; reading it changes nothing.

        Memory infos that are not JSON data are given as their ``repr``. A
        container shows its members, not a pick (a pick may draw at random).
        """
        with self._lock:
            return snapshot_mind(self)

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
            return save_mind(self)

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
            restore_mind(self, state, self._stepper)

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
            memory = self._store.create_object(name, info, evaluation, self._clock)
            self._groups.add_memory(memory, group)
        self._observation.watch(memory)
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
            memory = self._store.create_container(name, parsed, rng, self._clock)
            self._groups.add_memory(memory, group)
        self._observation.watch(memory)
        return memory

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

    def memory_group(self, name: str) -> str | None:
        """The group of the memory called ``name``, or ``None`` if it has none."""
        return self._groups.of_memory(name)
