"""RedisStore with write-behind: batches sent by a thread, answered later (a real redis-server)."""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from typing import Any

import pytest

from tests.redis_server import RedisProcess
from triune import Mind, codelet
from triune.errors import StoreError
from triune.stores import RedisStore, SharedMemoryObject

redis = pytest.importorskip("redis")

StoreFactory = Callable[..., RedisStore]


def held(store: RedisStore, name: str) -> tuple[int, Any]:
    client = redis.Redis.from_url(store.url)
    version, info = client.hmget(f"triune:{store.namespace}:memory:{name}", "version", "info")
    client.close()
    return int(version), json.loads(info)


def counting_mind(store: RedisStore) -> Mind:
    """A mind whose one codelet writes x = 1, 2, 3, ... and y = -x, one of each a cycle."""
    mind = Mind(store=store)
    x, y = mind.create_memory_object("x", 0), mind.create_memory_object("y", 0)

    @codelet
    def count() -> None:
        x.set(x.info + 1)
        y.set(-x.info)

    mind.insert_codelet(count)
    return mind


def test_every_write_reaches_the_others_in_order_each_its_own_version(
    node: StoreFactory,
) -> None:
    sa, sb = node(write_behind=True), node()
    a = counting_mind(sa)
    b = Mind(store=sb)
    b.create_memory_object("x")
    b.create_memory_object("y")
    seen: list[tuple[int, Any]] = []
    b.memory("x").add_observer(lambda m: seen.append((m.version, m.info)))
    a.run(300)  # the cycles do not wait for Redis: their batches queue up and go together
    sa.sync()  # every queued write has been answered and published
    sb.sync()
    assert seen == [(v, v) for v in range(1, 301)]  # none skipped, none out of order
    assert held(sa, "x") == (300, 300) and held(sa, "y") == (300, -300)
    assert (a.memory("x").version, a.memory("y").version) == (300, 300)
    assert (b.memory("x").info, b.memory("y").info) == (300, -300)


def test_a_writer_reads_its_own_writes_at_once_and_versions_come_later(
    node: StoreFactory, server: RedisProcess
) -> None:
    store = RedisStore(server.url, namespace="behind", write_behind=True, timeout=2.0)
    try:
        mind = counting_mind(store)
        mind.step()
        store.sync()
        server.freeze()  # Redis answers nothing: the cycles go on, their writes queue up
        try:
            mind.run(3)
            x = mind.memory("x")
            assert (x.info, x.version) == (4, 1)  # this copy is current; the version waits
        finally:
            server.resume()
        store.sync()
        assert (x.info, x.version) == (4, 4) and held(store, "x") == (4, 4)
    finally:
        store.close()


def test_a_state_redis_ordered_before_the_writers_own_is_not_taken(
    server: RedisProcess,
) -> None:
    store = RedisStore(server.url, namespace="behind", write_behind=True, timeout=2.0)
    try:
        memory = Mind(store=store).create_memory_object("x", "first")
        assert isinstance(memory, SharedMemoryObject)
        store.sync()
        changes: list[Any] = []
        memory.add_observer(lambda m: changes.append(m.info))
        server.freeze()  # this node's writes stay out until it resumes
        try:
            memory.set("mine")
            memory.set("mine")  # versions 1 and 2, once Redis answers
            # another node's state, ordered before them, arrives meanwhile: not taken
            memory.adopt(1, '"theirs, before"', "0.0", notify=True)
            assert (memory.info, memory.version) == ("mine", 0)
        finally:
            server.resume()
        store.sync()
        assert (memory.version, memory.info) == (2, "mine")
        assert changes == ["mine", "mine"]  # only this node's own writes
        server.freeze()
        try:
            memory.set("mine again")  # version 3
            memory.adopt(9, '"theirs, after"', "0.0", notify=True)  # ordered after it
            assert memory.info == "mine again"
        finally:
            server.resume()
        store.sync()
        assert (memory.version, memory.info) == (9, "theirs, after")
        assert changes[-1] == "theirs, after"  # taken, and seen, once this node's write landed
    finally:
        store.close()


def test_a_failed_send_is_raised_by_sync_and_the_writers_go_on(server: RedisProcess) -> None:
    store = RedisStore(
        server.url,
        namespace="behind",
        write_behind=True,
        timeout=0.5,
        reconnect_delay=0.02,
        reconnect_max=0.1,
        check_interval=0.05,
    )
    try:
        mind = counting_mind(store)
        mind.step()
        store.sync()
        server.kill()
        mind.step()  # queued; its sending fails
        with pytest.raises(StoreError, match="failed while taking 2 writes of 'x', 'y'"):
            store.sync()
        server.start()
        recovered = threading.Event()
        for _ in range(200):  # until the node is back and in step
            try:
                store.sync(timeout=0.5)
                recovered.set()
                break
            except StoreError:
                recovered.wait(0.05)
        assert recovered.is_set()
        mind.step()
        store.sync()
        x = mind.memory("x")
        assert x.info == 3 and held(store, "x") == (x.version, 3)
    finally:
        store.close()


def test_close_sends_what_is_queued(node: StoreFactory, redis_url: str, namespace: str) -> None:
    store = RedisStore(redis_url, namespace=namespace, write_behind=True)
    mind = counting_mind(store)
    mind.run(50)
    store.close()
    reader = node()
    assert held(reader, "x") == (50, 50)
    with pytest.raises(StoreError, match="closed"):
        mind.step()


def test_coalescing_keeps_to_each_batch_though_batches_go_together(node: StoreFactory) -> None:
    sa, sb = node(write_behind=True, coalesce=True), node()
    a = Mind(store=sa)
    x = a.create_memory_object("x", 0)

    @codelet
    def three_writes() -> None:
        for _ in range(3):
            x.set(x.info + 1)

    a.insert_codelet(three_writes)
    b = Mind(store=sb)
    b.create_memory_object("x")
    seen: list[tuple[int, Any]] = []
    b.memory("x").add_observer(lambda m: seen.append((m.version, m.info)))
    a.run(40)
    sa.sync()
    sb.sync()
    assert seen == [(v, 3 * v) for v in range(1, 41)]  # one shared version a cycle
    assert held(sa, "x") == (40, 120)


def test_a_batch_larger_than_a_call_is_sent_whole(node: StoreFactory, redis_url: str) -> None:
    from triune.stores._redis_outbox import CALL_LIMIT

    store = node(write_behind=True)
    mind = Mind(store=store)
    x = mind.create_memory_object("x", 0)

    @codelet
    def many() -> None:
        for _ in range(CALL_LIMIT + 88):
            x.set(x.info + 1)

    mind.insert_codelet(many)
    store.sync()
    client = redis.Redis.from_url(redis_url)

    def script_calls() -> int:
        return int(client.info("commandstats").get("cmdstat_evalsha", {}).get("calls", 0))

    before = script_calls()
    mind.step()
    store.sync()
    after = script_calls()
    client.close()
    assert after - before == 1  # no other node's write can come between its writes
    assert held(store, "x") == (CALL_LIMIT + 88, CALL_LIMIT + 88)


def test_a_write_outside_the_cycles_is_queued_after_theirs(node: StoreFactory) -> None:
    sa, sb = node(write_behind=True), node()
    a = counting_mind(sa)
    b = Mind(store=sb)
    b.create_memory_object("x")
    seen: list[tuple[int, Any]] = []
    b.memory("x").add_observer(lambda m: seen.append((m.version, m.info)))
    a.run(20)
    x = a.memory("x")
    assert isinstance(x, SharedMemoryObject)
    x.set(1000)  # by code outside the schedulers: a batch of one, in order
    assert x.info == 1000
    sa.sync()
    sb.sync()
    assert seen == [*((v, v) for v in range(1, 21)), (21, 1000)]
    assert held(sa, "x") == (21, 1000)
