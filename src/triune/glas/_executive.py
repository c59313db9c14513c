"""On-line GLAS's central executive (Algorithms 4–6): selecting actions, bundling events, learning.

:class:`ActionSelection` answers each stimulus with the current tree (exploring now and
then, :class:`EpsilonGreedy`) through a :class:`Walker`; :class:`SequenceBuilder` bundles
stimulus, action and reward into an event each time all three are new;
:class:`LearnerCodelet` learns a new tree every N_e new events from all the events so far.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from triune._jsonable import to_jsonable
from triune.core import Codelet, Event, Group
from triune.errors import StateError, ValidationError
from triune.glas._events import Events
from triune.glas._incremental import IncrementalLearner, LearningStep
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree
from triune.glas._walk import compile_tables


@dataclass(frozen=True)
class EpsilonGreedy:
    """Exploration: with probability ε act at random, otherwise as the tree says.

    ε depends on the learning iteration i (the number of trees learned so far):
    ε_i = max(floor, start · decay^i). Before the first tree (i = 0) the agent
    knows nothing, so the default explores fully (ε = 1); each new tree cuts
    exploration by 30%, down to 2%, which is still enough for the learner to
    see, now and then, what the other actions would have earned.

    Attributes:
        start: ε before the first tree.
        decay: Factor applied per learning iteration.
        floor: The smallest ε.
    """

    start: float = 1.0
    decay: float = 0.7
    floor: float = 0.02

    def __post_init__(self) -> None:
        for name in ("start", "decay", "floor"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ValidationError(f"exploration: {name} must be in [0, 1], got {value!r}")

    def rate(self, iteration: int) -> float:
        """ε at learning iteration ``iteration``."""
        return max(self.floor, self.start * self.decay**iteration)


class Walker:
    """One tree's action selection, one stimulus at a time (its transition table)."""

    def __init__(
        self, tree: SolutionTree, n_stimuli: int, profile: WalkProfile = PUBLISHED
    ) -> None:
        tables = compile_tables(
            np.asarray([tree.parents]), np.asarray([tree.stimuli]), n_stimuli, profile
        )
        self.next = tables.next[0].astype(np.intp).tolist()
        self.answer = tables.answer[0].astype(np.intp).tolist()
        self.actions = list(tree.actions)
        self.node = 0

    def step(self, stimulus: int) -> int:
        """Answer ``stimulus`` and move; returns the action."""
        action = self.actions[self.answer[self.node][stimulus]]
        self.node = self.next[self.node][stimulus]
        return int(action)


class ActionSelection(Codelet):
    """Central executive (Algorithm 4): answers each stimulus with the current tree, exploring."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(
        self,
        n_stimuli: int,
        n_actions: int,
        exploration: EpsilonGreedy,
        profile: WalkProfile = PUBLISHED,
    ) -> None:
        super().__init__(
            "action_selection",
            inputs=["stimulus", "tree"],
            outputs=["action"],
            on_change=True,
            period=0.0,
        )
        self.n_stimuli = n_stimuli
        self.n_actions = n_actions
        self.exploration = exploration
        self.profile = profile
        self.walker = Walker(SolutionTree([0], [0], [0]), n_stimuli, profile)
        self.history: list[int] = []
        self.trees_seen = 0
        self.stimuli_seen = 0
        self.last_greedy: int | None = None

    @property
    def exploration_rate(self) -> float:
        """ε now."""
        return self.exploration.rate(self.trees_seen)

    def proc(self) -> None:
        """Take up a new tree if there is one; answer a new stimulus if there is one."""
        tree_memory = self.input("tree")
        if tree_memory.version > self.trees_seen and tree_memory.info is not None:
            self.trees_seen = tree_memory.version
            self.walker = Walker(tree_memory.info, self.n_stimuli, self.profile)
            for s in self.history:  # catch the new tree up on everything seen so far
                self.walker.step(s)
        stimulus = self.input("stimulus")
        if stimulus.version <= self.stimuli_seen or stimulus.info is None:
            return
        self.stimuli_seen = stimulus.version
        s = int(stimulus.info)
        greedy = self.walker.step(s)
        self.history.append(s)
        explore = self.rng.random() < self.exploration_rate
        action = int(self.rng.integers(0, self.n_actions)) if explore else greedy
        self.last_greedy = greedy
        self.write("action", action)

    def state(self) -> dict[str, Any]:
        """What it keeps of its own between turns (its generator is the mind's to save)."""
        return {
            "history": list(self.history),
            "trees_seen": self.trees_seen,
            "stimuli_seen": self.stimuli_seen,
            "last_greedy": self.last_greedy,
            "node": self.walker.node,
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`, walking the tree its ``tree`` input holds."""
        tree = self.input("tree").info
        self.history = list(state["history"])
        self.trees_seen = int(state["trees_seen"])
        self.stimuli_seen = int(state["stimuli_seen"])
        self.last_greedy = state["last_greedy"]
        self.walker = Walker(tree or SolutionTree([0], [0], [0]), self.n_stimuli, self.profile)
        self.walker.node = int(state["node"])


class SequenceBuilder(Codelet):
    """Central executive (Algorithm 6): one event each time stimulus, action and reward are new."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self) -> None:
        super().__init__(
            "sequence_builder",
            inputs=["stimulus", "action", "reward"],
            outputs=["sequence"],
            on_change=True,
            period=0.0,
        )
        self.seen = {"stimulus": 0, "action": 0, "reward": 0}
        self.pending_stimulus: int | None = None
        self.pending_action: int | None = None

    def proc(self) -> None:
        """Bundle: a new reward closes the pending stimulus and action into an event."""
        memories = {name: self.input(name) for name in self.seen}
        new = {name: m.version > self.seen[name] for name, m in memories.items()}
        for name, m in memories.items():
            self.seen[name] = m.version
        if new["reward"] and self.pending_stimulus is not None and self.pending_action is not None:
            sequence: list[tuple[int, int, float]] = self.read("sequence")
            sequence.append(
                (self.pending_stimulus, self.pending_action, float(memories["reward"].info))
            )
            self.write("sequence", sequence)
            self.pending_stimulus = self.pending_action = None
        if new["stimulus"]:
            self.pending_stimulus = int(memories["stimulus"].info)
            self.pending_action = None
        if new["action"] and self.pending_stimulus is not None:
            self.pending_action = int(memories["action"].info)

    def state(self) -> dict[str, Any]:
        """What it keeps of its own between turns."""
        return {
            "seen": dict(self.seen),
            "pending_stimulus": self.pending_stimulus,
            "pending_action": self.pending_action,
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.seen = dict(state["seen"])
        self.pending_stimulus = state["pending_stimulus"]
        self.pending_action = state["pending_action"]


@dataclass(frozen=True)
class Iteration:
    """One learning iteration of the agent.

    Attributes:
        iteration: Its number, from 1.
        events: Events learned from.
        normalized_fitness: F_i = f_i / S_i (Expressions 6.1, 6.2).
        fitness: f_i.
        nodes: N of the new tree.
        exploration: ε the agent acted with during the events of this iteration.
        accuracy: The new tree's greedy accuracy on a fresh evaluation stream (``None``
            when the environment gives no correct action).
        target_accuracy: The share of the stream's targets (correct action R, when the
            environment says ``info["target"]``) the tree answers correctly; ``None`` without.
        seconds: Time the learning took.
        tree: The new tree.
    """

    iteration: int
    events: int
    normalized_fitness: float
    fitness: float
    nodes: int
    exploration: float
    accuracy: float | None
    target_accuracy: float | None
    seconds: float
    tree: SolutionTree

    def to_json(self) -> dict[str, Any]:
        """As printed by ``triune glas online --json``."""
        return {
            "iteration": self.iteration,
            "events": self.events,
            "normalized_fitness": self.normalized_fitness,
            "nodes": self.nodes,
            "exploration": self.exploration,
            "accuracy": self.accuracy,
            "target_accuracy": self.target_accuracy,
            "tree": self.tree.to_json(),
        }


@dataclass(frozen=True)
class TreeLearned(Event):
    """A learner codelet learned a tree and wrote it (published on its mind's events).

    Attributes:
        iteration: The learning iteration: its events, fitness, accuracy, time and tree.
    """

    kind: ClassVar[str] = "tree_learned"
    iteration: Iteration

    def record(self) -> dict[str, Any]:
        """The iteration as ``triune glas online --json`` prints it, with fitness and time."""
        i = self.iteration
        return {"iteration": {**i.to_json(), "fitness": i.fitness, "seconds": i.seconds}}


class LearnerCodelet(Codelet):
    """Central executive (Algorithm 5): every ``every`` new events, learns a tree from all so far.

    In stepped mode the learning happens inside the codelet's turn; with
    ``background=True`` (real-time mode) it runs in a worker thread and the tree
    is written when it is done.
    """

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(
        self,
        learner: IncrementalLearner,
        every: int,
        selector: ActionSelection,
        evaluate: Callable[[SolutionTree], tuple[float, float | None]] | None = None,
    ) -> None:
        super().__init__(
            "learner", inputs=["sequence"], outputs=["tree"], on_change=True, period=0.01
        )
        if every < 1:
            raise ValidationError(f"on-line GLAS: every (N_e) must be >= 1, got {every}")
        self.learner = learner
        self.every = every
        self.selector = selector
        self.evaluate = evaluate
        self.learned_at = 0
        self.previous: SolutionTree | None = None
        self.iterations: list[Iteration] = []
        self.background = False
        self._executor: ThreadPoolExecutor | None = None
        self._job: tuple[Future[LearningStep], int, float, float] | None = None

    def proc(self) -> None:
        """Publish a finished background job, or start learning when enough events came."""
        if self._job is not None:
            future, count, exploration, started = self._job
            if not future.done():
                return
            self._job = None
            self._publish(future.result(), count, exploration, time.perf_counter() - started)
        sequence: list[tuple[int, int, float]] = self.read("sequence")
        count = len(sequence)
        if count - self.learned_at < self.every:
            return
        events = Events.from_rows(sequence[:count])
        seed = int(self.rng.integers(0, 2**31))
        exploration = self.selector.exploration_rate
        started = time.perf_counter()
        if self.background:
            if self._executor is None:
                self._executor = ThreadPoolExecutor(
                    max_workers=1, thread_name_prefix="triune:learner-worker"
                )
            future = self._executor.submit(self.learner.learn, events, self.previous, seed)
            self._job = (future, count, exploration, started)
            self.learned_at = count
            return
        step = self.learner.learn(events, self.previous, seed)
        self._publish(step, count, exploration, time.perf_counter() - started)

    def _publish(self, step: LearningStep, count: int, exploration: float, seconds: float) -> None:
        self.learned_at = count
        self.previous = step.tree
        accuracy, target_accuracy = (
            self.evaluate(step.tree) if self.evaluate is not None else (None, None)
        )
        iteration = Iteration(
            iteration=len(self.iterations) + 1,
            events=count,
            normalized_fitness=step.normalized_fitness,
            fitness=step.fitness,
            nodes=step.tree.n,
            exploration=exploration,
            accuracy=accuracy,
            target_accuracy=target_accuracy,
            seconds=seconds,
            tree=step.tree,
        )
        self.iterations.append(iteration)
        self.write("tree", step.tree, evaluation=step.normalized_fitness)
        mind = self.mind
        if mind is not None:
            when = None if mind.is_running else mind.step_count
            mind.events.publish(TreeLearned, when, iteration=iteration)

    def close(self) -> None:
        """Finish a background job (if any) and stop the worker thread."""
        executor, self._executor = self._executor, None
        if executor is not None:
            executor.shutdown(wait=True, cancel_futures=True)
        self._job = None

    def state(self) -> dict[str, Any]:
        """What it keeps of its own (stepped mode only: no background job may be running)."""
        if self._job is not None:
            raise StateError("a learning job is running; checkpoint in stepped mode")
        return {
            "learned_at": self.learned_at,
            "previous": None if self.previous is None else self.previous.to_json(),
            "iterations": [
                {**to_jsonable(vars(i)), "tree": i.tree.to_json()}  # type: ignore[dict-item]
                for i in self.iterations
            ],
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.learned_at = int(state["learned_at"])
        self.previous = (
            None if state["previous"] is None else SolutionTree.from_json(state["previous"])
        )
        self.iterations = [
            Iteration(**{**i, "tree": SolutionTree.from_json(i["tree"])})
            for i in state["iterations"]
        ]
