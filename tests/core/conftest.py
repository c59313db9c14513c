"""Fixtures of the store tests: nodes on a namespace of the test's own, and a server to kill."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from typing import Any

import pytest

from tests.redis_server import RedisProcess, find_redis_server

_namespaces = itertools.count()

StoreFactory = Callable[..., Any]
"""Makes a RedisStore (a node) on the test's namespace; options go to ``RedisStore``."""


@pytest.fixture
def namespace() -> str:
    return f"test{next(_namespaces)}"


@pytest.fixture
def node(redis_url: str, namespace: str) -> Iterator[StoreFactory]:
    """Make stores (nodes) on the test's own namespace; close them and drop it afterwards."""
    redis = pytest.importorskip("redis")
    from triune.stores import RedisStore

    made: list[Any] = []

    def make(**options: Any) -> RedisStore:
        name = str(options.pop("namespace", namespace))
        store = RedisStore(redis_url, namespace=name, **options)
        made.append(store)
        return store

    yield make
    for store in made:
        store.close()
    cleaner = redis.Redis.from_url(redis_url)
    for store in made:
        keys = cleaner.keys(f"triune:{store.namespace}:*")
        if keys:
            cleaner.delete(*keys)
    cleaner.close()


@pytest.fixture
def server() -> Iterator[RedisProcess]:
    """A redis-server of the test's own, which the test may kill, restart or freeze."""
    executable = find_redis_server()
    if executable is None:
        pytest.skip("redis-server is not installed (CI installs it)")
    process = RedisProcess(executable)
    process.start()
    yield process
    process.stop()
