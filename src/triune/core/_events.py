"""What happens in a mind, published as small typed events that anyone may subscribe to.

Every event carries a global sequence number (one counter per mind, so the events of a mind
are totally ordered), the wall-clock time and, in stepped mode, the cycle it belongs to
(``None`` in real time). With no subscriber nothing is built and nothing is published: a
mind runs exactly as fast as without events.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, NamedTuple

from triune._jsonable import to_jsonable
from triune.core._event import PLAIN_TYPES, Event, scalar_json, text_json

if TYPE_CHECKING:
    from triune.core._coalition import Coalition
    from triune.core._failure import CodeletFailure
    from triune.core._spotlight import Spotlight


@dataclass(frozen=True)
class StepBegun(Event):
    """A stepped cycle begins."""

    kind: ClassVar[str] = "step_begun"


@dataclass(frozen=True)
class StepEnded(Event):
    """A stepped cycle ended: every codelet had its turn."""

    kind: ClassVar[str] = "step_ended"


@dataclass(frozen=True)
class CodeletRan(Event):
    """A codelet's ``proc()`` ran and returned.

    Attributes:
        codelet: Its name.
        seconds: How long its turn took: the activation and ``proc()``.
    """

    kind: ClassVar[str] = "codelet_ran"
    subject_field: ClassVar[str | None] = "codelet"
    codelet: str
    seconds: float

    def record(self) -> dict[str, Any]:
        """The run as JSON data (spelled out for speed)."""
        return {"codelet": self.codelet, "seconds": self.seconds}

    def record_json(self) -> str:
        """The run as JSON text (spelled out for speed)."""
        return f'{{"codelet":{text_json(self.codelet)},"seconds":{scalar_json(self.seconds)}}}'


@dataclass(frozen=True)
class CodeletSkipped(Event):
    """A codelet had its turn but did not run ``proc()``.

    Attributes:
        codelet: Its name.
        reason: ``"no new input"`` (an on-change codelet whose inputs were not written) or
            ``"below threshold"`` (its activation was below its threshold).
    """

    kind: ClassVar[str] = "codelet_skipped"
    subject_field: ClassVar[str | None] = "codelet"
    codelet: str
    reason: str


@dataclass(frozen=True)
class CodeletFailed(Event):
    """A codelet raised; the failure is recorded in the mind as well.

    Attributes:
        codelet: Its name.
        failure: What was recorded: phase, type, message, traceback.
    """

    kind: ClassVar[str] = "codelet_failed"
    subject_field: ClassVar[str | None] = "codelet"
    codelet: str
    failure: CodeletFailure


@dataclass(frozen=True)
class MemoryWritten(Event):
    """A memory was written: a memory object, or a member or the membership of a container.

    By a codelet, by code outside the mind's turns, or by another node of a shared store.

    Attributes:
        memory: Its name.
        version: Its version after the write.
        writer: The codelet whose turn wrote it, or ``None`` when no codelet's turn did.
        value: The info it holds after the write (the object itself, not a copy); for a
            container, each member's info by name (no member is picked).
    """

    kind: ClassVar[str] = "memory_written"
    subject_field: ClassVar[str | None] = "memory"
    memory: str
    version: int
    writer: str | None
    value: Any

    def record_json(self) -> str:
        """The write as JSON text (the most frequent event: spelled out for speed)."""
        return (
            f'{{"memory":{text_json(self.memory)},"version":{self.version},'
            f'"writer":{scalar_json(self.writer)},"value":{scalar_json(self.value)}}}'
        )

    def record(self) -> dict[str, Any]:
        """The write as JSON data (the most frequent event: spelled out for speed)."""
        value = self.value
        return {
            "memory": self.memory,
            "version": self.version,
            "writer": self.writer,
            "value": value if type(value) in PLAIN_TYPES else to_jsonable(value),
        }


class Turn(NamedTuple):
    """One codelet's turn in a step, as :meth:`TurnsTaken.turns` gives it.

    Attributes:
        codelet: The codelet's name.
        outcome: ``None`` when ``proc()`` ran, the reason it was skipped, or the failure.
        seconds: How long the turn took.
        activation: The codelet's activation at the end of the step.
        threshold: Its threshold then.
        wrote: The memories written during the turn, in order (a name may repeat).
    """

    codelet: str
    outcome: str | CodeletFailure | None
    seconds: float
    activation: float
    threshold: float
    wrote: tuple[str, ...]


@dataclass(frozen=True)
class TurnsTaken(Event):
    """Every turn of a stepped cycle, published once when its last turn is over.

    A digest: it says in one event what the turn and write events say one by one, for
    those who want a step's whole story at a small cost (the inspector). Only subscribers
    that name it get it; a mind then times each turn and notes which memories it wrote,
    without building an event per turn. The fields are columns, one entry per turn (the
    first five) or per write (the last two); :meth:`turns` gives them a turn at a time.
    A write from another thread during a turn counts as that turn's.

    Attributes:
        codelets: The codelets that had a turn, in the order they had it.
        outcomes: How each turn went: ``None`` when ``proc()`` ran, the reason it was
            skipped, or the failure.
        seconds: How long each turn took.
        activations: Each codelet's activation at the end of the step.
        thresholds: Each codelet's threshold then.
        written: Every memory written since the previous cycle ended, in order (a name may
            repeat).
        writers: For each of ``written``, the codelet whose turn wrote it; ``None`` for a
            write outside any turn (between cycles, say).
    """

    kind: ClassVar[str] = "turns_taken"
    digest: ClassVar[bool] = True
    codelets: tuple[str, ...]
    outcomes: tuple[str | CodeletFailure | None, ...]
    seconds: tuple[float, ...]
    activations: tuple[float, ...]
    thresholds: tuple[float, ...]
    written: tuple[str, ...]
    writers: tuple[str | None, ...]

    def turns(self) -> tuple[Turn, ...]:
        """Each turn as a :class:`Turn`, with the memories it wrote."""
        wrote: dict[str | None, list[str]] = {}
        for name, writer in zip(self.written, self.writers, strict=True):
            wrote.setdefault(writer, []).append(name)
        columns = (self.codelets, self.outcomes, self.seconds, self.activations, self.thresholds)
        return tuple(
            Turn(codelet, outcome, seconds, activation, threshold, tuple(wrote.get(codelet, ())))
            for codelet, outcome, seconds, activation, threshold in zip(*columns, strict=True)
        )


@dataclass(frozen=True)
class CoalitionsFormed(Event):
    """The coalitions were worked out afresh, the wiring having changed since the last time.

    Published when someone asks for the coalitions (a global workspace does each turn), not
    at every change of wiring.

    Attributes:
        coalitions: Every coalition: its codelets, their activation, the memories they write.
    """

    kind: ClassVar[str] = "coalitions_formed"
    coalitions: tuple[Coalition, ...]

    def record(self) -> dict[str, Any]:
        """Each coalition's codelets, activation and the memories it writes, by name."""
        return {
            "coalitions": [
                {
                    "codelets": list(co.names),
                    "activation": co.activation,
                    "outputs": [m.name for m in co.outputs],
                }
                for co in self.coalitions
            ]
        }


@dataclass(frozen=True)
class WorkspaceBroadcast(Event):
    """A global workspace picked a coalition and broadcast its outputs.

    Attributes:
        workspace: The workspace codelet's name.
        spotlight: Its decision: the coalition, its activation, the memories broadcast.
    """

    kind: ClassVar[str] = "workspace_broadcast"
    subject_field: ClassVar[str | None] = "workspace"
    workspace: str
    spotlight: Spotlight


EVENT_TYPES: tuple[type[Event], ...] = (
    StepBegun,
    StepEnded,
    CodeletRan,
    CodeletSkipped,
    CodeletFailed,
    MemoryWritten,
    CoalitionsFormed,
    WorkspaceBroadcast,
    TurnsTaken,
)
"""Every kind of event a mind publishes."""
