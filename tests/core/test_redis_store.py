"""RedisStore: memory objects shared by minds through a Redis server (the session's own)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import threading
from collections.abc import Callable

import numpy as np
import pytest

from triune import Mind, codelet
from triune.core import Memory, MemoryObject, Reading
from triune.errors import StoreError, ValidationError, WiringError
from triune.stores import RedisStore, SharedMemoryObject

redis = pytest.importorskip("redis")

StoreFactory = Callable[..., RedisStore]


def test_a_write_on_one_node_reaches_the_other_with_the_shared_version(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", {"n": 1}, evaluation=0.25)
    # The second node adopts the shared state: its own initial values are not a write.
    xb = b.create_memory_object("x", "ignored")
    assert xb.read() == Reading({"n": 1}, 0.25, 0, 0.0)

    xa.set("hello", evaluation=0.5)
    sb.sync()
    assert (xb.info, xb.evaluation, xb.version) == ("hello", 0.5, 1)

    xb.evaluation = 0.75  # a write that keeps the info
    sa.sync()
    assert (xa.info, xa.evaluation, xa.version) == ("hello", 0.75, 2)


def test_the_remote_node_timestamps_a_write_with_its_own_clock(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", 0)
    xb = b.create_memory_object("x")
    b.run(steps=4)  # b's clock is now at cycle 4, a's still at 0
    xa.set(1)
    sb.sync()
    assert xa.timestamp == 0.0 and xb.timestamp == 4.0


def test_a_remote_write_calls_observers_and_wakes_run_on_change_codelets(
    node: StoreFactory,
) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    sensor = a.create_memory_object("temperature", 18.0)
    b.create_memory_object("temperature")
    observed: list[object] = []
    b.memory("temperature").add_observer(lambda m: observed.append(m.info))
    perceived: list[float] = []

    @codelet(inputs=["temperature"], on_change=True)
    def perceive(t: float) -> None:
        perceived.append(t)

    b.insert_codelet(perceive)
    b.run(steps=2)  # the first turn runs regardless; the second has nothing new
    sensor.set(21.5)
    sb.sync()
    b.run(steps=2)
    assert observed == [21.5]
    assert perceived == [18.0, 21.5]


def test_info_goes_through_json_on_every_node_the_writer_included(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", (1, 2))
    xb = b.create_memory_object("x")
    assert xa.info == [1, 2]
    xa.set({"array": np.arange(3), "scalar": np.float64(0.5)})
    sb.sync()
    assert xa.info == xb.info == {"array": [0, 1, 2], "scalar": 0.5}


def test_info_json_cannot_hold_is_refused_and_nothing_is_written(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", 1)
    xb = b.create_memory_object("x")
    with pytest.raises(ValidationError, match=r"memory 'x': a shared memory's info must be JSON"):
        xa.set({1, 2})
    with pytest.raises(ValidationError, match=r"memory 'x': evaluation must be a finite number"):
        xa.set(2, evaluation=float("nan"))
    with pytest.raises(ValidationError, match=r"memory 'y': a shared memory's info must be JSON"):
        a.create_memory_object("y", object())
    sb.sync()
    assert xa.read()[:3] == xb.read()[:3] == (1, 0.0, 0)
    assert "y" not in a.raw_memory and sa.shared_names() == ["x"]


def test_concurrent_writers_on_two_nodes_lose_no_write(node: StoreFactory) -> None:
    stores = [node(), node()]
    objects = [Mind(store=s).create_memory_object("counter", 0) for s in stores]
    writes_per_thread = 250

    def write(memory: MemoryObject) -> None:
        for i in range(writes_per_thread):
            memory.set(i)

    threads = [threading.Thread(target=write, args=(m,)) for m in objects for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for store in stores:
        store.sync()
    assert [m.version for m in objects] == [8 * writes_per_thread] * 2
    assert objects[0].info == objects[1].info == writes_per_thread - 1


def test_a_mind_in_another_process_shares_the_memory(node: StoreFactory, redis_url: str) -> None:
    store = node()
    x = Mind(store=store).create_memory_object("x", 0)
    child = textwrap.dedent(
        f"""
        from triune import Mind
        from triune.stores import RedisStore

        with RedisStore({redis_url!r}, namespace={store.namespace!r}) as store:
            x = Mind(store=store).create_memory_object("x")
            for _ in range(10):
                x.set(x.info + 1)
            print(x.version)
        """
    )
    result = subprocess.run(
        [sys.executable, "-c", child], capture_output=True, text=True, check=True, timeout=60
    )
    store.sync()
    assert result.stdout.strip() == "10"
    assert (x.info, x.version) == (10, 10)


def test_a_restored_reading_reaches_the_other_node_though_its_version_is_lower(
    node: StoreFactory,
) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", 0)
    xb = b.create_memory_object("x")
    saved = xa.read()
    for i in range(3):
        xa.set(i + 1)
    xa.restore(saved)
    sb.sync()
    assert xa.read() == saved and xb.read()[:3] == (0, 0.0, 0)
    xb.set(5)  # the shared version goes on from the restored one
    assert xb.version == 1


def test_namespaces_keep_minds_apart_and_containers_stay_local(node: StoreFactory) -> None:
    sa = node()
    a = Mind(store=sa)
    other = Mind(store=node(namespace=f"{sa.namespace}-other"))
    a.create_memory_object("x", "a's")
    assert other.create_memory_object("x", "other's").info == "other's"
    container = a.create_memory_container("c")
    container.add(a.memory("x"))
    assert container.info == "a's"
    assert sa.shared_names() == ["x"]


@pytest.mark.parametrize("share", [["shared"], lambda name: name.startswith("sh")])
def test_only_the_names_a_store_shares_go_to_redis(
    redis_url: str, namespace: str, share: list[str] | Callable[[str], bool]
) -> None:
    with (
        RedisStore(redis_url, namespace=namespace, share=share) as sa,
        RedisStore(redis_url, namespace=namespace) as sb,
        RedisStore(redis_url, namespace=namespace, share=()) as sc,
    ):
        a, b, c = Mind(store=sa), Mind(store=sb), Mind(store=sc)
        shared, local = a.create_memory_object("shared", 1), a.create_memory_object("local", 1)
        assert isinstance(shared, SharedMemoryObject)
        assert type(local) is MemoryObject
        local.set((1, 2))  # in process: no JSON, no round trip
        assert local.info == (1, 2) and sa.shared_names() == ["shared"]
        # A name is shared by every node or by none.
        with pytest.raises(WiringError, match=r"memory 'local': another node .* keeps it in its"):
            b.create_memory_object("local", "b's own")
        with pytest.raises(WiringError, match=r"memory 'shared': another node .* shares it"):
            c.create_memory_object("shared", "c's own")
        assert "local" not in sb and "shared" not in sc
        assert c.create_memory_object("local", 3).info == 3  # kept in process there too
        sb.drop()


def test_names_removal_and_duplicates(node: StoreFactory) -> None:
    store = node()
    mind = Mind(store=store)
    mind.create_memory_object("x")
    with pytest.raises(WiringError, match="a memory called 'x' already exists"):
        mind.create_memory_object("x")
    mind.remove_memory("x")
    assert store.names() == [] and store.shared_names() == ["x"]  # kept for the other nodes
    store.drop()
    assert store.shared_names() == []


def test_a_node_started_after_a_drop_still_reaches_the_running_ones(node: StoreFactory) -> None:
    sa = node()
    xa = Mind(store=sa).create_memory_object("x", 0)
    sa.drop()
    sb = node()
    assert sb.node != sa.node
    Mind(store=sb).create_memory_object("x", 7).set(8)
    sa.sync()
    assert (xa.info, xa.version) == (8, 1)


def test_an_observer_that_raises_does_not_stop_the_node_following(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", 0)
    xb = b.create_memory_object("x")

    def broken(_memory: Memory) -> None:
        raise RuntimeError("observer bug")

    xb.add_observer(broken)
    xa.set(1)
    sb.sync()
    xb.remove_observer(broken)
    xa.set(2)
    sb.sync()
    assert xb.info == 2 and sb.error is None


def test_real_time_minds_share_memories_and_close_leaves_no_thread(node: StoreFactory) -> None:
    before = set(threading.enumerate())
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    a.create_memory_object("ticks", 0)
    b.create_memory_object("ticks")

    @codelet(inputs=["ticks"], outputs=["ticks"], period=0.01)
    def tick(n: int) -> int:
        return n + 1

    a.insert_codelet(tick)
    with a.running():
        deadline = threading.Event()
        while b.memory("ticks").info < 5 and not deadline.wait(0.01):
            pass
    sb.sync()
    assert b.memory("ticks").info == a.memory("ticks").info >= 5
    for store in (sa, sb):
        store.close()
    assert set(threading.enumerate()) <= before


def test_errors_name_the_server_the_memory_and_the_field(redis_url: str) -> None:
    with pytest.raises(StoreError, match=r"cannot reach Redis at redis://127\.0\.0\.1:1/0"):
        RedisStore("redis://127.0.0.1:1/0", timeout=0.5)
    with pytest.raises(ValidationError, match="namespace must be a non-empty text, got ''"):
        RedisStore(redis_url, namespace="")
    store = RedisStore(redis_url, namespace="closed")
    x = Mind(store=store).create_memory_object("x", 1)
    store.drop()
    store.close()
    with pytest.raises(StoreError, match="memory 'x': the RedisStore is closed"):
        x.set(2)
    assert x.read()[:3] == (1, 0.0, 0)


@pytest.mark.parametrize("number", ["1", "7", "12", "100", "109"])
def test_a_node_listens_to_every_other_nodes_writes_and_not_its_own(
    redis_url: str, number: str
) -> None:
    from triune.stores._redis_keys import glob_escaped, others

    client = redis.Redis.from_url(redis_url)
    prefix = "triune:a*b[1]?:states:"  # a namespace with glob characters in it
    listener = client.pubsub()
    patterns = others(glob_escaped(prefix), number)
    listener.psubscribe(*patterns)
    for _ in patterns:
        assert listener.get_message(timeout=5)["type"] == "psubscribe"
    for node in range(1, 200):
        client.publish(f"{prefix}{node}", node)
        client.publish(f"triune:aXb1x:states:{node}", -node)  # another namespace
    heard = []
    while (message := listener.get_message(timeout=0.5)) is not None:
        heard.append(int(message["data"]))
    assert heard == [n for n in range(1, 200) if n != int(number)]  # each once, in order
    listener.close()
    client.close()


def test_a_namespace_named_like_another_ones_channels_stays_apart(node: StoreFactory) -> None:
    here = node(namespace="lab")
    node(namespace="lab:states:1x")
    there = node(namespace="lab:states:1x")
    assert (here.node, there.node) == (1, 2)  # each namespace numbers its own nodes
    mine = Mind(store=here).create_memory_object("m", "mine")
    other = Mind(store=there).create_memory_object("m", "theirs")
    other.set("changed")  # published on triune:lab:states:1x:states:2
    here.sync()
    assert mine.info == "mine" and mine.version == 0
