"""GLAS learning a user's routine: which want comes next, from the wants of the days so far.

Each want of a day is an event for GLAS: the stimulus is the want before it (``START`` for the
day's first, as in a profile's rows), the action is the want, the reward 1. A tree's fitness
then counts the wants it would have foreseen, so the best tree is the best predictor GLAS
finds, and its nodes say which history each prediction rests on: a start node WATER with a
child COFFEE answers "after WATER then COFFEE", which no count of pairs can. (A start node
holds until the want of another start node comes, so wants in between that no start node
holds are passed over.)

The learner keeps the last ``window`` days (so that it follows a routine that changes) and
learns once a day, on line: :class:`~triune.glas.IncrementalLearner` improves the day before's
tree (kept, grown by a node, shrunk by one, each hill-climbed), starting from a tree of one start
node. Nothing in it is drawn at random: the same days give the same tree.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from triune._checks import whole
from triune.assistive.world import done
from triune.bn import Parameters
from triune.errors import ValidationError
from triune.glas import Events, IncrementalLearner, SolutionTree, walk

WINDOW = 14
"""The days a :class:`RoutineLearner` learns from, the most recent."""


START = "START"
"""The stimulus of a day's first want: the day's start (no want before it)."""


@dataclass(frozen=True)
class Prediction:
    """What the learned tree says comes next, and what it rests on.

    Attributes:
        want: The tree's answer: the want it predicts.
        odds: At the node that answers, how often each want came, over the days learned
            from (fractions summing to 1; empty when the node answered none of them, and
            then the confidence is 0).
        seen: How many wants that node answered over those days.
        context: The stimuli on the tree's path to the node (``START``: the day's start);
            empty when the root answers.
    """

    want: str
    odds: Mapping[str, float]
    seen: int
    context: tuple[str, ...]

    @property
    def confidence(self) -> float:
        """How often the predicted want came where the node answered."""
        return self.odds.get(self.want, 0.0)

    def reason(self) -> str:
        """One short line: the history it rests on and how often it held."""
        if not self.seen:
            return f"A guess: {self.want} (this history was not seen in the days learned from)"
        times = round(self.confidence * self.seen)
        told = f"you wanted {self.want} {times} of {self.seen} times"
        if not self.context:
            return f"When nothing else applies, {told}"
        steps = ["the day's start" if s == START else s for s in self.context]
        return f"After {' then '.join(steps)} {told}"


class RoutineLearner:
    """Learns from a user's days which want comes next (see the module's documentation).

    Args:
        actions: Every want there can be (the building's actions), in a fixed order.
        window: How many of the most recent days it learns from.

    Examples:
        >>> learner = RoutineLearner(["COFFEE", "WATER", "RADIO"])
        >>> for _ in range(3):
        ...     learner.record_day(["WATER", "COFFEE", "RADIO", "WATER", "COFFEE", "RADIO"])
        >>> learner.predict(["WATER"]).want
        'COFFEE'
    """

    def __init__(self, actions: Sequence[str], *, window: int = WINDOW) -> None:
        names = tuple(actions)
        if not names or len(set(names)) != len(names) or START in names:
            raise ValidationError(
                f"routine learner: actions must be distinct names other than {START}, "
                f"got {list(names)}"
            )
        self.actions = names
        self.stimuli = (START, *names)
        self.window = whole(window, "routine learner", "window", minimum=1)
        self.days: list[tuple[str, ...]] = []
        """The days learned from, oldest first (at most ``window``)."""
        self.learner = IncrementalLearner(
            len(self.stimuli),
            len(names),
            stimulus_names=self.stimuli,
            action_names=names,
        )
        self.tree = SolutionTree(
            [0, 1], [0, 0], [0, 0], stimulus_names=self.stimuli, action_names=names
        )
        """The tree learned so far (before any day: a root and a start node for the day's
        start)."""
        self.learned = 0
        """How many days it has learned from in all."""
        self._stimuli: list[int] = []
        self._came: dict[int, Counter[str]] = {}

    def record_day(self, wants: Sequence[str]) -> None:
        """Learn from one more day's wants (the oldest day beyond the window is forgotten)."""
        for want in wants:
            if want not in self.actions:
                raise ValidationError(
                    f"routine learner: unknown want {want!r}; wants: {', '.join(self.actions)}"
                )
        if not wants:
            return
        self.days = [*self.days, tuple(wants)][-self.window :]
        events = self._events()
        self.tree = self.learner.learn(events, self.tree, seed=0).tree
        self.learned += 1
        self._stimuli = events.stimuli.tolist()
        self._came = {}
        answered = walk(self.tree, self._stimuli).nodes
        for node, want in zip(answered, events.actions.tolist(), strict=True):
            self._came.setdefault(node, Counter())[self.actions[want]] += 1

    def predict(self, history: Sequence[str]) -> Prediction | None:
        """The next want after ``history`` (today's wants so far); ``None`` before any day."""
        if not self.days:
            return None
        node = walk(self.tree, [*self._stimuli, *self._codes(history)]).nodes[-1]
        came = self._came.get(node, Counter())
        want = self.tree.action_name(self.tree.actions[node - 1])
        seen = sum(came.values())
        odds = {w: n / seen for w, n in sorted(came.items())}
        return Prediction(want, odds, seen, self._context(node))

    def _codes(self, history: Sequence[str]) -> list[int]:
        return [self.stimuli.index(s) for s in (START, *history)]

    def _events(self) -> Events:
        rows = []
        for day in self.days:
            for before, want in zip((START, *day), day, strict=False):
                rows.append((self.stimuli.index(before), self.actions.index(want), 1.0))
        return Events.from_rows(rows)

    def _context(self, node: int) -> tuple[str, ...]:
        path = []
        while node != 1:
            path.append(self.tree.stimulus_name(self.tree.stimuli[node - 1]))
            node = self.tree.parents[node - 1]
        return tuple(reversed(path))


def prediction_advice(prediction: Prediction | None, parameters: Parameters) -> dict[str, float]:
    """The advice a prediction gives the network: goal energy for ``DO_<want>``.

    Its weight is the prediction's confidence times φ / γ, so that a sure prediction gives
    each behavior that adds DO_<want> alone as much energy (γ · φ / γ = φ) as one true
    precondition does; at the weight of a goal (1), the advice weighed a tenth of that at the
    thesis' φ = 0.1 and γ = 0.01, and barely moved the selection.
    """
    if prediction is None or not prediction.confidence:
        return {}
    return {done(prediction.want): prediction.confidence * parameters.phi / parameters.gamma}
