"""``pomdp``: the suggestion as a POMDP (as Hoey et al., 2010, for assistive agents), by pomdp-py.

Before each want the agent holds a belief over the user's next want, its hidden state: the
counts of what followed the longest context seen at least twice in the last 14 days (the
day's start and the last wants, as ``ngram`` picks it; with none, every want's frequency),
each want seen in the window counted half a time more, so that no want it has seen is
impossible. Its actions are "suggest X" for each such want and "suggest nothing"; its
observation is the user's answer, accepted or not,
which the brain–computer interface gets right with the user's accuracy (the observation
noise). The reward of suggesting X is the interactions X saves when it is the want (its Go
to and Do against one Accept Suggestion, from the user's room) and −``wrong_cost`` when it is
not: the attention a BCI user spends reading a wrong suggestion (0.5 interaction by default);
suggesting nothing is worth 0. The user's next want does not depend on what is suggested,
so looking one want ahead is optimal: pomdp-py's value iteration plans with horizon 1.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from typing import Any, ClassVar

from triune._extras import require
from triune.assistive.agent import WINDOW, Moment
from triune.assistive.screen import MenuScreen
from triune.assistive.users._profile import SimulatedUser
from triune.assistive.users._study import drive
from triune.assistive.users._user_agents import NGRAM_LEAST, NGRAM_ORDER, NgramAgent
from triune.assistive.users._user_simulation import place_for
from triune.assistive.world import Agenda, Building

WRONG_COST = 0.5
"""What a wrong suggestion shown costs, in interactions (its reading)."""
SMOOTHING = 0.5
"""What each want seen in the window adds to the belief's counts."""
NOTHING = "nothing"


class PomdpAgent(NgramAgent):
    """Suggests what maximizes the expected interactions saved (see the module's documentation).

    Args:
        building: The building (for what each suggestion would save from each room).
        accuracy: The interface's accuracy: the chance the user's answer is read right.
        wrong_cost: What a wrong suggestion costs, in interactions.
    """

    name: ClassVar[str] = "pomdp"
    extras: ClassVar[tuple[str, ...]] = ("pomdp",)
    """The extras it needs installed."""

    def __init__(
        self, building: Building, accuracy: float = 0.9, wrong_cost: float = WRONG_COST
    ) -> None:
        require(["pomdp"], "the agent pomdp")
        super().__init__(NGRAM_ORDER, NGRAM_LEAST, WINDOW)
        self.building = building
        self.accuracy = accuracy
        self.wrong_cost = wrong_cost
        self._savings: dict[tuple[str, str], int] = {}

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> PomdpAgent:
        """A fresh agent; it reads the interface's accuracy of ``profile``, not its routine."""
        return cls(building, 0.9 if profile is None else profile.bci_accuracy)

    def belief(self, moment: Moment) -> dict[str, float]:
        """The odds of each next want it has seen in the window (empty: none seen yet)."""
        self._forget_before(moment.day)
        seen = Counter(w for _, wants in self.days for w in wants)
        if not seen:
            return {}
        tokens: tuple[str | None, ...] = (None, *moment.history)
        counts: Counter[str] = Counter()
        for k in range(min(self.order, len(tokens)), 0, -1):
            counts = self.counts(tokens[len(tokens) - k :])
            if sum(counts.values()) >= self.least:
                break
        else:
            counts = seen  # no context seen often enough: every want's frequency
        weights = {w: counts.get(w, 0) + SMOOTHING for w in sorted(seen)}
        total = sum(weights.values())
        return {w: v / total for w, v in weights.items()}

    def saved(self, room: str, want: str) -> int:
        """Interactions accepting ``want`` saves from ``room`` (Go to and Do, against Accept)."""
        key = (room, want)
        if key not in self._savings:
            there = room
            if want not in self.building.room(room).pois:
                found = self.building.nearest_offering(room, [want])
                assert found is not None  # a want the user has had is offered somewhere
                there = found
            by_menus = 0
            if there != room:
                by_menus += drive(
                    MenuScreen(place_for(self.building, room, None)), ["GO_TO", there]
                )
            by_menus += drive(MenuScreen(place_for(self.building, there, None)), ["DO", want])
            accept = drive(MenuScreen(place_for(self.building, room, want)), ["ACCEPT_SUGGESTION"])
            self._savings[key] = by_menus - accept
        return self._savings[key]

    def suggest(self, moment: Moment) -> str | None:
        """The action pomdp-py's value iteration plans for the belief (``None``: nothing)."""
        belief = self.belief(moment)
        self.confidence = 0.0
        if not belief:
            return None
        saved = {w: self.saved(moment.room, w) for w in belief}
        action = plan(belief, saved, self.accuracy, self.wrong_cost)
        if action == NOTHING:
            return None
        self.confidence = belief[action]
        return action


def plan(
    belief: Mapping[str, float], saved: Mapping[str, float], accuracy: float, wrong_cost: float
) -> str:
    """The best action for ``belief``: a want to suggest, or :data:`NOTHING`.

    The POMDP of the module's documentation, built for pomdp-py and solved with its value
    iteration (horizon 1).
    """
    import pomdp_py  # the extra 'pomdp', checked when the agent is made

    states = {w: pomdp_py.SimpleState(w) for w in belief}
    actions = {w: pomdp_py.SimpleAction(w) for w in [*belief, NOTHING]}
    accepted, declined = pomdp_py.SimpleObservation("accepted"), pomdp_py.SimpleObservation("no")
    transitions: dict[Any, float] = {}
    observations: dict[Any, float] = {}
    rewards: dict[Any, float] = {}
    for want, state in states.items():
        for name, action in actions.items():
            for other in states.values():
                transitions[(state, action, other)] = float(other is state)
            right = name == want
            heard = 0.0 if name == NOTHING else accuracy if right else 1.0 - accuracy
            observations[(state, action, accepted)] = heard
            observations[(state, action, declined)] = 1.0 - heard
            rewards[(state, action)] = (
                0.0 if name == NOTHING else float(saved[name]) if right else -wrong_cost
            )
    agent = pomdp_py.Agent(
        pomdp_py.Histogram({states[w]: p for w, p in belief.items()}),
        pomdp_py.UniformPolicyModel(list(actions.values())),
        pomdp_py.TabularTransitionModel(transitions),
        pomdp_py.TabularObservationModel(observations),
        pomdp_py.TabularRewardModel(rewards),
    )
    chosen = pomdp_py.ValueIteration(horizon=1, discount_factor=0.95).plan(agent)
    return str(chosen.name)
