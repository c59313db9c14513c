"""Checkpoints are checked whole before anything is restored; errors name the file and field."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
from triune.errors import FileFormatError
from triune.glas import PUBLISHED, AgentConfig, OnlineAgent


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    agent = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=60, first_nodes=(2, 3)))
    agent.run(events=120)
    path = tmp_path_factory.mktemp("checkpoint") / "saved.json"
    agent.checkpoint(path)
    return dict(json.loads(path.read_text()))


DELETE = object()
SELECTOR = "mind.codelets.action_selection.state"
BUILDER = "mind.codelets.sequence_builder.state"
VERSION_1 = Path(__file__).parent / "data" / "checkpoint-version-1.json"
"""Written by triune before minds saved their own state: 120 events, two trees (seed 0,
every 60, first nodes 2 and 3)."""


def change(data: dict[str, Any], place: str, value: Any) -> None:
    *parents, last = place.split(".")
    for key in parents:
        data = data[key]
    if value is DELETE:
        del data[last]
    else:
        data[last] = value


@pytest.mark.parametrize(
    ("place", "value", "message"),
    [
        (
            "mind.memories.tree.version",
            -3,
            "mind.memories.tree.version: -3 is less than the minimum of 0",
        ),
        (f"{BUILDER}.seen", DELETE, f"{BUILDER}: 'seen' is missing"),
        (f"{SELECTOR}.trees_seen", "two", f"{SELECTOR}.trees_seen: 'two' is not of type 'integer'"),
        (
            "version",
            3,
            "checkpoint format version 3 is not known (this triune reads versions 1, 2)",
        ),
        ("version", -1, "checkpoint format version -1 is not known"),
        ("format", "other", "not a checkpoint of triune's on-line GLAS"),
        (f"{SELECTOR}.node", 99, f"{SELECTOR}.node: 99 is not a node of the tree in use"),
        (
            "mind.memories.stimulus.info",
            9,
            "mind.memories.stimulus.info: stimulus code 9 is out of range 0..6",
        ),
        (
            f"{BUILDER}.seen.reward",
            10**6,
            f"{BUILDER}.seen.reward: 1000000 is ahead of memories.reward",
        ),
        (
            "mind.codelets.learner.state.learned_at",
            500,
            "mind.codelets.learner.state.learned_at: 500 is beyond the 120 events",
        ),
        ("mind.codelets.sensor.state.x", 1, "mind.codelets.sensor.state: 'x': not a checkpoint"),
        ("mind.codelets.learner.rng.bit_generator", "MT", "learner.rng.bit_generator: 'MT'"),
        ("link.env.current.code", 77, "link: the environment cannot take this state"),
        ("extra", 1, "the checkpoint: 'extra': not a checkpoint field"),
        ("config.profile", "greedy", "config.profile: 'greedy' is not one of"),
    ],
)
def test_a_bad_checkpoint_is_named_before_anything_is_restored(
    saved: dict[str, Any], tmp_path: Path, place: str, value: Any, message: str
) -> None:
    data = json.loads(json.dumps(saved))
    change(data, place, value)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError) as info:
        OnlineAgent.resume(path)
    assert str(info.value).startswith(f"{path}: ") and message in str(info.value)


def test_a_good_checkpoint_resumes_exactly(saved: dict[str, Any], tmp_path: Path) -> None:
    path = tmp_path / "good.json"
    path.write_text(json.dumps(saved))
    agent = OnlineAgent.resume(path)
    assert agent.events == 120 and len(agent.iterations) == 2


def test_a_checkpoint_of_the_first_version_resumes_exactly() -> None:
    config = AgentConfig(seed=0, every=60, first_nodes=(2, 3))
    straight = OnlineAgent("triune/OneTwoAX-v0", config)
    straight.run(events=200)
    resumed = OnlineAgent.resume(VERSION_1)
    assert resumed.events == 120 and resumed.mind.step_count > 120
    assert resumed.config.profile == PUBLISHED  # the file names none: it was the only walk
    resumed.run(events=200)
    assert resumed.mind.memory("sequence").info == straight.mind.memory("sequence").info
    assert [i.to_json() for i in resumed.iterations] == [i.to_json() for i in straight.iterations]
    # The release that wrote the file, run on from it, learned these three trees.
    fitness = [-0.1553030303030303, -0.032989690721649485, 0.03476946334089191]
    assert [i.normalized_fitness for i in resumed.iterations] == fitness


@pytest.mark.parametrize(
    ("place", "value", "message"),
    [
        ("memories.tree.version", -3, "memories.tree.version: -3 is less than the minimum of 0"),
        ("selector.node", 99, "selector.node: 99 is not a node of the tree in use"),
        ("builder.seen.reward", 10**6, "builder.seen.reward: 1000000 is ahead of memories.reward"),
    ],
)
def test_a_bad_checkpoint_of_the_first_version_is_named_in_its_own_fields(
    tmp_path: Path, place: str, value: Any, message: str
) -> None:
    data = json.loads(VERSION_1.read_text())
    change(data, place, value)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError, match=message):
        OnlineAgent.resume(path)
