"""GLAS learning a user's routine: which want comes next, from the wants of the days so far.

Each want of a day is shown to GLAS as its history, most recent first: the last want, then the
one before it, up to ``depth`` wants back (``START`` where the day's start is that far back or
further), each position in an alphabet of its own (``1:WATER`` is "the last want was WATER",
``2:COFFEE`` "the one before was COFFEE"). Each is an event; the last, whose action is the
want, carries the reward. A tree's fitness then counts the wants it would have foreseen, so the
best tree is the best predictor GLAS finds, and its nodes say which history each prediction
rests on: a start node ``1:WATER`` with a child ``2:COFFEE`` answers "after COFFEE then
WATER", and where it has no such child the start node answers alone, "after WATER": the
published walk's own rules (a start node takes over when its stimulus comes, a node stays on a
stimulus none of its children holds) make the tree a back-off model. With the wants themselves
as stimuli, one event per want, a start node for WATER took over whenever WATER came, so no
tree could hold both "after WATER" and "after WATER then COFFEE", and on generated users of
order 2 GLAS foresaw 0.43 of the wants where counting with back-off foresaw 0.60 (six users,
the last 7 of 30 days).

For ``depth`` 3 and more the positions come 1, ``depth``, ``depth`` − 1, …, 2, so that an end
node two levels down falls back through its start node to the child of the shorter history.

The learner keeps the last ``window`` days (so that it follows a routine that changes) and
learns once a day, on line: :class:`~triune.glas.IncrementalLearner` improves the day before's
tree (kept, grown by a node, shrunk by one, each hill-climbed), again while it grows, up to
``growth`` nodes a day, starting from a tree of one start node. A foreseen want is worth
``reward``: the published fitness charges one per node, so at a reward of 1 a node had to
foresee two more wants of the window's hundred or so to be kept, and the trees stayed first
order. Nothing in it is drawn at random: the same days give the same tree.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from triune._checks import whole
from triune.assistive.world import done
from triune.bn import Parameters
from triune.errors import ValidationError
from triune.glas import (
    Events,
    IncrementalLearner,
    SolutionTree,
    UnknownStimulus,
    WalkProfile,
    evaluate,
    walk,
)

WINDOW = 14
"""The days a :class:`RoutineLearner` learns from, the most recent."""
DEPTH = 2
"""How many wants back a :class:`RoutineLearner` shows GLAS."""
REWARD = 4.0
"""The reward of a foreseen want (the published fitness charges 1 a node)."""
GROWTH = 8
"""The most nodes a :class:`RoutineLearner`'s tree grows by in a day."""
MAX_DEPTH = 6
"""The longest history a :class:`RoutineLearner` may be given."""
MAX_REWARD = 1e3
"""The largest reward a :class:`RoutineLearner` may give a foreseen want."""
PROFILE = WalkProfile("routine", unknown=UnknownStimulus.WALK)
"""The published walk and fitness, but a stimulus no node holds is walked like any other, so
that a start node answers a history it has no child for (with the root answering, an unseen
"two wants back" would have thrown away the last want)."""
ANY = "*"
"""In a prediction's context: any want there."""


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
        steps = [_STEPS.get(s, s) for s in self.context]
        return f"After {' then '.join(steps)} {told}"


_STEPS = {START: "the day's start", ANY: "any want"}


class RoutineLearner:
    """Learns from a user's days which want comes next (see the module's documentation).

    Args:
        actions: Every want there can be (the building's actions), in a fixed order.
        window: How many of the most recent days it learns from.
        depth: How many wants back each want's history goes.
        reward: What a foreseen want is worth to GLAS' fitness.
        growth: The most nodes the tree grows by in a day.

    Examples:
        >>> learner = RoutineLearner(["COFFEE", "WATER", "RADIO"])
        >>> for _ in range(3):
        ...     learner.record_day(["WATER", "COFFEE", "RADIO", "WATER", "COFFEE", "RADIO"])
        >>> learner.predict(["WATER"]).want
        'COFFEE'
    """

    def __init__(
        self,
        actions: Sequence[str],
        *,
        window: int = WINDOW,
        depth: int = DEPTH,
        reward: float = REWARD,
        growth: int = GROWTH,
    ) -> None:
        names = tuple(actions)
        if not names or len(set(names)) != len(names) or START in names:
            raise ValidationError(
                f"routine learner: actions must be distinct names other than {START}, "
                f"got {list(names)}"
            )
        self.actions = names
        self.window = whole(window, "routine learner", "window", minimum=1)
        self.depth = whole(depth, "routine learner", "depth", minimum=1, maximum=MAX_DEPTH)
        self.growth = whole(growth, "routine learner", "growth", minimum=1)
        if not (isinstance(reward, int | float) and 0 < reward <= MAX_REWARD):
            raise ValidationError(
                f"routine learner: reward must be a number in (0, {MAX_REWARD:g}], got {reward!r}"
            )
        self.reward = float(reward)
        self.positions = (1, *range(self.depth, 1, -1))
        """The order a want's history is shown in: the last want, then the oldest, on to the
        second last."""
        self.stimuli = tuple(f"{k}:{s}" for k in range(1, self.depth + 1) for s in (START, *names))
        """The stimuli: ``k:WANT``, the want ``k`` wants back (``START``: the day's start)."""
        self.days: list[tuple[str, ...]] = []
        """The finished days learned from, oldest first (at most ``window``)."""
        self.today: tuple[str, ...] = ()
        """The wants of the day in progress learned from (empty: none)."""
        self.learner = IncrementalLearner(
            len(self.stimuli),
            len(names),
            profile=PROFILE,
            stimulus_names=self.stimuli,
            action_names=names,
        )
        self.tree = SolutionTree(
            [0, 1], [0, 0], [0, 0], stimulus_names=self.stimuli, action_names=names
        )
        """The tree learned so far (before any day: a root and a start node for "the last
        want was the day's start")."""
        self.learned = 0
        """How many finished days it has learned from in all."""
        self._stimuli: list[int] = []
        self._came: dict[int, Counter[str]] = {}

    def record_day(self, wants: Sequence[str], *, finished: bool = True) -> None:
        """Learn from one more day's wants (the oldest day beyond the window is forgotten).

        With ``finished`` false, ``wants`` are the day in progress so far: they replace the
        day in progress learned from before (the next finished day ends it), and the learning
        is gated by surprise: when the tree foresaw the latest of them, each node's action is
        only fitted again; when it did not, the tree is searched as at a day's end.
        """
        self._check(wants)
        surprised = True
        if finished:
            self.today = ()
            if not wants:
                return
            self.days = [*self.days, tuple(wants)][-self.window :]
            self.learned += 1
        else:
            surprised = not self._foresaw(wants)
            self.today = tuple(wants)
            if not self.today:
                return
        events = self._events()
        self.tree = self._searched(events) if surprised else self._refitted(events)
        stimuli = events.stimuli.tolist()
        self._stimuli = stimuli[: len(stimuli) - len(self.today) * len(self.positions)]
        self._came = {}
        last = len(self.positions) - 1
        answered = walk(self.tree, stimuli, PROFILE).nodes[last :: len(self.positions)]
        for node, want in zip(answered, (w for day in self._learned() for w in day), strict=True):
            self._came.setdefault(node, Counter())[want] += 1

    def predict(self, history: Sequence[str]) -> Prediction | None:
        """The next want after ``history`` (today's wants so far); ``None`` before any day."""
        if not self.days and not self.today:
            return None
        self._check(history)
        today = [code for k in range(len(history) + 1) for code in self._history(history[:k])]
        node = walk(self.tree, [*self._stimuli, *today], PROFILE).nodes[-1]
        came = self._came.get(node, Counter())
        want = self.tree.action_name(self.tree.actions[node - 1])
        seen = sum(came.values())
        odds = {w: n / seen for w, n in sorted(came.items())}
        return Prediction(want, odds, seen, self._context(node))

    def _foresaw(self, wants: Sequence[str]) -> bool:
        """Whether the tree foresaw the last of ``wants``."""
        prediction = self.predict(wants[:-1]) if wants else None
        return prediction is not None and prediction.want == wants[-1]

    def _searched(self, events: Events) -> SolutionTree:
        """The day before's tree improved on ``events``, again while it grows."""
        tree = self.tree
        for _ in range(self.growth):
            before = tree.n
            tree = self.learner.learn(events, tree, seed=0).tree
            if tree.n <= before:
                break
        return tree

    def _refitted(self, events: Events) -> SolutionTree:
        """The tree with each node's action the best on ``events`` (its nodes kept)."""
        tree = self.tree
        best = evaluate(
            np.asarray([tree.parents]),
            np.asarray([tree.stimuli]),
            None,
            events,
            n_stimuli=len(self.stimuli),
            n_actions=len(self.actions),
            profile=PROFILE,
        ).actions[0]
        return SolutionTree(
            tree.parents,
            tree.stimuli,
            best.tolist(),
            stimulus_names=self.stimuli,
            action_names=self.actions,
        )

    def _learned(self) -> list[tuple[str, ...]]:
        """The days it learns from: the window's, then the day in progress."""
        return [*self.days, self.today] if self.today else self.days

    def _check(self, wants: Sequence[str]) -> None:
        for want in wants:
            if want not in self.actions:
                raise ValidationError(
                    f"routine learner: unknown want {want!r}; wants: {', '.join(self.actions)}"
                )

    def _history(self, before: Sequence[str]) -> list[int]:
        """The stimuli a want after ``before`` (the day's wants before it) is shown as."""
        tokens = (START, *before)
        return [
            self.stimuli.index(f"{k}:{tokens[-k] if k <= len(tokens) else START}")
            for k in self.positions
        ]

    def _events(self) -> Events:
        rows = []
        last = len(self.positions) - 1
        for day in self._learned():
            for k, want in enumerate(day):
                action = self.actions.index(want)
                for i, stimulus in enumerate(self._history(day[:k])):
                    rows.append((stimulus, action, self.reward if i == last else 0.0))
        return Events.from_rows(rows)

    def _context(self, node: int) -> tuple[str, ...]:
        """The history the path to ``node`` holds, oldest first (``*``: any want there)."""
        back: dict[int, str] = {}
        while node != 1:
            k, _, want = self.tree.stimulus_name(self.tree.stimuli[node - 1]).partition(":")
            back.setdefault(int(k), want)
            node = self.tree.parents[node - 1]
        wants = [back.get(k, ANY) for k in range(max(back, default=0), 0, -1)]
        while wants[1:2] == [START] and wants[0] in (START, ANY):
            wants.pop(0)  # every position before the day's start is the day's start
        return tuple(wants)


def prediction_advice(prediction: Prediction | None, parameters: Parameters) -> dict[str, float]:
    """The advice a prediction gives the network: goal energy for ``DO_<want>``.

    Its weight is the prediction's confidence times φ / γ (:func:`want_advice`).
    """
    if prediction is None:
        return {}
    return want_advice(prediction.want, prediction.confidence, parameters)


def want_advice(want: str | None, confidence: float, parameters: Parameters) -> dict[str, float]:
    """The advice a predicted ``want`` gives the network: goal energy for ``DO_<want>``.

    Its weight is ``confidence`` times φ / γ, so that a sure prediction gives each behavior
    that adds DO_<want> alone as much energy (γ · φ / γ = φ) as one true precondition does;
    at the weight of a goal (1), the advice weighed a tenth of that at the thesis' φ = 0.1
    and γ = 0.01, and barely moved the selection. Nothing predicted, or a confidence of 0,
    gives no advice.
    """
    if want is None or not confidence:
        return {}
    return {done(want): confidence * parameters.phi / parameters.gamma}
