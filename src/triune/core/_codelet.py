"""Codelet: a small piece of code that reads and writes memories (thesis Figure 3.5)."""

from __future__ import annotations

import math
import numbers
from abc import abstractmethod
from collections.abc import Callable, Sequence
from operator import attrgetter
from typing import Any

import numpy as np

from triune._seeding import derive_rng
from triune.core._binding import Binding
from triune.core._failure import CodeletFailure, Phase
from triune.core._host import MindHost
from triune.core._memory import Memory, MemorySpec, check_name
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import MemoryObject
from triune.core._turn import TurnTaker, check_unit_interval
from triune.errors import StateError, ValidationError, WiringError

__all__ = [
    "Codelet",
    "CodeletFailure",
    "MemorySpec",
    "Phase",
    "check_period",
    "check_unit_interval",
]


def check_period(value: object, codelet: str) -> float:
    """Return ``value`` as a finite, non-negative number of seconds."""
    if (
        isinstance(value, bool)
        or not isinstance(value, numbers.Real)
        or not math.isfinite(float(value))
        or float(value) < 0.0
    ):
        raise ValidationError(
            f"codelet {codelet!r}: period must be a finite number of seconds >= 0, got {value!r}"
        )
    return float(value)


class Codelet(TurnTaker):
    """Base class of every codelet: subclass it and implement :meth:`proc`.

    A codelet has lists of input, output and broadcast memories, an activation
    and a threshold in [0, 1]. In each cognitive cycle (stepped mode) or at each
    tick of its period (real-time mode) the mind calls
    :meth:`calculate_activation` and then :meth:`proc`, but only when the
    activation is at or above the threshold. With ``on_change=True`` it runs only
    when one of its inputs was written since it last ran (and on its first turn).

    Inputs and outputs are given by name (or as memories of the mind); they are
    resolved when the codelet is inserted into a mind, and a name the mind does
    not have fails there, naming the codelet and the memory.

    If :meth:`proc` raises, the mind records a :class:`CodeletFailure` (see
    :attr:`last_error`, :attr:`error_count` and ``Mind.errors``) and keeps
    running; the codelet stays in the coderack and is tried again next time.

    Args:
        name: Unique within a mind; defaults to the class name.
        inputs: Memories the codelet reads.
        outputs: Memories the codelet writes.
        activation: Initial activation, in [0, 1].
        threshold: :meth:`proc` runs only when activation >= threshold; in [0, 1].
        period: Seconds between runs in real-time mode (0 runs continuously).
        on_change: Run only when an input changed since the last run.
        group: The mind group it belongs to when inserted without one.

    Examples:
        >>> class Doubler(Codelet):
        ...     def proc(self) -> None:
        ...         self.write("y", 2 * self.read("x"))
        >>> doubler = Doubler(inputs=["x"], outputs=["y"])
    """

    default_group: str | None = None
    """The group a codelet of this class joins when inserted without one."""

    def __init__(
        self,
        name: str | None = None,
        *,
        inputs: Sequence[MemorySpec] = (),
        outputs: Sequence[MemorySpec] = (),
        activation: float = 0.0,
        threshold: float = 0.0,
        period: float = 0.1,
        on_change: bool = False,
        group: str | None = None,
    ) -> None:
        name = check_name(type(self).__name__ if name is None else name, "codelet")
        super().__init__(
            name,
            activation=activation,
            threshold=threshold,
            on_change=on_change,
            computes_activation=(
                type(self).calculate_activation is not Codelet.calculate_activation
            ),
        )
        self._period = check_period(period, self._name)
        self._input_specs: tuple[MemorySpec, ...] = tuple(inputs)
        self._output_specs: tuple[MemorySpec, ...] = tuple(outputs)
        self.group: str | None = group if group is not None else self.default_group
        self._mind_binding: Binding | None = None
        self._input_map: dict[str, Memory] = {}
        self._output_map: dict[str, Memory] = {}
        self._reads: dict[str, Memory] = {}
        self._writes: dict[str, Callable[[Any, float | None], None]] = {}
        self._broadcast: tuple[Memory, ...] = ()
        self._rng: np.random.Generator | None = None

    # -- what the user implements -------------------------------------------------------

    @abstractmethod
    def proc(self) -> None:
        """Do the codelet's work: read inputs, write outputs."""

    def calculate_activation(self) -> float:
        """Return the activation for this run; called before the threshold check.

        The default keeps the current activation. A value outside [0, 1] is
        recorded as a failure of this codelet and :meth:`proc` does not run.
        """
        return self._activation

    # -- parameters -------------------------------------------------------------------------

    def _set_period(self, value: float) -> None:
        self._period = check_period(value, self._name)

    # Read by a C getter: a real-time loop reads it after every turn.
    period = property(
        attrgetter("_period"),
        _set_period,
        doc="Seconds between runs in real-time mode; 0 runs continuously.",
    )
    """Seconds between runs in real-time mode; 0 runs continuously."""

    # -- memories ---------------------------------------------------------------------------

    @property
    def inputs(self) -> tuple[Memory, ...]:
        """The memories it reads (resolved when inserted into a mind)."""
        return () if self._mind_binding is None else self._mind_binding.inputs

    @property
    def outputs(self) -> tuple[Memory, ...]:
        """The memories it writes (resolved when inserted into a mind)."""
        return () if self._mind_binding is None else self._mind_binding.outputs

    @property
    def input_specs(self) -> tuple[MemorySpec, ...]:
        """The inputs as given, by name or as memories (what a mind resolves on insertion)."""
        return self._input_specs if self._mind_binding is None else self._mind_binding.input_specs

    @property
    def output_specs(self) -> tuple[MemorySpec, ...]:
        """The outputs as given, by name or as memories."""
        return self._output_specs if self._mind_binding is None else self._mind_binding.output_specs

    @property
    def broadcast(self) -> tuple[Memory, ...]:
        """The memories the global workspace broadcast last (empty until then)."""
        return self._broadcast

    def input(self, name: str) -> Memory:
        """Return the input called ``name``.

        Raises:
            WiringError: the codelet has no such input; the message lists its inputs.
        """
        try:
            return self._input_map[name]
        except KeyError:
            raise self._missing("input", name, self._input_map) from None

    def output(self, name: str) -> Memory:
        """Return the output called ``name``.

        Raises:
            WiringError: the codelet has no such output; the message lists its outputs.
        """
        try:
            return self._output_map[name]
        except KeyError:
            raise self._missing("output", name, self._output_map) from None

    def read(self, name: str) -> Any:
        """Return the info of the input (or, failing that, the output) called ``name``.

        Raises:
            WiringError: the codelet has no such input or output.
        """
        try:
            return self._reads[name].info
        except KeyError:
            raise self._missing("input", name, self._input_map) from None

    def write(self, name: str, info: Any, evaluation: float | None = None) -> None:
        """Write ``info`` (and ``evaluation``) to the output called ``name``.

        A memory object is set; in a memory container the codelet writes its own
        member, named after the codelet (created on its first write), so that
        several codelets can propose into one container.

        Raises:
            WiringError: the codelet has no such output, or it is neither a memory
                object nor a container.
            ValidationError: ``evaluation`` is not a finite number.
        """
        try:
            writer = self._writes[name]
        except KeyError:
            raise self._missing("output", name, self._output_map) from None
        writer(info, evaluation)

    def broadcast_memory(self, name: str) -> Memory | None:
        """Return the broadcast memory called ``name``; ``None`` if it is not in the spotlight."""
        for memory in self._broadcast:
            if memory.name == name:
                return memory
        return None

    # -- runtime ------------------------------------------------------------------------------

    @property
    def mind(self) -> MindHost | None:
        """The mind the codelet is inserted in, or ``None``."""
        return self._mind_binding.mind if self._mind_binding is not None else None

    @property
    def binding(self) -> Binding | None:
        """What ties the codelet to its mind (``None`` outside a mind); the mind's to change."""
        return self._mind_binding

    @property
    def rng(self) -> np.random.Generator:
        """This codelet's random generator, seeded from its mind's seed and its own name.

        Outside a mind it is seeded from 0 and the name, so it is reproducible too.
        """
        if self._mind_binding is not None:
            return self._mind_binding.rng
        if self._rng is None:
            self._rng = derive_rng(0, "codelet", self._name)
        return self._rng

    def state(self) -> dict[str, Any]:
        """Return what this codelet holds of its own that a saved mind must keep, as JSON data.

        The mind saves everything else itself: the memories, the step, every generator, and
        each codelet's activation and counts. Override this (and :meth:`restore`) in a
        codelet that keeps state of its own between turns; the default holds nothing.
        """
        return {}

    def restore(self, state: dict[str, Any]) -> None:
        """Take back what :meth:`state` returned; called after the mind's memories are back.

        Raises:
            ValidationError: the state does not fit this codelet (the default takes only an
                empty state).
        """
        if state:
            raise ValidationError(
                f"codelet {self._name!r}: keeps no state of its own, but the saved state has "
                f"{', '.join(sorted(state))}"
            )

    # -- what a mind calls ----------------------------------------------------------------------

    def attach(self, binding: Binding) -> None:
        """Take the binding a mind made for this codelet (again after the mind rewires it).

        Raises:
            StateError: the codelet is bound to another mind.
        """
        if self._mind_binding is not None and self._mind_binding is not binding:
            raise StateError(f"codelet {self._name!r} is already inserted in a mind")
        self._mind_binding = binding
        self._input_map = {m.name: m for m in binding.inputs}
        self._output_map = {m.name: m for m in binding.outputs}
        self._reads = {**self._output_map, **self._input_map}
        self._writes = {m.name: self._writer(m) for m in binding.outputs}
        self._enter(binding.mind, binding.changed)

    def detach(self) -> None:
        """Leave the mind: keep the wiring as given, forget the memories it resolved to."""
        binding = self._mind_binding
        if binding is None:
            return
        self._input_specs, self._output_specs = binding.input_specs, binding.output_specs
        self._mind_binding = None
        self._input_map, self._output_map, self._broadcast = {}, {}, ()
        self._reads, self._writes = {}, {}
        self._enter(None, None)

    def receive_broadcast(self, contents: tuple[Memory, ...]) -> None:
        """Take the memories a global workspace broadcasts (see :attr:`broadcast`)."""
        self._broadcast = contents

    def __repr__(self) -> str:
        return (
            f"<{type(self).__name__} {self._name!r} activation={self._activation:g} "
            f"threshold={self._threshold:g}>"
        )

    def _writer(self, memory: Memory) -> Callable[[Any, float | None], None]:
        """What :meth:`write` calls to write ``memory``."""
        if isinstance(memory, MemoryObject):
            return memory.set
        if isinstance(memory, MemoryContainer):
            member, container = self._name, memory

            def propose(info: Any, evaluation: float | None) -> None:
                container.set(member, info, evaluation)

            return propose

        def refuse(_info: Any, _evaluation: float | None) -> None:
            raise WiringError(
                f"codelet {self._name!r}: output {memory.name!r} is a {memory.kind}, which "
                "write() does not know; use output(name) and its own methods"
            )

        return refuse

    def _missing(self, kind: str, name: str, available: dict[str, Memory]) -> WiringError:
        if self._mind_binding is None:
            return WiringError(
                f"codelet {self._name!r} is not inserted in a mind, "
                f"so its {kind}s are not wired yet"
            )
        names = ", ".join(available) or "none"
        return WiringError(f"codelet {self._name!r} has no {kind} {name!r}; its {kind}s: {names}")
