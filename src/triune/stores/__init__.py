"""Where a mind's memories live besides its own process: Redis, shared by minds, and SQLite.

A store (a :class:`~triune.core.MemoryStore`) makes the memories of a mind: the runtime's own
:class:`~triune.core.InProcessStore` keeps them in the process; :class:`RedisStore` shares
them between minds and processes (:class:`SharedMemoryObject`), and :class:`SqliteStore` keeps
them in a file across runs (:class:`PersistentMemoryObject`). ``docs/core.md`` tells how each
behaves, and the test suite holds every store to the same conformance tests.
"""

from triune.stores._persistent_memory import PersistentMemoryObject
from triune.stores._redis_store import RedisStore
from triune.stores._shared_memory import SharedMemoryObject
from triune.stores._sqlite_store import SqliteStore

__all__ = ["PersistentMemoryObject", "RedisStore", "SharedMemoryObject", "SqliteStore"]
