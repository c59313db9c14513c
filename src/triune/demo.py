"""The demo mind of ``triune demo``: a small reactive agent keeping a room comfortable.

One cognitive cycle follows the thesis' section 3.3.1:

1. ``sensor`` (body interface) reads the room's temperature into ``temperature``;
2. ``perception`` turns it into a percept (``cold``, ``comfortable`` or ``hot``)
   whose evaluation, and the codelet's activation, is its salience;
3. ``global_workspace`` (consciousness) puts the most activated coalition in the
   spotlight and broadcasts its outputs;
4. ``behavior`` (central executive) acts on what is broadcast: it heats when a
   cold percept is in the spotlight, cools when a hot one is, and idles
   otherwise, writing its decision to ``action``; the room responds.

The sensor and the perception codelet share memories and form one coalition;
the behavior codelet forms another with its ``action``. The behavior codelet's
activation is a constant urge to act, so a percept wins the spotlight only when
it is more salient than that.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from triune._seeding import derive_rng
from triune.core import Codelet, GlobalWorkspace, Group, Mind
from triune.trace import CycleRecord, Tracer, format_cycle

COMFORT = 21.0
"""The comfortable temperature (°C)."""
OUTSIDE = 12.0
"""The temperature the room drifts toward (°C)."""
BEHAVIOR_URGE = 0.2
"""The behavior codelet's activation: a percept must be more salient to win the spotlight."""
HEATER_EFFECT = {"heat": 1.5, "cool": -1.5, "idle": 0.0}
"""Temperature change per cycle of each heater setting (°C)."""
RESPONSE = {"cold": "heat", "hot": "cool", "comfortable": "idle"}
"""The behavior's action for each percept."""


@dataclass
class Room:
    """The demo's world: a room that drifts toward the outside temperature, with noise.

    Each cycle: ``T += 0.1 (OUTSIDE − T) + effect(heater) + N(0, 0.3²)``, where the
    heater adds 1.5 °C when heating, −1.5 °C when cooling and nothing when idle.
    """

    rng: np.random.Generator
    temperature: float = 17.0
    heater: str = "idle"
    history: list[tuple[float, str]] = field(default_factory=list)

    def advance(self) -> None:
        """Let one cycle of time pass."""
        drift = 0.1 * (OUTSIDE - self.temperature)
        self.temperature += drift + HEATER_EFFECT[self.heater] + float(self.rng.normal(0.0, 0.3))
        self.history.append((self.temperature, self.heater))


class Sensor(Codelet):
    """Body interface: copies the room's temperature into the ``temperature`` memory."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, room: Room) -> None:
        super().__init__("sensor", outputs=["temperature"], activation=0.1)
        self.room = room

    def proc(self) -> None:
        """Sense the room, rounded to 0.01 °C."""
        self.write("temperature", round(self.room.temperature, 2))


class Perception(Codelet):
    """Perception: classifies the temperature; its activation is the percept's salience."""

    default_group = Group.PERCEPTION

    def __init__(self, fail_at: int | None = None) -> None:
        super().__init__("perception", inputs=["temperature"], outputs=["percept"])
        self.fail_at = fail_at

    def calculate_activation(self) -> float:
        """Salience: distance from comfort, 5 °C or more being fully salient."""
        return salience(self.read("temperature"))

    def proc(self) -> None:
        """Write ``cold``, ``comfortable`` or ``hot``, evaluated by salience."""
        mind = self.mind
        if mind is not None and mind.step_count == self.fail_at:
            raise RuntimeError(f"injected fault (--fail-at {self.fail_at})")
        temperature = self.read("temperature")
        if temperature < COMFORT - 1.0:
            label = "cold"
        elif temperature > COMFORT + 1.0:
            label = "hot"
        else:
            label = "comfortable"
        self.write("percept", label, evaluation=round(salience(temperature), 4))


class Behavior(Codelet):
    """Central executive: acts on the percept when it is in the spotlight."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self, room: Room) -> None:
        super().__init__("behavior", outputs=["action"], activation=BEHAVIOR_URGE)
        self.room = room

    def proc(self) -> None:
        """Choose heat, cool or idle from the broadcast, and switch the heater."""
        percept = self.broadcast_memory("percept")
        action = "idle" if percept is None else RESPONSE[percept.info]
        self.write("action", action)
        self.room.heater = action


def salience(temperature: float | None) -> float:
    """How far ``temperature`` is from comfort, scaled to [0, 1]."""
    if temperature is None:
        return 0.0
    return min(1.0, abs(temperature - COMFORT) / 5.0)


def build_demo_mind(seed: int = 0, *, fail_at: int | None = None) -> tuple[Mind, Room]:
    """Return the demo mind and its room, both determined by ``seed``.

    Args:
        seed: Seeds the mind and the room's noise.
        fail_at: Make the perception codelet raise in that cycle (to show how a
            failure is reported while the mind keeps running).
    """
    mind = Mind(seed=seed)
    room = Room(derive_rng(seed, "demo", "room"))
    mind.create_memory_object("temperature", group=Group.BODY_INTERFACE)
    mind.create_memory_object("percept", "comfortable", group=Group.PERCEPTION)
    mind.create_memory_object("action", "idle", group=Group.CENTRAL_EXECUTIVE)
    mind.insert_codelet(Sensor(room))
    mind.insert_codelet(Perception(fail_at))
    mind.insert_codelet(GlobalWorkspace())
    mind.insert_codelet(Behavior(room))
    return mind, room


class Demo:
    """The demo mind in its room: each :meth:`step` is a cycle of the mind, then of the room."""

    def __init__(self, seed: int = 0, *, fail_at: int | None = None) -> None:
        self.mind, self.room = build_demo_mind(seed, fail_at=fail_at)
        self.tracer = Tracer(self.mind)

    def step(self) -> CycleRecord:
        """Run one cognitive cycle, let the room respond, and return the cycle's record."""
        record = self.tracer.step()
        self.room.advance()
        return record

    def trace(self, steps: int) -> Iterator[CycleRecord]:
        """Run ``steps`` cycles, yielding each record."""
        for _ in range(steps):
            yield self.step()


def demo_text(seed: int = 0, steps: int = 10, *, fail_at: int | None = None) -> str:
    """The full text ``triune demo`` prints: the same for the same arguments."""
    lines = [
        f"triune demo: a reactive mind keeping a room at {COMFORT:g} °C "
        f"(seed {seed}, {steps} cycles)",
        "order of a cycle: sensor, perception, global_workspace, behavior; then the room responds",
        "",
    ]
    failures = 0
    demo = Demo(seed, fail_at=fail_at)
    for record in demo.trace(steps):
        lines.append(format_cycle(record))
        lines.append(f"  room       {demo.room.temperature:.2f} °C, heater {demo.room.heater}")
        failures += len(record.failures)
    lines.append("")
    lines.append(
        "failures: none"
        if failures == 0
        else f"failures: {failures} (the mind kept running; see the FAILED lines above)"
    )
    return "\n".join(lines)
