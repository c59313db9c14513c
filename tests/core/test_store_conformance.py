"""Every memory store keeps the same promises: in process, in Redis, in an SQLite file."""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from triune import Mind, codelet
from triune.core import InProcessStore, MemoryStore
from triune.errors import WiringError
from triune.stores import RedisStore, SqliteStore

_namespaces = itertools.count()
Factory = Callable[[], MemoryStore]
KINDS = ("in_process", "redis", "sqlite")


@pytest.fixture(params=KINDS)
def stores(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[Factory]:
    """Makes stores of one kind; the stores one factory makes share their memories (but the
    in-process store, which has nothing to share)."""
    made: list[MemoryStore] = []
    namespace = f"conformance{next(_namespaces)}"

    def make() -> MemoryStore:
        store: MemoryStore
        if request.param == "in_process":
            store = InProcessStore()
        elif request.param == "redis":
            store = RedisStore(request.getfixturevalue("redis_url"), namespace=namespace)
        else:
            store = SqliteStore(tmp_path / "memory.sqlite", poll_interval=0.01)
        made.append(store)
        return store

    yield make
    for store in made:
        close = getattr(store, "close", None)
        if close is not None:
            close()


def test_creating_is_not_a_write_and_every_write_counts_once(stores: Factory) -> None:
    mind = Mind(store=stores())
    x = mind.create_memory_object("x", [1, 2], evaluation=0.5)
    heard: list[int] = []
    x.add_observer(lambda m: heard.append(m.version))
    assert (x.info, x.evaluation, x.version) == ([1, 2], 0.5, 0)
    x.set({"a": 1})
    x.evaluation = 0.75
    mind.raw_memory.set("x", "by name", evaluation=0.125)
    assert (x.info, x.evaluation, x.version) == ("by name", 0.125, 3)
    assert heard == [1, 2, 3] and mind.raw_memory.get("x") == "by name"


def test_a_run_on_change_codelet_wakes_on_a_write_and_only_then(stores: Factory) -> None:
    mind = Mind(store=stores())
    mind.create_memory_object("x", 0)
    mind.create_memory_object("seen", 0)
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["seen"], on_change=True, name="count")(lambda x: x * 10)
    )
    mind.run(3)
    assert mind.codelet("count").proc_count == 1  # its first turn only
    mind.memory("x").info = 4  # type: ignore[misc]
    mind.run(2)
    assert mind.codelet("count").proc_count == 2 and mind.memory("seen").info == 40


def test_names_removal_and_containers_behave_alike(stores: Factory) -> None:
    mind = Mind(store=stores())
    mind.create_memory_object("a", 1)
    pool = mind.create_memory_container("pool", "max")
    pool.set("low", "l", evaluation=0.1)
    pool.set("high", "h", evaluation=0.9)
    mind.create_memory_object("b", 2)
    assert mind.raw_memory.names() == ["a", "pool", "b"] and pool.info == "h"
    with pytest.raises(WiringError, match="already exists"):
        mind.create_memory_object("a", 3)
    mind.remove_memory("a")
    assert "a" not in mind.raw_memory and mind.raw_memory.names() == ["pool", "b"]


def test_a_saved_mind_is_taken_back_exactly_in_every_store(stores: Factory) -> None:
    mind = Mind(seed=2, store=stores())
    mind.create_memory_object("x", 0)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
    mind.run(3)
    saved = mind.state()
    mind.run(4)
    mind.restore(saved)
    assert (mind.memory("x").info, mind.memory("x").version, mind.step_count) == (3, 3, 3)
    mind.run(1)
    assert mind.memory("x").info == 4


@pytest.mark.parametrize("kind", ["redis", "sqlite"])
def test_two_stores_on_one_backing_see_each_others_writes(
    kind: str, tmp_path: Path, request: pytest.FixtureRequest
) -> None:
    def make() -> MemoryStore:
        if kind == "redis":
            return RedisStore(
                request.getfixturevalue("redis_url"), namespace=f"pair{kind}{id(tmp_path)}"
            )
        return SqliteStore(tmp_path / "shared.sqlite", poll_interval=0.01)

    first, second = make(), make()
    try:
        a, b = Mind(store=first), Mind(store=second)
        xa = a.create_memory_object("x", "first")
        xb = b.create_memory_object("x", "ignored: the backing has x already")
        assert xb.info == "first" and xb.version == 0
        xa.set("written by a")
        deadline = time.monotonic() + 10  # a watchdog: the poll takes milliseconds
        while xb.version < 1 and time.monotonic() < deadline:
            time.sleep(0.005)
        assert (xb.info, xb.version) == ("written by a", 1)
        xb.set("then by b")
        assert xb.version == 2
    finally:
        for store in (first, second):
            store.close()  # type: ignore[attr-defined]
