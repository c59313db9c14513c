"""RedisStore under faults of a real redis-server: a restart, lost data, a frozen server."""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable, Iterator

import pytest

from tests.redis_server import RedisProcess
from triune import Mind
from triune.core import MemoryObject
from triune.errors import StoreError, ValidationError
from triune.stores import RedisStore, SharedMemoryObject

redis = pytest.importorskip("redis")

CHECK_INTERVAL = 0.05


def fast_store(url: str) -> RedisStore:
    """A node with every interval small, so that faults are noticed and mended quickly."""
    return RedisStore(
        url,
        namespace="faults",
        timeout=0.5,
        reconnect_delay=0.02,
        reconnect_max=0.1,
        check_interval=CHECK_INTERVAL,
    )


@pytest.fixture
def stores(server: RedisProcess) -> Iterator[list[RedisStore]]:
    made = [fast_store(server.url) for _ in range(2)]
    yield made
    for store in made:
        store.close()


def in_time(action: Callable[[], None], bound: float) -> bool:
    """Whether ``action()`` returns within ten times ``bound`` seconds (a watchdog)."""
    worker = threading.Thread(target=action, daemon=True)
    worker.start()
    worker.join(10 * bound)
    return not worker.is_alive()


def held(server: RedisProcess, name: str) -> tuple[int, object]:
    """The version and the info Redis holds for the memory ``name``."""
    import json

    client = redis.Redis.from_url(server.url)
    version, info = client.hmget(f"triune:faults:memory:{name}", "version", "info")
    client.close()
    return int(version), json.loads(info)


def settle(*stores: RedisStore) -> None:
    """Wait (under a watchdog) until every store is connected and in step."""
    for store in stores:
        deadline = threading.Event()
        for _ in range(200):
            try:
                store.sync(timeout=0.5)
                break
            except StoreError:
                deadline.wait(0.05)
        else:
            raise AssertionError(f"node {store.node} never came back: {store.error}")


def test_a_restart_loses_no_write_and_reports_every_failure(
    server: RedisProcess, stores: list[RedisStore]
) -> None:
    sa, sb = stores
    a, b = Mind(store=sa), Mind(store=sb)
    mine = {"a": a.create_memory_object("a", 0), "b": b.create_memory_object("b", 0)}
    theirs = {"a": b.create_memory_object("a"), "b": a.create_memory_object("b")}
    outcomes: dict[str, list[tuple[int, bool]]] = {"a": [], "b": []}
    restarted = threading.Event()

    def writer(name: str) -> None:
        memory = mine[name]
        for value in range(1, 301):
            if value == 100 and name == "a":
                server.kill()  # mid-run, with nothing saved: Redis loses every memory
                server.start()
                restarted.set()
            try:
                memory.set(value)
                outcomes[name].append((value, True))
            except StoreError:
                outcomes[name].append((value, False))
            if value == 100:
                restarted.wait(10)

    threads = [threading.Thread(target=writer, args=(name,)) for name in mine]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    settle(sa, sb)
    for name in mine:
        assert len(outcomes[name]) == 300  # every write succeeded or raised StoreError
        succeeded = [value for value, ok in outcomes[name] if ok]
        assert succeeded[-1] == 300  # the writers carry on after the restart
        version, info = held(server, name)
        assert mine[name].read()[:3] == theirs[name].read()[:3] == (info, 0.0, version)
        assert info == 300 and version >= len(succeeded)  # no applied write went missing
    assert sa.connected and sb.connected and sa.error is None


def shared_x(stores: list[RedisStore], writes: int) -> tuple[MemoryObject, MemoryObject]:
    """The memory x on both nodes, after the first wrote 1, 2, ... ``writes``."""
    xa = Mind(store=stores[0]).create_memory_object("x", 0)
    xb = Mind(store=stores[1]).create_memory_object("x")
    for value in range(1, writes + 1):
        xa.set(value)
    settle(stores[1])
    assert xb.read()[:3] == (writes, 0.0, writes)
    return xa, xb


def test_lost_data_is_put_back_and_versions_never_go_backwards(
    server: RedisProcess, stores: list[RedisStore], caplog: pytest.LogCaptureFixture
) -> None:
    sa, sb = stores
    xa, xb = shared_x(stores, 5)
    client = redis.Redis.from_url(server.url)
    with caplog.at_level(logging.WARNING, logger="triune.redis"):
        client.flushall()  # as a restart without persistence leaves it
        xa.set(6)  # refused by the script (Redis holds less), put back, then applied
    assert "putting this node's memories back" in caplog.text
    settle(sa, sb)
    assert xa.read()[:3] == xb.read()[:3] == (6, 0.0, 6) and held(server, "x") == (6, 6)

    # A node joining now gets a number no running node has: each running node raises the
    # counter back above its own number.
    def counter_restored() -> None:
        while int(client.get("triune:faults:nodes") or 0) < max(sa.node, sb.node):
            threading.Event().wait(0.02)

    assert in_time(counter_restored, 20 * CHECK_INTERVAL)
    sc = fast_store(server.url)
    try:
        assert sc.node not in (sa.node, sb.node)
        assert Mind(store=sc).create_memory_object("x").read()[:3] == (6, 0.0, 6)
    finally:
        sc.close()
    client.close()


def test_a_flush_is_noticed_without_a_write(server: RedisProcess, stores: list[RedisStore]) -> None:
    xa = Mind(store=stores[0]).create_memory_object("x", 0)
    xa.set(1)
    client = redis.Redis.from_url(server.url)
    client.flushall()

    def put_back() -> None:
        while client.hget("triune:faults:memory:x", "version") is None:
            threading.Event().wait(0.02)

    assert in_time(put_back, 20 * CHECK_INTERVAL)
    assert held(server, "x") == (1, 1)
    client.close()


def test_a_frozen_server_is_reconciled_after_it_resumes(
    server: RedisProcess, stores: list[RedisStore]
) -> None:
    sa, sb = stores
    xa = Mind(store=sa).create_memory_object("x", 0)
    xb = Mind(store=sb).create_memory_object("x")
    server.freeze()
    try:
        with pytest.raises(StoreError) as info:
            xa.set(1)  # no answer within the timeout, nor to the read-back
        assert "did not answer within 0.5 s; the write may still be applied" in str(info.value)
    finally:
        server.resume()
    settle(sa, sb)
    version, value = held(server, "x")
    assert xa.read()[:3] == xb.read()[:3] == (value, 0.0, version)
    xa.set(2)
    settle(sb)
    assert xb.info == 2 and xb.version == version + 1


def test_a_drop_starts_every_node_again_from_version_0(stores: list[RedisStore]) -> None:
    sa, sb = stores
    xa, xb = shared_x(stores, 3)
    sb.drop()
    settle(sa, sb)
    assert xa.version == xb.version == 0 and xa.info == xb.info
    xb.set(9)
    settle(sa)
    assert xa.read()[:3] == (9, 0.0, 1)


@pytest.mark.parametrize(
    ("info", "message"),
    [
        (float("nan"), "finite numbers"),
        ([1.0, float("inf")], "finite numbers"),
        ({1: "one"}, "mappings need text keys"),
        ({"a": {2: "two"}}, "mappings need text keys"),
    ],
)
def test_info_that_json_cannot_give_back_is_refused(
    stores: list[RedisStore], info: object, message: str
) -> None:
    x = Mind(store=stores[0]).create_memory_object("x", 0)
    assert isinstance(x, SharedMemoryObject)
    with pytest.raises(ValidationError, match=message):
        x.set(info)
    assert x.read()[:3] == (0, 0.0, 0)


def test_a_batch_redis_took_too_long_over_is_reconciled_on_every_node(
    server: RedisProcess, stores: list[RedisStore]
) -> None:
    from triune import codelet

    sa, sb = stores
    a = Mind(store=sa)
    xa = a.create_memory_object("x", 0)
    xb = Mind(store=sb).create_memory_object("x")

    @codelet
    def write_then_freeze() -> None:
        xa.set(5)
        server.freeze()  # the cycle's writes reach a server that does not answer

    a.insert_codelet(write_then_freeze)
    try:
        with pytest.raises(StoreError, match=r"1 writes of 'x': they may not have reached it"):
            a.step()
    finally:
        server.resume()
    settle(sa, sb)

    def agreed() -> None:
        while not (xa.read()[:3] == xb.read()[:3] == (held(server, "x")[1], 0.0, xa.version)):
            threading.Event().wait(0.02)

    assert in_time(agreed, 20 * CHECK_INTERVAL)
    assert held(server, "x")[0] == xa.version
