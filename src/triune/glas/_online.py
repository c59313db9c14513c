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
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from triune._checks import whole
from triune._files import write_whole
from triune._jsonable import to_jsonable
from triune._limits import brief, clip
from triune.core import Group, Mind
from triune.errors import FileFormatError, StateError, ValidationError
from triune.glas._body import Actuator, EnvironmentLink, Sensor
from triune.glas._checkpoint import VERSION as CHECKPOINT_VERSION
from triune.glas._checkpoint import check_consistency, read_checkpoint, upgrade_version_1
from triune.glas._checkpoint_schema import FORMAT as CHECKPOINT_FORMAT
from triune.glas._checkpoint_schema import (
    MAX_COUNT,
    MAX_EVALUATION_STIMULI,
    MAX_EVERY,
    MEMORIES,
)
from triune.glas._executive import (
    ActionSelection,
    EpsilonGreedy,
    Iteration,
    LearnerCodelet,
    SequenceBuilder,
    Walker,
)
from triune.glas._incremental import IncrementalLearner
from triune.glas._learn import MAX_NODES
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree


@dataclass(frozen=True)
class AgentConfig:
    """What builds an agent, as saved in checkpoints; checked when made, then frozen.

    Vary one with :func:`dataclasses.replace`.

    Attributes:
        seed: Seeds the mind (exploration, learning) and the environment.
        every: N_e, new events per learning iteration (at most 1,000,000).
        exploration: The exploration policy.
        evaluation_stimuli: Stimuli of the fresh stream the greedy accuracy is measured on
            (at most 1,000,000).
        first_nodes: N swept by the first learning iteration (each from 1 to 64, the
            largest tree the learners search).
        profile: The walk and fitness the trees are learned and acted with:
            :data:`~triune.glas.PUBLISHED` (the thesis' implementation, the default),
            :data:`~triune.glas.RESETTING` (an intermediate node seeing a stimulus none of
            its children holds moves on as an end node does), :data:`~triune.glas.THESIS`,
            or any other :class:`~triune.glas.WalkProfile`.
    """

    seed: int = 0
    every: int = 100
    exploration: EpsilonGreedy = field(default_factory=EpsilonGreedy)
    evaluation_stimuli: int = 1000
    first_nodes: tuple[int, ...] = tuple(range(2, 10))
    profile: WalkProfile = PUBLISHED

    def __post_init__(self) -> None:
        whole(self.seed, "on-line GLAS", "seed", 0, MAX_COUNT)
        whole(self.every, "on-line GLAS", "every (N_e)", 1, MAX_EVERY)
        whole(
            self.evaluation_stimuli, "on-line GLAS", "evaluation_stimuli", 1, MAX_EVALUATION_STIMULI
        )
        if not isinstance(self.exploration, EpsilonGreedy):
            raise ValidationError(
                f"on-line GLAS: exploration must be an EpsilonGreedy, got {brief(self.exploration)}"
            )
        nodes = tuple(self.first_nodes)
        if not 1 <= len(nodes) <= MAX_NODES:
            raise ValidationError(
                f"on-line GLAS: first_nodes must name from 1 to {MAX_NODES} N, got {len(nodes)}"
            )
        for n in nodes:
            whole(n, "on-line GLAS", "first_nodes", 1, MAX_NODES)
        object.__setattr__(self, "first_nodes", nodes)  # a list given becomes a tuple
        if not isinstance(self.profile, WalkProfile):
            raise ValidationError(
                f"on-line GLAS: profile must be a WalkProfile (walk_profile(name) gives a "
                f"shipped one), got {brief(self.profile)}"
            )

    def to_json(self) -> dict[str, Any]:
        """As JSON data."""
        return {
            "seed": self.seed,
            "every": self.every,
            "exploration": vars(self.exploration),
            "evaluation_stimuli": self.evaluation_stimuli,
            "first_nodes": list(self.first_nodes),
            "profile": self.profile.to_json(),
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
            WalkProfile.from_json(data.get("profile", "published"), "checkpoint: config.profile"),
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

    Examples:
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
            self.config.profile,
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
            self.link.n_stimuli, self.link.n_actions, self.config.exploration, self.config.profile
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
        walker = Walker(tree, self.link.n_stimuli, self.config.profile)
        hits = [walker.step(s) == c for s, c in zip(stimuli, correct, strict=True)]
        on_targets = [h for h, t in zip(hits, targets, strict=True) if t]
        return sum(hits) / len(hits), (sum(on_targets) / len(on_targets) if on_targets else None)

    def accuracy(self, tree: SolutionTree) -> float:
        """The share of the evaluation stream ``tree`` answers correctly when acting greedily."""
        return self.accuracies(tree)[0]

    # -- checkpoints -----------------------------------------------------------------------------

    def checkpoint(self, path: str | Path) -> None:
        """Save everything a stepped run needs to continue exactly (written whole or not at all).

        The file holds the configuration, the environment link and the mind's own state.

        Raises:
            StateError: the agent is running in real time.
        """
        if self.mind.is_running:
            raise StateError("stop the agent before taking a checkpoint")
        data = {
            "format": CHECKPOINT_FORMAT,
            "version": CHECKPOINT_VERSION,
            "env_id": self.env_id,
            "env_kwargs": to_jsonable(self.env_kwargs),
            "config": self.config.to_json(),
            "link": to_jsonable(self.link.state()),
            "mind": self.mind.state(),
        }
        write_whole(path, json.dumps(data) + "\n")

    @classmethod
    def resume(cls, path: str | Path, env: Any = None) -> OnlineAgent:
        """Rebuild an agent from a checkpoint; it continues exactly where it was saved.

        Checkpoints of the first version, written before minds saved themselves, load too.

        Args:
            path: The checkpoint file.
            env: The environment, when the checkpoint was of an environment object
                rather than an id (it is restored to the saved state).

        Raises:
            FileFormatError: not a checkpoint of triune's on-line GLAS, or not one that fits
                its environment; the message names the file and the field.
        """
        source = str(path)
        data = read_checkpoint(source)
        target = env if env is not None else data["env_id"]
        if target is None:
            raise FileFormatError(f"{path}: the checkpoint names no environment id; pass env=")
        try:
            agent = cls(target, AgentConfig.from_json(data["config"]), **data["env_kwargs"])
        except Exception as exc:
            # the environment's own refusals (an unknown id, argument or generator) and ours
            # (one that on-line GLAS cannot learn in, as CartPole with its continuous states)
            if type(exc).__module__.startswith("gymnasium") or isinstance(
                exc, TypeError | ValidationError
            ):
                raise FileFormatError(
                    f"{path}: env_id, env_kwargs: cannot make the environment: {clip(str(exc))}"
                ) from None
            raise
        check_consistency(data, source, agent.link.n_stimuli, agent.link.n_actions)
        state = (
            upgrade_version_1(data, agent.mind.state()) if data["version"] == 1 else data["mind"]
        )
        try:
            agent.link.restore(data["link"])
        except StateError as exc:
            raise FileFormatError(f"{path}: env_id: {exc}") from None
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise FileFormatError(
                f"{path}: link: the environment cannot take this state: {clip(str(exc))}"
            ) from None
        try:
            agent.mind.restore(state)
        except ValidationError as exc:
            raise FileFormatError(f"{path}: mind: {exc}") from None
        return agent
