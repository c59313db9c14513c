"""The triune agent: GLAS learns the user's routine, the behavior network deliberates with it.

Before each want, the :class:`~triune.assistive.agent.RoutineLearner`'s tree answers the day's
history so far. Its answer enters the thesis' network as a learner's advice: goal energy for
``DO_<want>`` of the predicted want, so for every DO_<want>_AT_<room> behavior of the
building, weighted by how often that want came where the tree answered, times φ / γ (so that
a sure prediction weighs as much as one true precondition; see
:func:`~triune.assistive._routine.prediction_advice`). Advice is goal energy, not a choice,
because the network still has to weigh what GLAS cannot see: a want the agenda says it is
time for gains its TIME_ energy, a room on the planned path its PATH_ energy, and only a
behavior of the room the user is in is executable.

A DO behavior is executable only in its room, so the network deliberates along the planned
path to the nearest room offering the predicted want, as the wheelchair would travel it: the
controller is put in each room of the path in turn, for :data:`STEPS_PER_ROOM` steps (the last
room for the rest of the deliberation), and the first DO behavior selected is the suggestion,
whichever room it is in. The GO behaviors stay off (PERFORM_GOTO_SUGGESTION false): with them
on, the network wanders: in 50 steps from each of five rooms it selected only GO behaviors
unadvised, and advised to RADIO reached a DO behavior from one room of the five.

At the start of each day the learner learns from the day before, and before each want from
the day's wants so far (on four generated users of order 2 this foresaw 0.540 of the wants
where learning once a day foresaw 0.504). Nothing in the agent is drawn
at random.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import ClassVar, Protocol

from triune._limits import brief
from triune.assistive.agent._agent import SuggestionAgent
from triune.assistive.agent._engine_agent import EngineSuggestionAgent
from triune.assistive.agent._mind_agent import MindSuggestionAgent
from triune.assistive.agent._moment import Moment
from triune.assistive.agent._routine import WINDOW, Prediction, RoutineLearner, prediction_advice
from triune.assistive.agent._routine_codelet import RoutineCodelet
from triune.assistive.world import Agenda, Building
from triune.errors import ValidationError

DELIBERATION = 50
"""The most steps the agent deliberates before each want."""
STEPS_PER_ROOM = 4
"""The steps the network deliberates in each room of the path before the last one."""


class Adviser(Protocol):
    """How the learner's prediction reaches the agent's network."""

    def before_want(self, finished: Sequence[str] | None, history: Sequence[str]) -> None:
        """Before a want: learn a finished day (if given), then the history (the day so far)."""
        ...

    def prediction(self) -> Prediction | None:
        """What the learner predicted for the history, once the agent has stepped."""
        ...

    def predict_without_network(self, room: str) -> Prediction | None:
        """What the learner predicts for the history, the network left out of it."""
        ...


class DirectAdviser:
    """The learner called beside the network; its advice written into the network."""

    def __init__(self, agent: SuggestionAgent, learner: RoutineLearner) -> None:
        self.agent = agent
        self.learner = learner
        self._prediction: Prediction | None = None

    def before_want(self, finished: Sequence[str] | None, history: Sequence[str]) -> None:
        if finished is not None:
            self.learner.record_day(list(finished))
        if history:
            self.learner.record_day(list(history), finished=False)
        self._prediction = self.learner.predict(tuple(history))
        self.agent.advise(prediction_advice(self._prediction, self.agent.network.parameters))

    def prediction(self) -> Prediction | None:
        return self._prediction

    def predict_without_network(self, room: str) -> Prediction | None:
        return self._prediction  # the learner predicted beside the network already


class CodeletAdviser:
    """The learner as a codelet of the agent's mind, before the network's codelets."""

    def __init__(self, agent: MindSuggestionAgent, learner: RoutineLearner) -> None:
        self.agent = agent
        self.memories = RoutineCodelet.create_memories(agent.mind)
        self.routine = agent.mind.insert_codelet(
            RoutineCodelet(learner, agent.network.parameters), before=agent.binding.codelets[0]
        )
        """The learner's codelet."""

    def before_want(self, finished: Sequence[str] | None, history: Sequence[str]) -> None:
        if finished is not None:
            self.memories.finished.set(tuple(finished))
        self.memories.history.set(tuple(history))

    def prediction(self) -> Prediction | None:
        prediction: Prediction | None = self.memories.prediction.info
        return prediction

    def predict_without_network(self, room: str) -> Prediction | None:
        """The learner's codelet predicts in a cycle of the mind."""
        self.agent.controller.at(room)
        self.agent.step()
        return self.prediction()


def _direct(
    building: Building, agenda: Agenda | None, learner: RoutineLearner
) -> tuple[SuggestionAgent, Adviser]:
    agent = EngineSuggestionAgent(building, agenda=agenda)
    return agent, DirectAdviser(agent, learner)


def _codelet(
    building: Building, agenda: Agenda | None, learner: RoutineLearner
) -> tuple[SuggestionAgent, Adviser]:
    agent = MindSuggestionAgent(building, agenda=agenda)
    return agent, CodeletAdviser(agent, learner)


ADVISED: dict[
    str, Callable[[Building, Agenda | None, RoutineLearner], tuple[SuggestionAgent, Adviser]]
] = {"engine": _direct, "mind": _codelet}
"""A learning agent's network and adviser, by backend: the engine with the learner beside it,
or a mind with the learner as one of its codelets."""


class LearningAgent:
    """GLAS and the behavior network together (see the module's documentation).

    Args:
        building: The building.
        agenda: The user's agenda.
        deliberation: The most steps it deliberates before each want.
        window: The days the learner learns from, the most recent.
        backend: The network's backend: ``"engine"`` (an
            :class:`~triune.assistive.agent.EngineSuggestionAgent`, the learner called beside it) or
            ``"mind"`` (a :class:`~triune.assistive.agent.MindSuggestionAgent`, the learner a
            codelet of its mind).
        through_network: Whether the prediction is the network's advice (the triune
            agent's path) or the suggestion itself (the direct path, as the counting
            baselines suggest).
    """

    name: ClassVar[str] = "learning"

    def __init__(
        self,
        building: Building,
        agenda: Agenda | None = None,
        deliberation: int = DELIBERATION,
        *,
        window: int = WINDOW,
        backend: str = "engine",
        through_network: bool = True,
    ) -> None:
        self.building = building
        self.through_network = through_network
        self.learner = RoutineLearner(building.actions(), window=window)
        if backend not in ADVISED:
            raise ValidationError(
                f"learning agent: backend must be one of {', '.join(ADVISED)}, got {brief(backend)}"
            )
        self.agent: SuggestionAgent
        self.adviser: Adviser
        self.agent, self.adviser = ADVISED[backend](building, agenda, self.learner)
        self.deliberation = deliberation
        self.prediction: Prediction | None = None
        """What the learner predicted before the latest want (``None``: nothing yet)."""
        self.reason = ""
        """Why the latest suggestion: the prediction's reason when it is the suggestion."""
        self.confidence = 0.0
        """How sure GLAS' latest prediction was (its node's share for the predicted want)."""
        self._day = 0
        self._today: list[str] = []

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: object = None
    ) -> LearningAgent:
        """A fresh agent (on the engine) for a user of ``building`` with ``agenda``.

        It learns the routine; the user's true ``profile`` is not read.
        """
        return cls(building, agenda)

    def suggest(self, moment: Moment) -> str | None:
        """Deliberate with the learner's advice along the path to its predicted want."""
        new_day = moment.day != self._day
        self._day = moment.day
        self.adviser.before_want(self._today if new_day else None, moment.history)
        if new_day:
            self._today = []
        self.agent.controller.set_time(moment.time)
        room = moment.room
        made = self.deliberate(room) if self.through_network else self.predicted(room)
        self.confidence = 0.0 if self.prediction is None else self.prediction.confidence
        self.reason = (
            self.prediction.reason()
            if self.prediction is not None and made == self.prediction.want
            else ""
        )
        return made

    def take_path(self, through_network: bool) -> None:
        """Give GLAS' prediction to the network as advice, or show it itself."""
        self.through_network = through_network

    def predicted(self, room: str) -> str | None:
        """The learner's prediction itself, as the suggestion (the direct path).

        In a mind, the learner's codelet predicts in a step of the mind.
        """
        self.prediction = self.adviser.predict_without_network(room)
        return None if self.prediction is None else self.prediction.want

    def deliberate(self, room: str) -> str | None:
        """Run the network along the path to the predicted want's room; its suggestion.

        The first step is in ``room`` with no path (in a mind, the learner's codelet
        predicts in that step); then the path to the nearest room offering the predicted want
        is planned and travelled (:func:`travel_toward`).
        """
        controller = self.agent.controller
        controller.at(room)
        controller.set_path([])
        made = self.agent.step()
        self.prediction = self.adviser.prediction()
        want = None if self.prediction is None else self.prediction.want
        return travel_toward(self.agent, self.building, room, want, self.deliberation, made)

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Keep the want for the day's learning."""
        self._today.append(want)


def travel_toward(
    agent: SuggestionAgent,
    building: Building,
    room: str,
    want: str | None,
    deliberation: int,
    made: str | None = None,
) -> str | None:
    """Deliberate along the path from ``room`` to the nearest room offering ``want``.

    The network has stepped once in ``room`` (its suggestion then, ``made``, if any). The
    controller is put in each room of the path in turn, for :data:`STEPS_PER_ROOM` steps (the
    last room for the rest of the ``deliberation``); the first DO behavior selected is the
    suggestion, without its ``SU_`` prefix (``None``: none in ``deliberation`` steps).
    """
    controller = agent.controller
    target = None if want is None else building.nearest_offering(room, [want])
    path = building.path(room, target) if target is not None else [room]
    controller.set_path(path[1:])
    steps = 1
    for k, here in enumerate(path):
        if k > 0:
            controller.at(here)
        stay = deliberation - steps
        if k < len(path) - 1:
            stay = min(stay, STEPS_PER_ROOM - (k == 0))
        while made is None and stay > 0:
            made = agent.step()
            steps += 1
            stay -= 1
        if made is not None:
            break
    controller.set_path([])
    return None if made is None else made.removeprefix("SU_")
