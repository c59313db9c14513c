"""The tie between a codelet and the mind it is inserted in: made and changed by that mind."""

from __future__ import annotations

import threading

import numpy as np

from triune.core._event_bus import EventBus
from triune.core._host import MindHost
from triune.core._memory import Memory, MemorySpec


class Binding:
    """Everything a codelet gets from its mind: its resolved memories, its generator, its flags.

    A mind makes one binding per inserted codelet and hands it over with
    :meth:`Codelet.attach`; it changes the binding's fields only while wiring
    (insertion and rewiring), then attaches it again so that the codelet picks them up.

    Attributes:
        mind: The mind.
        inputs: The memories the codelet reads, resolved from ``input_specs``.
        outputs: The memories the codelet writes, resolved from ``output_specs``.
        input_specs: The inputs as the codelet was given them (names or memories).
        output_specs: The outputs as given.
        changed: Set when an input is written (on-change codelets wait for it).
        rng: The codelet's generator, derived from the mind's seed and the codelet's name.
        events: The mind's event bus.
        writer: Per thread, the name of the codelet whose ``proc()`` is running (for the
            writer of memory-written events).
    """

    __slots__ = (
        "changed",
        "events",
        "input_specs",
        "inputs",
        "mind",
        "output_specs",
        "outputs",
        "rng",
        "writer",
    )

    def __init__(
        self,
        mind: MindHost,
        *,
        specs: tuple[tuple[MemorySpec, ...], tuple[MemorySpec, ...]],
        memories: tuple[tuple[Memory, ...], tuple[Memory, ...]],
        rng: np.random.Generator,
        events: EventBus,
        writer: threading.local,
    ) -> None:
        self.mind = mind
        self.input_specs, self.output_specs = specs
        self.inputs, self.outputs = memories
        self.changed = threading.Event()
        self.changed.set()
        self.rng = rng
        self.events = events
        self.writer = writer

    def mark_changed(self, _memory: Memory) -> None:
        """Note that an input was written (an observer of each input of an on-change codelet)."""
        self.changed.set()
