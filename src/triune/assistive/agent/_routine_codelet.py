"""GLAS's routine learner as a codelet: in the mind, advising the behavior network's codelets.

The body interface writes two memory objects: ``routine.history``, the day's wants so far
(written before each want), and ``routine.finished``, a whole day's wants once it is over.
In each cycle the codelet learns from a newly finished day, and for a new history learns from
it as the day in progress and writes the learner's prediction to ``routine.prediction`` and
its advice to the network's ``bn.advice``, which the network's codelets read later in the same
cycle.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from triune.assistive.agent._routine import RoutineLearner, prediction_advice
from triune.bn import Parameters
from triune.core import Codelet, Group, MemoryObject, Mind

HISTORY = "routine.history"
FINISHED = "routine.finished"
PREDICTION = "routine.prediction"


@dataclass(frozen=True)
class RoutineMemories:
    """The routine's memory objects in a mind."""

    history: MemoryObject
    finished: MemoryObject
    prediction: MemoryObject


class RoutineCodelet(Codelet):
    """Central executive: the routine learner, advising the network (see the module).

    Args:
        learner: The learner it runs.
        parameters: The network's parameters (the advice's weight depends on φ and γ).
        prefix: The network's memories' prefix.
    """

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self, learner: RoutineLearner, parameters: Parameters, prefix: str = "bn") -> None:
        super().__init__(
            "routine", inputs=[HISTORY, FINISHED], outputs=[PREDICTION, f"{prefix}.advice"]
        )
        self.learner = learner
        self.parameters = parameters
        self.prefix = prefix
        self._finished = 0
        self._history = 0

    @staticmethod
    def create_memories(mind: Mind) -> RoutineMemories:
        """The memory objects the codelet and the body interface share."""
        return RoutineMemories(
            mind.create_memory_object(HISTORY, (), group=Group.BODY_INTERFACE),
            mind.create_memory_object(FINISHED, (), group=Group.BODY_INTERFACE),
            mind.create_memory_object(PREDICTION, None, group=Group.CENTRAL_EXECUTIVE),
        )

    def proc(self) -> None:
        """Learn from a finished day; for a new history, learn from it, predict and advise."""
        finished = self.input(FINISHED)
        if finished.version != self._finished:
            self._finished = finished.version
            self.learner.record_day(finished.info)
        history = self.input(HISTORY)
        if history.version == self._history:
            return
        self._history = history.version
        wants: Sequence[str] = history.info
        if wants:
            self.learner.record_day(wants, finished=False)
        prediction = self.learner.predict(wants)
        self.write(PREDICTION, prediction)
        self.write(f"{self.prefix}.advice", prediction_advice(prediction, self.parameters))
