"""On-line GLAS in a mind (thesis chapter 6, Figure 6.1, Algorithms 4–6).

Five codelets share the memory objects ``stimulus``, ``reward``, ``action``,
``sequence`` and ``tree``:

- body interface: :class:`Sensor` writes the stimulus (and the reward of the
  previous action) from the environment; :class:`Actuator` sends the action to it;
- central executive: :class:`ActionSelection` answers each stimulus with its
  current tree (exploring now and then) and picks up a new tree as soon as one
  is written; :class:`SequenceBuilder` bundles stimulus, action and reward into
  an event each time all three are new; :class:`LearnerCodelet` learns a new
  tree every ``every`` new events (N_e, 100 by default) from all the events so far.

A stepped cycle runs them in that order: sense, select, act, bundle, learn. The
reward of the action of cycle t is sensed at cycle t + 1, so an event is
complete one cycle after its stimulus. In real-time mode the learner learns in a
worker thread, and the agent keeps acting with its current tree meanwhile.

Any Gymnasium environment with discrete observations and actions will do; the
greedy accuracy and the criterion need ``info["correct_action"]`` (the 1-2-AX
environment gives it).
"""

from __future__ import annotations

import copy
import json
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from triune._files import write_whole
from triune._jsonable import to_jsonable
from triune._limits import clip
from triune.core import Codelet, Group, MemoryObject, Mind, Reading
from triune.errors import FileFormatError, StateError, ValidationError
from triune.glas._checkpoint import FORMAT as CHECKPOINT_FORMAT
from triune.glas._checkpoint import MEMORIES, check_consistency, read_checkpoint
from triune.glas._events import Events
from triune.glas._incremental import IncrementalLearner, LearningStep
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

    def __init__(self, tree: SolutionTree, n_stimuli: int) -> None:
        tables = compile_tables(np.asarray([tree.parents]), np.asarray([tree.stimuli]), n_stimuli)
        self.next = tables.next[0].astype(np.intp).tolist()
        self.answer = tables.answer[0].astype(np.intp).tolist()
        self.actions = list(tree.actions)
        self.node = 0

    def step(self, stimulus: int) -> int:
        """Answer ``stimulus`` and move; returns the action."""
        action = self.actions[self.answer[self.node][stimulus]]
        self.node = self.next[self.node][stimulus]
        return int(action)


LOG_KEEP = 100_000
"""How many recent steps the on-line agent's environment log keeps by default."""


class EnvironmentLink:
    """The body interface's hold on a Gymnasium environment with discrete spaces.

    The actuator's action steps the environment; the result waits here until the
    sensor takes it. An episode that ends is followed at once by a new one.
    """

    def __init__(self, env: Any, seed: int, keep: int = LOG_KEEP) -> None:
        from gymnasium import spaces

        if not isinstance(env.observation_space, spaces.Discrete) or not isinstance(
            env.action_space, spaces.Discrete
        ):
            raise ValidationError(
                "on-line GLAS needs an environment with discrete observations and actions, "
                f"got {env.observation_space} and {env.action_space}"
            )
        self.env = env
        self.seed = seed
        self.n_stimuli = int(env.observation_space.n)
        self.n_actions = int(env.action_space.n)
        self.started = False
        self.pending: tuple[int, float] | None = None
        self.observation: int | None = None
        self.steps = 0
        self.log: deque[dict[str, Any]] = deque(maxlen=keep)
        """One entry per recent step (at most ``keep``; :attr:`steps` counts them all): the
        stimulus answered, the action, the reward, and ``info``."""
        self._lock = threading.Lock()

    def start(self) -> int:
        """Reset the environment (seeded) and return the first observation."""
        with self._lock:
            observation, _ = self.env.reset(seed=self.seed)
            self.started = True
            self.observation = int(observation)
            return self.observation

    def act(self, action: int, greedy: int | None = None) -> None:
        """Step the environment with ``action``; keep the result for the sensor."""
        with self._lock:
            if self.observation is None:
                raise StateError("the environment link was not started")
            answered = self.observation
            observation, reward, terminated, truncated, info = self.env.step(action)
            if terminated or truncated:
                observation, _ = self.env.reset()
            self.steps += 1
            self.log.append(
                {
                    "stimulus": answered,
                    "action": int(action),
                    "greedy": greedy,
                    "reward": float(reward),
                    "info": dict(info),
                }
            )
            self.observation = int(observation)
            self.pending = (int(observation), float(reward))

    def take(self) -> tuple[int, float] | None:
        """The (next observation, reward) of the last step, once."""
        with self._lock:
            pending, self.pending = self.pending, None
            return pending

    def state(self) -> dict[str, Any]:
        """The link and its environment as JSON data (the environment needs ``get_state()``)."""
        getter = getattr(self.env.unwrapped, "get_state", None)
        if getter is None:
            raise StateError(
                f"{type(self.env.unwrapped).__name__} cannot be checkpointed: it has no get_state()"
            )
        return {
            "env": getter(),
            "np_random": to_jsonable(self.env.unwrapped.np_random.bit_generator.state),
            "started": self.started,
            "pending": self.pending,
            "observation": self.observation,
            "steps": self.steps,
            "log": list(self.log),
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state` (the environment must have ``set_state()``)."""
        self.env.reset(seed=self.seed)  # through the wrappers, which keep their own bookkeeping
        env = self.env.unwrapped
        env.np_random.bit_generator.state = state["np_random"]
        env.set_state(state["env"])
        self.started = bool(state["started"])
        self.pending = (
            None
            if state["pending"] is None
            else (int(state["pending"][0]), float(state["pending"][1]))
        )
        self.observation = state["observation"]
        self.steps = int(state["steps"])
        self.log = deque(state["log"], maxlen=self.log.maxlen)


class Sensor(Codelet):
    """Body interface: writes the reward of the last action, then the new stimulus."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, link: EnvironmentLink, period: float = 0.0005) -> None:
        super().__init__("sensor", outputs=["reward", "stimulus"], period=period)
        self.link = link

    def proc(self) -> None:
        """Sense: the first observation, or the result of the last step."""
        if not self.link.started:
            self.write("stimulus", self.link.start())
            return
        result = self.link.take()
        if result is not None:
            observation, reward = result
            self.write("reward", reward)
            self.write("stimulus", observation)


class Actuator(Codelet):
    """Body interface: sends each new action to the environment."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, link: EnvironmentLink, selector: ActionSelection) -> None:
        super().__init__("actuator", inputs=["action"], on_change=True, period=0.0)
        self.link = link
        self.selector = selector
        self.sent = 0

    def proc(self) -> None:
        """Act, once per action written."""
        action = self.input("action")
        if action.version > self.sent:
            self.sent = action.version
            self.link.act(int(action.info), self.selector.last_greedy)


class ActionSelection(Codelet):
    """Central executive (Algorithm 4): answers each stimulus with the current tree, exploring."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self, n_stimuli: int, n_actions: int, exploration: EpsilonGreedy) -> None:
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
        self.walker = Walker(SolutionTree([0], [0], [0]), n_stimuli)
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
            self.walker = Walker(tree_memory.info, self.n_stimuli)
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
        """For checkpoints."""
        return {
            "rng": self.rng.bit_generator.state,
            "history": self.history,
            "trees_seen": self.trees_seen,
            "stimuli_seen": self.stimuli_seen,
            "last_greedy": self.last_greedy,
            "node": self.walker.node,
        }

    def restore(self, state: dict[str, Any], tree: SolutionTree | None) -> None:
        """Take back a state of :meth:`state`; ``tree`` is the tree in use."""
        self.rng.bit_generator.state = state["rng"]
        self.history = list(state["history"])
        self.trees_seen = int(state["trees_seen"])
        self.stimuli_seen = int(state["stimuli_seen"])
        self.last_greedy = state["last_greedy"]
        self.walker = Walker(tree or SolutionTree([0], [0], [0]), self.n_stimuli)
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
        """For checkpoints."""
        return {
            "seen": self.seen,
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
        self.iterations.append(
            Iteration(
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
        )
        self.write("tree", step.tree, evaluation=step.normalized_fitness)

    def close(self) -> None:
        """Finish a background job (if any) and stop the worker thread."""
        executor, self._executor = self._executor, None
        if executor is not None:
            executor.shutdown(wait=True, cancel_futures=True)
        self._job = None

    def state(self) -> dict[str, Any]:
        """For checkpoints (stepped mode only: no background job may be running)."""
        if self._job is not None:
            raise StateError("a learning job is running; checkpoint in stepped mode")
        return {
            "rng": self.rng.bit_generator.state,
            "learned_at": self.learned_at,
            "previous": None if self.previous is None else self.previous.to_json(),
            "iterations": [
                {**to_jsonable(vars(i)), "tree": i.tree.to_json()}  # type: ignore[dict-item]
                for i in self.iterations
            ],
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.rng.bit_generator.state = state["rng"]
        self.learned_at = int(state["learned_at"])
        self.previous = (
            None if state["previous"] is None else SolutionTree.from_json(state["previous"])
        )
        self.iterations = [
            Iteration(**{**i, "tree": SolutionTree.from_json(i["tree"])})
            for i in state["iterations"]
        ]


@dataclass
class AgentConfig:
    """What builds an agent, as saved in checkpoints.

    Attributes:
        seed: Seeds the mind (exploration, learning) and the environment.
        every: N_e, new events per learning iteration.
        exploration: The exploration policy.
        evaluation_stimuli: Stimuli of the fresh stream the greedy accuracy is measured on.
        first_nodes: N swept by the first learning iteration.
    """

    seed: int = 0
    every: int = 100
    exploration: EpsilonGreedy = field(default_factory=EpsilonGreedy)
    evaluation_stimuli: int = 1000
    first_nodes: tuple[int, ...] = tuple(range(2, 10))

    def to_json(self) -> dict[str, Any]:
        """As JSON data."""
        return {
            "seed": self.seed,
            "every": self.every,
            "exploration": vars(self.exploration),
            "evaluation_stimuli": self.evaluation_stimuli,
            "first_nodes": list(self.first_nodes),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> AgentConfig:
        """From :meth:`to_json`'s data."""
        return cls(
            data["seed"],
            data["every"],
            EpsilonGreedy(**data["exploration"]),
            data["evaluation_stimuli"],
            tuple(data["first_nodes"]),
        )


class OnlineAgent:
    """A mind that learns a task by acting in it: the codelets of Figure 6.1 around an environment.

    Args:
        env: A Gymnasium environment with discrete spaces, or the id of one
            (``"triune/OneTwoAX-v0"``).
        config: Seed, N_e, exploration and evaluation settings.
        stimulus_names: Names for the trees (defaults to the environment's
            ``stimulus_names``, if it has them).
        action_names: Likewise.
        **env_kwargs: Passed to ``gymnasium.make`` when ``env`` is an id.

    Example:
        >>> import triune.envs
        >>> agent = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=50))
        >>> agent.run(events=100)
        >>> [i.events for i in agent.iterations]
        [50, 100]
    """

    def __init__(
        self,
        env: Any,
        config: AgentConfig | None = None,
        *,
        stimulus_names: tuple[str, ...] | None = None,
        action_names: tuple[str, ...] | None = None,
        **env_kwargs: Any,
    ) -> None:
        import gymnasium as gym

        self.config = config or AgentConfig()
        self.env_id = env if isinstance(env, str) else None
        self.env_kwargs = env_kwargs
        self.env = gym.make(env, **env_kwargs) if isinstance(env, str) else env
        self.link = EnvironmentLink(self.env, self.config.seed)
        unwrapped = self.env.unwrapped
        names = stimulus_names or getattr(unwrapped, "stimulus_names", None)
        actions = action_names or getattr(unwrapped, "action_names", None)
        self.learner_core = IncrementalLearner(
            self.link.n_stimuli,
            self.link.n_actions,
            "published",
            self.config.first_nodes,
            tuple(names) if names else None,
            tuple(actions) if actions else None,
        )
        self.mind = Mind(seed=self.config.seed)
        for name in MEMORIES:
            initial: Any = [] if name == "sequence" else None
            group = (
                Group.BODY_INTERFACE if name in ("stimulus", "reward") else Group.CENTRAL_EXECUTIVE
            )
            self.mind.create_memory_object(name, initial, group=group)
        self.selector = ActionSelection(
            self.link.n_stimuli, self.link.n_actions, self.config.exploration
        )
        self.builder = SequenceBuilder()
        self.learner = LearnerCodelet(
            self.learner_core,
            self.config.every,
            self.selector,
            self.accuracies if self._has_correct_actions() else None,
        )
        self.sensor = Sensor(self.link)
        self.actuator = Actuator(self.link, self.selector)
        for c in (self.sensor, self.selector, self.actuator, self.builder, self.learner):
            self.mind.insert_codelet(c)

    # -- running -------------------------------------------------------------------------------

    @property
    def iterations(self) -> list[Iteration]:
        """Every learning iteration so far."""
        return self.learner.iterations

    @property
    def events(self) -> int:
        """Events bundled so far."""
        return len(self.mind.memory("sequence").info)

    @property
    def tree(self) -> SolutionTree | None:
        """The tree in use (``None`` before the first one)."""
        info = self.mind.memory("tree").info
        return info if isinstance(info, SolutionTree) else None

    def step(self) -> None:
        """One cognitive cycle (stepped mode)."""
        self.mind.step()

    def run(self, events: int | None = None, iterations: int | None = None) -> None:
        """Step until ``events`` events are bundled, or ``iterations`` learning iterations done."""
        if events is None and iterations is None:
            raise ValidationError("on-line GLAS: run(events=...) or run(iterations=...)")
        while (events is None or self.events < events) and (
            iterations is None or len(self.iterations) < iterations
        ):
            self.step()

    def iterate(self, iterations: int) -> Iterator[Iteration]:
        """Step, yielding each learning iteration as it happens."""
        while len(self.iterations) < iterations:
            before = len(self.iterations)
            self.step()
            yield from self.iterations[before:]

    @contextmanager
    def running(self) -> Iterator[OnlineAgent]:
        """Real-time mode: every codelet in its thread, the learner learning in a worker."""
        self.learner.background = True
        self.mind.start()
        try:
            yield self
        finally:
            try:
                self.mind.stop()
            finally:
                self.learner.close()
                self.learner.background = False

    # -- measuring -------------------------------------------------------------------------------

    def _has_correct_actions(self) -> bool:
        probe = copy.deepcopy(self.env)
        probe.reset(seed=0)
        _, _, _, _, info = probe.step(0)
        return "correct_action" in info

    def evaluation_stream(self) -> tuple[list[int], list[int], list[bool]]:
        """A fresh stream (its own seed), its correct actions and its targets; always the same."""
        probe = copy.deepcopy(self.env)
        observation, _ = probe.reset(seed=self.config.seed + 1_000_003)
        stimuli: list[int] = []
        correct: list[int] = []
        targets: list[bool] = []
        while len(stimuli) < self.config.evaluation_stimuli:
            stimuli.append(int(observation))
            observation, _, terminated, truncated, info = probe.step(0)
            correct.append(int(info["correct_action"]))
            targets.append(bool(info.get("target", False)))
            if terminated or truncated:
                observation, _ = probe.reset()
        return stimuli, correct, targets

    def accuracies(self, tree: SolutionTree) -> tuple[float, float | None]:
        """The greedy accuracy of ``tree`` on the evaluation stream, overall and on targets."""
        if not hasattr(self, "_evaluation"):
            self._evaluation = self.evaluation_stream()
        stimuli, correct, targets = self._evaluation
        walker = Walker(tree, self.link.n_stimuli)
        hits = [walker.step(s) == c for s, c in zip(stimuli, correct, strict=True)]
        on_targets = [h for h, t in zip(hits, targets, strict=True) if t]
        return sum(hits) / len(hits), (sum(on_targets) / len(on_targets) if on_targets else None)

    def accuracy(self, tree: SolutionTree) -> float:
        """The share of the evaluation stream ``tree`` answers correctly when acting greedily."""
        return self.accuracies(tree)[0]

    # -- checkpoints -----------------------------------------------------------------------------

    def checkpoint(self, path: str | Path) -> None:
        """Save everything a stepped run needs to continue exactly (written whole or not at all)."""
        if self.mind.is_running:
            raise StateError("stop the agent before taking a checkpoint")
        memories = {}
        for name in MEMORIES:
            memory = self.mind.memory(name)
            assert isinstance(memory, MemoryObject)
            info, evaluation, version, timestamp = memory.read()
            if isinstance(info, SolutionTree):
                info = {"tree": info.to_json()}
            memories[name] = {
                "info": to_jsonable(info),
                "evaluation": evaluation,
                "version": version,
                "timestamp": timestamp,
            }
        data = {
            "format": CHECKPOINT_FORMAT,
            "version": 1,
            "env_id": self.env_id,
            "env_kwargs": to_jsonable(self.env_kwargs),
            "config": self.config.to_json(),
            "mind_step": self.mind.step_count,
            "link": to_jsonable(self.link.state()),
            "memories": memories,
            "selector": to_jsonable(self.selector.state()),
            "builder": self.builder.state(),
            "learner": to_jsonable(self.learner.state()),
            "actuator_sent": self.actuator.sent,
        }
        write_whole(path, json.dumps(data) + "\n")

    @classmethod
    def resume(cls, path: str | Path, env: Any = None) -> OnlineAgent:
        """Rebuild an agent from a checkpoint; it continues exactly where it was saved.

        Args:
            path: The checkpoint file.
            env: The environment, when the checkpoint was of an environment object
                rather than an id (it is restored to the saved state).

        Raises:
            FileFormatError: not a checkpoint of triune's on-line GLAS.
        """
        source = str(path)
        data = read_checkpoint(source)
        target = env if env is not None else data["env_id"]
        if target is None:
            raise FileFormatError(f"{path}: the checkpoint names no environment id; pass env=")
        try:
            agent = cls(target, AgentConfig.from_json(data["config"]), **data["env_kwargs"])
        except Exception as exc:
            if type(exc).__module__.startswith("gymnasium") or isinstance(exc, TypeError):
                raise FileFormatError(
                    f"{path}: env_id, env_kwargs: cannot make the environment: {clip(str(exc))}"
                ) from None
            raise
        check_consistency(data, source, agent.link.n_stimuli, agent.link.n_actions)
        try:
            agent.link.restore(data["link"])
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise FileFormatError(
                f"{path}: link: the environment cannot take this state: {clip(str(exc))}"
            ) from None
        for name, saved in data["memories"].items():
            info = saved["info"]
            if name == "tree" and isinstance(info, dict):
                info = SolutionTree.from_json(info["tree"])
            elif name == "sequence":
                info = [tuple(e) for e in info]
            memory = agent.mind.memory(name)
            assert isinstance(memory, MemoryObject)
            memory.restore(Reading(info, saved["evaluation"], saved["version"], saved["timestamp"]))
        agent.selector.restore(data["selector"], agent.tree)
        agent.builder.restore(data["builder"])
        agent.learner.restore(data["learner"])
        agent.actuator.sent = int(data["actuator_sent"])
        agent.mind._step = int(data["mind_step"])
        return agent
