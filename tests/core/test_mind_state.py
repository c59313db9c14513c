"""Mind.state() and Mind.restore(): a stepped mind saved as JSON and taken back exactly."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from triune import Mind
from triune.core import Codelet, state_type
from triune.errors import StateError, ValidationError


class Drawer(Codelet):
    """Draws from its generator and counts its turns in a state of its own."""

    def __init__(self) -> None:
        super().__init__("drawer", inputs=["x"], outputs=["x", "pool"])
        self.turns = 0

    def proc(self) -> None:
        self.turns += 1
        self.write("x", (self.read("x")[0] + int(self.rng.integers(0, 100)), "tag"))
        self.write("pool", self.turns, evaluation=float(self.rng.random()))

    def state(self) -> dict[str, Any]:
        return {"turns": self.turns}

    def restore(self, state: dict[str, Any]) -> None:
        self.turns = int(state["turns"])


def build(seed: int = 3) -> Mind:
    mind = Mind(seed=seed)
    mind.create_memory_object("x", info=(0, "tag"))
    mind.create_memory_object("odd", info={"$weird": [1, (2, 3)], "plain": None})
    pool = mind.create_memory_container("pool", "random_proportional")
    pool.set("seed", 0, evaluation=0.5)
    mind.insert_codelet(Drawer())
    return mind


def test_a_restored_mind_goes_on_exactly_as_the_original() -> None:
    original = build()
    original.run(5)
    saved = json.loads(json.dumps(original.state()))  # through JSON text, as a file would
    original.run(7)
    pool = original.memory("pool")
    picks = [pool.info for _ in range(20)]  # random picks draw from the container's generator

    copy = build()
    copy.restore(saved)
    assert copy.step_count == 5 and copy.codelet("drawer").turns == 5  # type: ignore[attr-defined]
    copy.run(7)
    copy_pool = copy.memory("pool")
    assert [copy_pool.info for _ in range(20)] == picks
    assert copy.snapshot()["memories"] == original.snapshot()["memories"]
    assert copy.codelet("drawer").proc_count == 12
    assert type(copy.memory("x").info) is tuple


def test_the_state_holds_exact_values_and_reads_back_as_saved() -> None:
    mind = build()
    state = mind.state()
    assert state["format"] == "triune-mind-state" and state["version"] == 1
    assert state["memories"]["x"]["info"] == {"$tuple": [0, "tag"]}
    odd = state["memories"]["odd"]["info"]
    assert odd == {"$dict": {"$weird": [1, {"$tuple": [2, 3]}], "plain": None}}
    mind.memory("odd").info = "changed"  # type: ignore[misc]
    mind.restore(state)
    assert mind.memory("odd").info == {"$weird": [1, (2, 3)], "plain": None}
    assert mind.memory("odd").version == 0


@pytest.mark.parametrize(
    ("info", "message"),
    [
        (np.zeros(3), "memory 'x': info: a numpy.ndarray cannot be saved"),
        (float("nan"), "memory 'x': info: nan cannot be saved"),
        ({1: "a"}, "memory 'x': info: key 1 cannot be saved"),
        ([{"deep": object()}], "memory 'x': info[0].deep: a builtins.object cannot be saved"),
    ],
)
def test_a_value_json_cannot_hold_is_refused_with_its_name(info: Any, message: str) -> None:
    mind = Mind()
    mind.create_memory_object("x", info=info)
    with pytest.raises(ValidationError, match=message.replace("[", r"\[").replace("]", r"\]")):
        mind.state()


@state_type("tests.point")
class Point:
    def __init__(self, x: int) -> None:
        self.x = x

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Point) and other.x == self.x

    def __hash__(self) -> int:
        return self.x

    def to_json(self) -> int:
        return self.x

    @classmethod
    def from_json(cls, data: int) -> Point:
        if not isinstance(data, int):
            raise TypeError("a point is an integer")
        return cls(data)


def test_a_registered_type_is_saved_and_only_registered_tags_come_back() -> None:
    mind = Mind()
    mind.create_memory_object("p", info=Point(4))
    state = mind.state()
    assert state["memories"]["p"]["info"] == {"$type": "tests.point", "json": 4}
    mind.memory("p").info = None  # type: ignore[misc]
    mind.restore(state)
    assert mind.memory("p").info == Point(4)
    state["memories"]["p"]["info"] = {"$type": "os.system", "json": "true"}
    with pytest.raises(ValidationError, match=r"'os\.system' is not a registered type"):
        mind.restore(state)


def changed(state: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    copy: dict[str, Any] = json.loads(json.dumps(state))
    *parents, last = path.split("/")
    target = copy
    for key in parents:
        target = target[key]
    target[last] = value
    return copy


@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        ("version", 9, "version: mind state version 9 is not known"),
        ("format", "x", "format: 'x' is not a triune-mind-state"),
        ("memories/x/version", -1, "memories.x.version: must be a whole number >= 0, got -1"),
        ("memories/pool/kind", "object", "memories.pool.kind: 'object', but the mind's 'pool'"),
        ("memories/pool/pick", "nobody", "memories.pool.pick: 'nobody' is not a member"),
        ("codelets/drawer/activation", 2, "codelets.drawer.activation: must be in [0, 1]"),
        ("codelets/drawer/rng", {"bit_generator": "PCG64"}, "codelets.drawer.rng: not a gen"),
        ("codelets/drawer/state", {"turns": "many"}, "codelets.drawer.state: does not fit"),
        ("memories/x/info", {"$tuple": 1}, "memories.x.info: \\['\\$tuple'\\]: a key beginning"),
    ],
)
def test_a_bad_state_is_named_and_changes_nothing(path: str, value: Any, message: str) -> None:
    mind = build()
    mind.run(2)
    good = mind.state()
    mind.run(3)
    before = mind.state()
    with pytest.raises(ValidationError, match=message.replace("[0, 1]", r"\[0, 1\]")):
        mind.restore(changed(good, path, value))
    assert mind.state() == before


def test_a_state_of_a_mind_wired_otherwise_is_refused_naming_the_differences() -> None:
    state = build().state()
    other = Mind()
    other.create_memory_object("x")
    other.create_memory_object("y")
    with pytest.raises(ValidationError, match="memories: the mind has 'y' but the state does not"):
        other.restore(state)


def test_a_codelet_without_a_state_of_its_own_refuses_one() -> None:
    mind = Mind()
    mind.create_memory_object("x")

    class Plain(Codelet):
        def proc(self) -> None:
            pass

    mind.insert_codelet(Plain(inputs=["x"]))
    state = changed(mind.state(), "codelets/Plain/state", {"count": 1})
    with pytest.raises(ValidationError, match="keeps no state of its own, but the saved state"):
        mind.restore(state)


def test_a_running_mind_is_neither_saved_nor_restored() -> None:
    mind = build()
    state = mind.state()
    with mind.running(), pytest.raises(StateError, match="stop the mind"):
        mind.state()
    with mind.running(), pytest.raises(StateError, match="stop the mind"):
        mind.restore(state)
