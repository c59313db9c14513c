"""Learners on episodic tasks scored by their own rewards (popgym's, for example).

Each learner plays ``episodes`` episodes of a Gymnasium task from one seed, its observations
numbered by :class:`~triune.envs.discrete.DiscreteObservations` (the first of each episode
marked), and the score is the task's own: the mean episode return over the last
:data:`SCORED` episodes (popgym's returns lie in [-1, 1]). Learners: on-line GLAS (default
settings, learning from the reward), the same with the resetting walk, an LSTM trained from
the reward (REINFORCE), and a uniformly random policy as the floor.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from triune.errors import ValidationError

if TYPE_CHECKING:
    from triune.glas import WalkProfile

SCORED = 10
"""The last episodes whose mean return is the score."""

EpisodicLearner = Literal["GLAS", "GLAS, resetting walk", "LSTM (reward)", "random"]
EPISODIC_LEARNERS: tuple[EpisodicLearner, ...] = (
    "GLAS",
    "GLAS, resetting walk",
    "LSTM (reward)",
    "random",
)


@dataclass(frozen=True)
class EpisodesResult:
    """One learner, one task, one seed.

    Attributes:
        learner: Its name.
        task: The Gymnasium id.
        seed: The seed of the task and the learner.
        returns: Each episode's return, in order.
        seconds: Wall time.
        nodes: The nodes of GLAS' tree at the end (``None`` for the others).
    """

    learner: str
    task: str
    seed: int
    returns: list[float] = field(default_factory=list)
    seconds: float = 0.0
    nodes: int | None = None

    @property
    def score(self) -> float:
        """The mean return of the last :data:`SCORED` episodes."""
        tail = self.returns[-SCORED:]
        return float(np.mean(tail)) if tail else float("nan")

    def to_json(self) -> dict[str, Any]:
        """As JSON data, with the score."""
        return {**vars(self), "score": self.score}


def make_task(task: str) -> Any:
    """The task ``task`` (a Gymnasium id), observations numbered, first of each episode marked."""
    import gymnasium as gym

    from triune.envs.discrete import DiscreteObservations

    if task.startswith("popgym-"):
        import popgym  # noqa: F401  # registers its ids

        # CountRecall hands out one info object step after step, which Gymnasium's passive
        # checker warns of on every run; the info is not read here.
        return DiscreteObservations(gym.make(task, disable_env_checker=True))
    return DiscreteObservations(gym.make(task))


def run_episodes(learner: EpisodicLearner, task: str, seed: int, episodes: int) -> EpisodesResult:
    """``learner`` for ``episodes`` episodes of ``task`` from ``seed``."""
    if episodes < 1:
        raise ValidationError(f"episodes must be >= 1, got {episodes}")
    start = time.perf_counter()
    walks = _glas_walks()
    if learner in walks:
        returns, nodes = _glas(task, seed, episodes, walks[learner])
        return EpisodesResult(learner, task, seed, returns, time.perf_counter() - start, nodes)
    if learner not in EPISODIC_LEARNERS:
        raise ValidationError(
            f"learner must be one of {', '.join(EPISODIC_LEARNERS)}, got {learner!r}"
        )
    env = make_task(task)
    n_stimuli, n_actions = int(env.observation_space.n), int(env.action_space.n)
    if learner == "random":
        rng = np.random.default_rng(seed)

        def uniformly(_stimulus: int) -> int:
            return int(rng.integers(0, n_actions))

        returns = _play(env, seed, episodes, uniformly, None)
    else:
        from triune.baselines.reinforce import ReinforceLSTM

        policy = ReinforceLSTM(n_stimuli, n_actions, seed)
        returns = _play(env, seed, episodes, lambda s: policy.act(s)[0], policy)
    return EpisodesResult(learner, task, seed, returns, time.perf_counter() - start)


def _play(env: Any, seed: int, episodes: int, choose: Any, policy: Any) -> list[float]:
    returns = []
    observation, _ = env.reset(seed=seed)
    for _ in range(episodes):
        if policy is not None:
            policy.begin_episode()
        total, done = 0.0, False
        while not done:
            observation, reward, terminated, truncated, _ = env.step(choose(int(observation)))
            total += float(reward)
            if policy is not None:
                policy.observe(float(reward))
            done = terminated or truncated
        if policy is not None:
            policy.end_episode()
        returns.append(total)
        observation, _ = env.reset()
    return returns


def _glas_walks() -> dict[str, WalkProfile]:
    """The on-line GLAS learners, by name: the walk each learns and acts with."""
    from triune.glas import PUBLISHED, RESETTING

    return {"GLAS": PUBLISHED, "GLAS, resetting walk": RESETTING}


def _glas(
    task: str, seed: int, episodes: int, profile: WalkProfile
) -> tuple[list[float], int | None]:
    from gymnasium.wrappers import RecordEpisodeStatistics

    from triune.core import Event
    from triune.glas import AgentConfig, EnvironmentStepped, OnlineAgent

    agent = OnlineAgent(
        RecordEpisodeStatistics(make_task(task)), AgentConfig(seed=seed, profile=profile)
    )
    returns: list[float] = []

    def stepped(event: Event) -> None:
        assert isinstance(event, EnvironmentStepped)
        if "episode" in event.info:
            returns.append(float(event.info["episode"]["r"]))

    agent.mind.events.subscribe(stepped, kinds=[EnvironmentStepped])
    while len(returns) < episodes:
        agent.step()
    tree = agent.tree
    return returns[:episodes], None if tree is None else tree.n
