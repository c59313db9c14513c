"""The global workspace: spotlight on the most activated coalition, broadcast to all."""

from __future__ import annotations

from collections import Counter

import pytest

from triune import GlobalWorkspace, Mind, Policy, codelet
from triune.core import Codelet


def two_coalition_mind(seed: int = 0, policy: Policy = Policy.MAX) -> tuple[Mind, GlobalWorkspace]:
    mind = Mind(seed=seed)
    for name in ["vision", "percept", "sound", "alarm"]:
        mind.create_memory_object(name)
    mind.insert_codelet(codelet(outputs=["vision"], name="eye", activation=0.2)(lambda: "red"))
    mind.insert_codelet(
        codelet(inputs=["vision"], outputs=["percept"], name="see", activation=0.4)(
            lambda v: f"saw {v}"
        )
    )
    mind.insert_codelet(codelet(outputs=["sound"], name="ear", activation=0.6)(lambda: "bang"))
    mind.insert_codelet(
        codelet(inputs=["sound"], outputs=["alarm"], name="hear", activation=0.1)(
            lambda s: s == "bang"
        )
    )
    workspace = GlobalWorkspace(policy=policy)
    mind.insert_codelet(workspace)
    return mind, workspace


def test_a_codelet_of_one_coalition_receives_the_output_of_the_winning_one() -> None:
    mind, workspace = two_coalition_mind()
    mind.step()
    see = mind.codelet("see")
    assert [m.name for m in see.broadcast] == ["sound", "alarm"]
    assert see.broadcast_memory("alarm") is mind.memory("alarm")
    assert all(c.broadcast == see.broadcast for c in mind.codelets)
    assert workspace.spotlight is not None
    assert workspace.spotlight.coalition == ("ear", "hear")
    assert workspace.spotlight.activation == 0.6
    assert workspace.spotlight.contents == ("sound", "alarm")
    assert workspace.spotlight.step == 1 and workspace.spotlight.time is None
    assert workspace.group == "consciousness"


def test_the_spotlight_moves_when_activations_change() -> None:
    mind, workspace = two_coalition_mind()
    mind.step()
    mind.codelet("see").activation = 0.9
    mind.step()
    assert [s.coalition for s in workspace.history] == [("ear", "hear"), ("eye", "see")]
    assert [m.name for m in mind.codelet("hear").broadcast] == ["vision", "percept"]


def test_random_proportional_follows_activations_and_is_seeded() -> None:
    def winners(seed: int) -> list[tuple[str, ...]]:
        mind, workspace = two_coalition_mind(seed, Policy.RANDOM_PROPORTIONAL)
        mind.run(400)
        return [s.coalition for s in workspace.history]

    first = winners(3)
    assert first == winners(3) and first != winners(4)
    share = Counter(first)[("ear", "hear")] / len(first)
    assert share == pytest.approx(0.6, abs=0.07)


def test_iterate_takes_turns() -> None:
    mind, workspace = two_coalition_mind(policy=Policy.ITERATE)
    mind.run(4)
    assert [s.coalition[0] for s in workspace.history] == ["eye", "ear", "eye", "ear"]


def test_with_no_competing_coalition_nothing_is_broadcast() -> None:
    mind = Mind()
    lonely = mind.insert_codelet(codelet(name="lonely")(lambda: None))
    workspace = mind.insert_codelet(GlobalWorkspace())
    mind.step()
    assert isinstance(workspace, GlobalWorkspace) and workspace.spotlight is not None
    assert workspace.spotlight.coalition == () and lonely.broadcast == ()


def test_history_is_bounded() -> None:
    mind, _ = two_coalition_mind()
    workspace = mind.remove_codelet("global_workspace")
    small = GlobalWorkspace("small", history=3)
    mind.insert_codelet(small)
    mind.run(5)
    assert isinstance(workspace, Codelet) and [s.step for s in small.history] == [3, 4, 5]


def test_outside_a_mind_the_workspace_cannot_broadcast() -> None:
    with pytest.raises(Exception, match="must be inserted in a mind"):
        GlobalWorkspace().proc()
