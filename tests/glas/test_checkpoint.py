"""Checkpoints are checked whole before anything is restored; errors name the file and field."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
from triune.errors import FileFormatError
from triune.glas import AgentConfig, OnlineAgent


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    agent = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=60, first_nodes=(2, 3)))
    agent.run(events=120)
    path = tmp_path_factory.mktemp("checkpoint") / "saved.json"
    agent.checkpoint(path)
    return dict(json.loads(path.read_text()))


DELETE = object()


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
        ("memories.tree.version", -3, "memories.tree.version: -3 is less than the minimum of 0"),
        ("builder.seen", DELETE, "builder: 'seen' is missing"),
        ("selector.trees_seen", "two", "selector.trees_seen: 'two' is not of type 'integer'"),
        ("version", 2, "checkpoint format version 2 is not known (this triune reads version 1)"),
        ("version", -1, "checkpoint format version -1 is not known"),
        ("format", "other", "not a checkpoint of triune's on-line GLAS"),
        ("selector.node", 99, "selector.node: 99 is not a node of the tree in use"),
        (
            "memories.stimulus.info",
            9,
            "memories.stimulus.info: stimulus code 9 is out of range 0..6",
        ),
        ("builder.seen.reward", 10**6, "builder.seen.reward: 1000000 is ahead of memories.reward"),
        ("learner.learned_at", 500, "learner.learned_at: 500 is beyond the 120 events"),
        ("link.env.current.code", 77, "link: the environment cannot take this state"),
        ("extra", 1, "the checkpoint: 'extra': not a checkpoint field"),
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
