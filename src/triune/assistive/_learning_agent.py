"""The triune agent: GLAS learns the user's routine, the behavior network deliberates with it.

Before each want, the :class:`~triune.assistive.RoutineLearner`'s tree answers the day's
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

At the start of each day the learner learns from the day before. Nothing in the agent is drawn
at random.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from triune.assistive._agenda import Agenda
from triune.assistive._agent import SuggestionAgent
from triune.assistive._building import Building
from triune.assistive._routine import WINDOW, Prediction, RoutineLearner, prediction_advice
from triune.assistive._routine_codelet import RoutineCodelet, RoutineMemories

if TYPE_CHECKING:
    from triune.assistive._user_agents import Moment

DELIBERATION = 50
"""The most steps the agent deliberates before each want."""
STEPS_PER_ROOM = 4
"""The steps the network deliberates in each room of the path before the last one."""


class LearningAgent:
    """GLAS and the behavior network together (see the module's documentation).

    Args:
        building: The building.
        agenda: The user's agenda.
        deliberation: The most steps it deliberates before each want.
        window: The days the learner learns from, the most recent.
        backend: The network's backend (``"engine"`` or ``"mind"``), as in
            :class:`~triune.assistive.SuggestionAgent`.
    """

    name = "learning"

    def __init__(
        self,
        building: Building,
        agenda: Agenda | None = None,
        deliberation: int = DELIBERATION,
        *,
        window: int = WINDOW,
        backend: str = "engine",
    ) -> None:
        self.building = building
        self.agent = SuggestionAgent(building, backend=backend, agenda=agenda)
        self.learner = RoutineLearner(building.actions(), window=window)
        self.deliberation = deliberation
        self.prediction: Prediction | None = None
        """What the learner predicted before the latest want (``None``: nothing yet)."""
        self.reason = ""
        """Why the latest suggestion: the prediction's reason when it is the suggestion."""
        self._day = 0
        self._today: list[str] = []
        self.routine: RoutineCodelet | None = None
        """The learner's codelet (``"mind"`` backend), else ``None``."""
        self._memories: RoutineMemories | None = None
        mind, binding = self.agent.mind, self.agent.binding
        if mind is not None and binding is not None:
            self._memories = RoutineCodelet.create_memories(mind)
            self.routine = mind.insert_codelet(
                RoutineCodelet(self.learner, self.agent.network.parameters),
                before=binding.codelets[0],
            )

    def suggest(self, moment: Moment) -> str | None:
        """Deliberate with the learner's advice along the path to its predicted want."""
        new_day = moment.day != self._day
        self._day = moment.day
        memories = self._memories
        if memories is not None:
            if new_day:
                memories.finished.set(tuple(self._today))
            memories.history.set(tuple(moment.history))
        else:
            if new_day:
                self.learner.record_day(self._today)
            self.prediction = self.learner.predict(moment.history)
            self.agent.advise(prediction_advice(self.prediction, self.agent.network.parameters))
        if new_day:
            self._today = []
        self.agent.controller.set_time(moment.time)
        made = self.deliberate(moment.room)
        self.reason = (
            self.prediction.reason()
            if self.prediction is not None and made == self.prediction.want
            else ""
        )
        return made

    def deliberate(self, room: str) -> str | None:
        """Run the network along the path to the predicted want's room; its suggestion.

        The first step is in ``room`` with no path (in a mind, the learner's codelet
        predicts in that step); then the path to the nearest room offering the predicted want
        is planned and travelled.
        """
        controller = self.agent.controller
        controller.at(room)
        controller.set_path([])
        made = self.agent.step()
        if self._memories is not None:
            self.prediction = self._memories.prediction.info
        target = None
        if self.prediction is not None:
            target = self.building.nearest_offering(room, [self.prediction.want])
        path = self.building.path(room, target) if target is not None else [room]
        controller.set_path(path[1:])
        steps = 1
        for k, here in enumerate(path):
            if k > 0:
                controller.at(here)
            stay = self.deliberation - steps
            if k < len(path) - 1:
                stay = min(stay, STEPS_PER_ROOM - (k == 0))
            while made is None and stay > 0:
                made = self.agent.step()
                steps += 1
                stay -= 1
            if made is not None:
                break
        controller.set_path([])
        return None if made is None else made.removeprefix("SU_")

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        """Keep the want for the day's learning."""
        self._today.append(want)
