"""RedisStore batches: a cycle's writes go out together when it ends (a real redis-server)."""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from typing import Any

import pytest

from tests.redis_server import RedisProcess
from triune import Mind, codelet
from triune.errors import StoreError
from triune.stores import RedisStore

redis = pytest.importorskip("redis")

StoreFactory = Callable[..., RedisStore]


def seen_by(mind: Mind, name: str) -> list[tuple[int, Any]]:
    """Record each state the memory ``name`` takes on ``mind``'s node: (version, info)."""
    memory = mind.memory(name)
    states: list[tuple[int, Any]] = []
    memory.add_observer(lambda m: states.append((m.version, m.info)))
    return states


def held(url: str, namespace: str, name: str) -> tuple[int, Any]:
    client = redis.Redis.from_url(url)
    version, info = client.hmget(f"triune:{namespace}:memory:{name}", "version", "info")
    client.close()
    return int(version), json.loads(info)


def test_a_cycles_writes_reach_the_others_when_it_ends_each_its_own_version(
    node: StoreFactory,
) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    x, y = a.create_memory_object("x", 0), a.create_memory_object("y", "")
    b.create_memory_object("x")
    b.create_memory_object("y")
    on_b = seen_by(b, "x")
    during: list[Any] = []

    @codelet
    def write_three() -> None:
        x.set(1)
        y.set("one")
        x.set(2)
        # This copy changed at once; the versions come when the cycle's writes are sent.
        during.append((x.info, y.info, x.version, y.version))
        sa.sync()  # nothing of this cycle has been published yet
        during.append((b.memory("x").info, b.memory("y").info))

    a.insert_codelet(write_three)
    a.step()
    sb.sync()
    assert during == [(2, "one", 0, 0), (0, "")]
    assert on_b == [(1, 1), (2, 2)]  # every write is its own shared version, in order
    assert (a.memory("x").version, a.memory("y").version) == (2, 1)
    assert (b.memory("x").info, b.memory("y").info) == (2, "one")
    assert held(sa.url, sa.namespace, "x") == (2, 2)


def test_what_others_write_during_a_cycle_is_taken_when_it_ends(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    xa = a.create_memory_object("x", "before")
    xb = b.create_memory_object("x")
    read: list[Any] = []

    @codelet
    def first() -> None:
        read.append(xa.info)
        xb.set("from b")  # outside any batch of b's: sent at once
        sa.sync()  # it reached a's node, which holds it until the cycle ends

    @codelet
    def second() -> None:
        read.append(xa.info)

    a.insert_codelet(first)
    a.insert_codelet(second)
    a.step()
    assert read == ["before", "before"]  # one state of the others for the whole cycle
    assert (xa.info, xa.version) == ("from b", 1)


def test_coalescing_makes_a_memorys_writes_in_a_cycle_one_version(node: StoreFactory) -> None:
    sa, sb = node(coalesce=True), node()
    a, b = Mind(store=sa), Mind(store=sb)
    x = a.create_memory_object("x", 0, evaluation=0.0)
    b.create_memory_object("x")
    on_b = seen_by(b, "x")

    @codelet
    def write() -> None:
        x.set(1, evaluation=0.5)
        x.set(2)
        x.evaluation = 0.75  # the last info and the last evaluation make the one write

    a.insert_codelet(write)
    a.step()
    sb.sync()
    assert on_b == [(1, 2)]
    assert b.memory("x").evaluation == 0.75 and a.memory("x").version == 1


def test_without_batching_each_write_is_sent_when_made(node: StoreFactory) -> None:
    sa = node(batching=False)
    a = Mind(store=sa)
    x = a.create_memory_object("x", 0)
    versions: list[int] = []

    @codelet
    def write() -> None:
        x.set(1)
        versions.append(x.version)

    a.insert_codelet(write)
    a.step()
    assert versions == [1]


def test_writes_outside_a_cycle_are_sent_at_once(node: StoreFactory) -> None:
    sa = node()
    x = Mind(store=sa).create_memory_object("x", 0)
    x.set(5)
    assert x.version == 1 and held(sa.url, sa.namespace, "x") == (1, 5)


def test_a_write_refused_in_a_batch_is_made_again_after_recovering(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a = Mind(store=sa)
    x = a.create_memory_object("x", 0)
    x.set(1)

    @codelet
    def write_then_drop() -> None:
        x.set(7)
        sb.drop()  # another node starts the namespace clean before this cycle's writes go

    a.insert_codelet(write_then_drop)
    a.step()
    assert x.info == 7 and held(sa.url, sa.namespace, "x") == (x.version, 7)


def test_lockstep_with_sync_between_cycles(node: StoreFactory) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    pa = a.create_memory_object("ping", 0)
    pb = b.create_memory_object("ping")
    seen: list[int] = []

    @codelet
    def count_up() -> None:
        pa.set(pa.info + 1)

    @codelet
    def watch() -> None:
        seen.append(pb.info)

    a.insert_codelet(count_up)
    b.insert_codelet(watch)
    for _ in range(5):
        a.step()
        sb.sync()
        b.step()
    assert seen == [1, 2, 3, 4, 5]


def test_redis_lost_at_the_end_of_a_cycle_raises_from_step_naming_the_memories(
    server: RedisProcess,
) -> None:
    store = RedisStore(
        server.url, namespace="lost", timeout=0.5, reconnect_delay=0.02, reconnect_max=0.1
    )
    try:
        a = Mind(store=store)
        x = a.create_memory_object("x", 0)

        @codelet
        def write_then_kill() -> None:
            x.set(3)
            server.kill()

        a.insert_codelet(write_then_kill)
        with pytest.raises(StoreError, match=r"1 writes of 'x': they may not have reached it"):
            a.step()
        server.start()
        for _ in range(100):  # the node reconnects and puts its state back
            try:
                store.sync(timeout=0.5)
                break
            except StoreError:
                threading.Event().wait(0.05)
        store.resynchronize()
        assert held(server.url, "lost", "x")[1] == x.info
    finally:
        store.close()


def test_a_cycles_writes_go_out_as_one_message_in_the_order_made(node: StoreFactory) -> None:
    store = node()
    mind = Mind(store=store)
    x, y = mind.create_memory_object("x", 0), mind.create_memory_object("y", 0)
    listener = redis.Redis.from_url(store.url).pubsub()
    listener.subscribe(store.states_channel)
    assert listener.get_message(timeout=5)["type"] == "subscribe"

    @codelet
    def write_three() -> None:
        x.set(1)
        y.set(2)
        x.set(3)

    mind.insert_codelet(write_three)
    mind.step()
    message = listener.get_message(timeout=5)
    assert json.loads(message["data"]) == [store.node, 0, "x", 1, "1", "0.0", "y", 1, "2", "0.0",
                                           "x", 2, "3", "0.0"]  # fmt: skip
    assert listener.get_message(timeout=0.2) is None  # one message for the whole cycle
    listener.close()


def test_after_a_write_redis_lost_the_writes_before_stand_and_the_rest_follow_in_order(
    node: StoreFactory, redis_url: str
) -> None:
    sa, sb = node(), node()
    a, b = Mind(store=sa), Mind(store=sb)
    x, y, z = (a.create_memory_object(name, 0) for name in "xyz")
    for memory in (x, y, z):
        memory.set(10)  # version 1 each
        b.create_memory_object(memory.name)
    order = [seen_by(b, name) for name in "xyz"]
    cleaner = redis.Redis.from_url(redis_url)

    @codelet
    def write_three() -> None:
        x.set(11)
        cleaner.delete(f"triune:{sa.namespace}:memory:y")  # Redis loses y alone
        y.set(12)
        z.set(13)

    a.insert_codelet(write_three)
    a.step()
    cleaner.close()
    sb.sync()
    assert [held(redis_url, sa.namespace, n) for n in "xyz"] == [(2, 11), (2, 12), (2, 13)]
    assert [a.memory(n).version for n in "xyz"] == [2, 2, 2]
    # x went with the batch; y was put back at version 1 (already 12 here), then written anew
    assert order == [[(2, 11)], [(1, 12), (2, 12)], [(2, 13)]]
