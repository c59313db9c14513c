"""On-line GLAS in a mind: the codelet loop, learning from scratch, checkpoints, real time."""

from __future__ import annotations

import dataclasses
import threading
import time
from pathlib import Path

import gymnasium as gym
import pytest

import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
from triune.core import Event
from triune.envs import OneTwoAXEnv
from triune.errors import ValidationError
from triune.glas import (
    PUBLISHED,
    RESETTING,
    AgentConfig,
    EpsilonGreedy,
    OnlineAgent,
    SolutionTree,
    TreeLearned,
    Walker,
    walk,
)


def agent(
    seed: int = 0,
    every: int = 100,
    exploration: EpsilonGreedy | None = None,
    first_nodes: tuple[int, ...] = tuple(range(2, 10)),
) -> OnlineAgent:
    config = AgentConfig(
        seed=seed, every=every, exploration=exploration or EpsilonGreedy(), first_nodes=first_nodes
    )
    return OnlineAgent(OneTwoAXEnv("thesis", episode_length=10**9), config)


def test_events_match_the_environment_one_for_one() -> None:
    a = agent(seed=3, every=50)
    a.run(events=120)
    sequence = a.mind.memory("sequence").info
    assert len(sequence) == 120
    log = list(a.link.log)[:120]
    assert sequence == [(e["stimulus"], e["action"], e["reward"]) for e in log]
    # An independent environment with the same seed, given the same actions, agrees.
    env = OneTwoAXEnv("thesis", episode_length=10**9)
    observation, _ = env.reset(seed=3)
    for s, action, reward in sequence:
        assert observation == s
        observation, r, *_ = env.step(action)
        assert r == reward


def test_the_learner_fires_exactly_every_n_e_events() -> None:
    a = agent(seed=1, every=40)
    learned: list[Event] = []
    a.mind.events.subscribe(learned.append, kinds=[TreeLearned])
    a.run(events=200)
    assert [i.events for i in a.iterations] == [40, 80, 120, 160, 200]
    assert [e.iteration for e in learned if isinstance(e, TreeLearned)] == a.iterations
    # an event is complete a cycle after its stimulus, so the 40th comes in cycle 41
    assert learned[0].step == 41
    assert a.mind.memory("tree").version == 5
    assert [i.iteration for i in a.iterations] == [1, 2, 3, 4, 5]


def test_the_selector_uses_a_new_tree_from_the_next_step_on() -> None:
    a = agent(seed=2, every=30, exploration=EpsilonGreedy(0.0, 1.0, 0.0))  # always greedy
    while len(a.iterations) < 2:
        a.step()
    tree = a.tree
    assert isinstance(tree, SolutionTree) and a.iterations[-1].tree == tree
    history = list(a.selector.history)
    a.step()  # the next stimulus is answered by the new tree, caught up on the history
    stimulus = a.selector.history[-1]
    expected = walk(tree, [*history, stimulus]).actions[-1]
    assert a.mind.memory("action").info == expected == a.selector.last_greedy


def test_from_scratch_the_agent_reaches_95_percent_within_10_iterations() -> None:
    """Seed 0 (the first we tried; the benchmark shows that most seeds do the same)."""
    a = agent(seed=0)
    iterations = list(a.iterate(10))
    assert iterations[-1].accuracy is not None and iterations[-1].accuracy >= 0.95
    assert iterations[-1].target_accuracy == 1.0
    assert iterations[0].exploration == 1.0 and iterations[1].exploration == pytest.approx(0.7)
    rising = [i.normalized_fitness for i in iterations]
    assert rising[-1] > rising[0]


def test_a_resumed_run_continues_exactly(tmp_path: Path) -> None:
    straight = agent(seed=5, every=50)
    straight.run(events=250)
    first = agent(seed=5, every=50)
    first.run(events=120)
    first.checkpoint(tmp_path / "agent.json")
    second = OnlineAgent.resume(
        tmp_path / "agent.json", env=OneTwoAXEnv("thesis", episode_length=10**9)
    )
    second.run(events=250)
    assert second.mind.memory("sequence").info == straight.mind.memory("sequence").info
    assert [i.to_json() for i in second.iterations] == [i.to_json() for i in straight.iterations]
    assert second.mind.snapshot()["memories"] == straight.mind.snapshot()["memories"]


def test_an_agent_learns_and_acts_with_its_walk_and_keeps_it_in_checkpoints(
    tmp_path: Path,
) -> None:
    config = AgentConfig(seed=3, every=50, profile=RESETTING)
    straight = OnlineAgent("triune/OneTwoAX-v0", config, generator="standard")
    straight.run(events=200)
    tree = straight.tree
    assert tree is not None
    stimuli, correct, _ = straight.evaluation_stream()
    resetting = walk(tree, stimuli, RESETTING).actions
    assert resetting != walk(tree, stimuli, PUBLISHED).actions  # the walks part on this stream
    hits = sum(a == c for a, c in zip(resetting, correct, strict=True))
    assert straight.accuracy(tree) == hits / len(stimuli)
    walker = Walker(tree, straight.link.n_stimuli, straight.selector.profile)
    assert [walker.step(s) for s in stimuli] == resetting
    first = OnlineAgent("triune/OneTwoAX-v0", config, generator="standard")
    first.run(events=120)
    first.checkpoint(tmp_path / "agent.json")
    second = OnlineAgent.resume(tmp_path / "agent.json")
    assert second.config.profile == RESETTING
    second.run(events=200)
    assert [i.to_json() for i in second.iterations] == [i.to_json() for i in straight.iterations]


def test_checkpoints_by_environment_id_and_bad_files(tmp_path: Path) -> None:
    a = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=30), generator="standard")
    a.run(events=40)
    a.checkpoint(tmp_path / "a.json")
    b = OnlineAgent.resume(tmp_path / "a.json")
    b.run(events=80)
    a.run(events=80)
    assert b.mind.memory("sequence").info == a.mind.memory("sequence").info
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(Exception, match="not a checkpoint"):
        OnlineAgent.resume(tmp_path / "bad.json")


def triune_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name.startswith("triune:")]


def test_in_real_time_the_agent_acts_while_the_learner_learns() -> None:
    a = agent(seed=0, every=60, first_nodes=(6, 7, 8))
    with a.running():
        deadline = time.monotonic() + 20
        while a.learner._job is None and time.monotonic() < deadline:
            time.sleep(0.005)
        job = a.learner._job
        assert job is not None, "the learner never started"
        steps = a.link.steps
        while not job[0].done() and a.link.steps < steps + 20 and time.monotonic() < deadline:
            time.sleep(0.005)
        assert a.link.steps >= steps + 20, "the agent stopped acting while the learner learned"
        deadline = time.monotonic() + 20
        while not a.iterations and time.monotonic() < deadline:
            time.sleep(0.01)
    assert a.iterations and triune_threads() == []
    assert a.mind.errors == ()


def test_any_discrete_gymnasium_environment_works() -> None:
    env = gym.make("FrozenLake-v1", is_slippery=False)
    a = OnlineAgent(env, AgentConfig(seed=0, every=25, first_nodes=(2, 3)))
    a.run(events=60)
    assert [i.events for i in a.iterations] == [25, 50]
    assert a.iterations[0].accuracy is None  # FrozenLake gives no correct action
    assert a.tree is not None and a.tree.n_stimuli == 16


def test_exploration_and_settings_are_checked() -> None:
    policy = EpsilonGreedy(1.0, 0.5, 0.1)
    assert [policy.rate(i) for i in range(5)] == [1.0, 0.5, 0.25, 0.125, 0.1]
    with pytest.raises(ValidationError, match="decay must be in"):
        EpsilonGreedy(decay=1.5)
    with pytest.raises(ValidationError, match=r"every \(N_e\) must be a whole number >= 1"):
        agent(every=0)
    with pytest.raises(ValidationError, match="first_nodes must be a whole number >= 1, got 0"):
        AgentConfig(first_nodes=(2, 0))
    with pytest.raises(ValidationError, match=r"exploration must be an EpsilonGreedy, got 0\.5"):
        AgentConfig(exploration=0.5)  # type: ignore[arg-type]
    config = AgentConfig(seed=1, first_nodes=[2, 3])  # type: ignore[arg-type]
    assert config.first_nodes == (2, 3)
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.every = 5  # type: ignore[misc]
    assert dataclasses.replace(config, every=5).every == 5 and config.every == 100
    with pytest.raises(ValidationError, match="discrete observations"):
        OnlineAgent(gym.make("CartPole-v1"))


def test_the_walker_follows_the_tree() -> None:
    tree = SolutionTree([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])
    walker = Walker(tree, 7)
    stimuli = [1, 4, 3, 5, 2, 6, 4, 6]
    assert [walker.step(s) for s in stimuli] == walk(tree, stimuli).actions


def test_the_environment_log_keeps_only_the_recent_steps() -> None:
    from triune.glas import EnvironmentLink

    link = EnvironmentLink(OneTwoAXEnv("thesis", episode_length=10**9), seed=0, keep=5)
    link.start()
    for _ in range(12):
        link.act(1)
    assert link.steps == 12 and len(link.log) == 5
