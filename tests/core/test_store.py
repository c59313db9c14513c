"""The storage interface: get, set and subscribe by name."""

from __future__ import annotations

import pytest

from triune import Mind
from triune.core import InProcessStore, Memory
from triune.errors import WiringError


def test_get_set_and_subscribe_by_name_reach_the_codelets_memories() -> None:
    store = InProcessStore()
    mind = Mind(store=store)
    x = mind.create_memory_object("x", 1)
    seen: list[int] = []
    unsubscribe = store.subscribe("x", lambda m: seen.append(m.info))
    store.set("x", 2, evaluation=0.5)
    assert store.get("x") == 2 and x.info == 2 and x.evaluation == 0.5
    unsubscribe()
    store.set("x", 3)
    assert seen == [2] and store.names() == ["x"] and "x" in store


def test_set_refuses_containers_and_unknown_names() -> None:
    store = InProcessStore()
    Mind(store=store).create_memory_container("c")
    with pytest.raises(WiringError, match="memory 'c' is a container"):
        store.set("c", 1)
    with pytest.raises(WiringError, match="there is no memory 'y'"):
        store.get("y")
    with pytest.raises(WiringError, match="there is no memory 'y'"):
        store.remove("y")


class RecordingStore(InProcessStore):
    """A store of its own, as a distributed one would be: the mind uses only the interface."""

    def __init__(self) -> None:
        super().__init__()
        self.created: list[str] = []

    def _keep(self, memory: Memory) -> None:
        self.created.append(memory.name)
        super()._keep(memory)


def test_a_mind_creates_its_memories_through_its_store() -> None:
    store = RecordingStore()
    mind = Mind(store=store)
    mind.create_memory_object("a")
    mind.create_memory_container("b")
    assert store.created == ["a", "b"] and mind.raw_memory is store
