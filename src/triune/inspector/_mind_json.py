"""A mind as CST's REST view shows one (``MindJson``), so that CST's tools can read it.

The shape follows CST-Group/cst, ``src/main/java/br/unicamp/cst/io/rest`` — ``MindJson`` at
commit fe9cb48a281fdc29c7042eb2ecd5cbc271e149ef, ``MemoryJson`` at
302db6c29935e9cc7c94bd8056c00abdcddbd44e and ``CodeletJson`` at
49f17743c8f6d6e8a3d39ac40425f726e25db21c: ``{"memories": [...], "codelets": [...]}``, a
memory with ``name``, ``I``, ``evaluation``, ``timestamp``, ``group`` and, for a container,
its ``memories``; a codelet with ``name``, ``activation``, ``timestamp``, ``group``,
``broadcast``, ``inputs`` and ``outputs``, these three lists of memories. triune adds a
memory's ``id`` (its place in the mind's raw memory, from 0), ``version`` and ``shared``
(``"redis"`` or ``"sqlite"`` when other processes see it through that store, else ``null``),
a codelet's ``threshold`` and ``proc_count`` (how often its ``proc()`` ran), and the mind's
``coalitions`` (each a list of codelet names).
"""

from __future__ import annotations

import time
from typing import Any

from triune._jsonable import to_jsonable
from triune.core import Codelet, Memory, MemoryContainer, MemoryObject, Mind
from triune.stores import PersistentMemoryObject, SharedMemoryObject


def mind_json(mind: Mind) -> dict[str, Any]:
    """``mind`` in the shape of CST's ``MindJson`` (see the module's description)."""
    ids = {m.name: i for i, m in enumerate(mind.memories)}
    return {
        "memories": [memory_json(m, ids, mind.memory_group(m.name)) for m in mind.memories],
        "codelets": [codelet_json(c, ids) for c in mind.codelets],
        "coalitions": [list(co.names) for co in mind.coalitions()],
    }


def memory_json(m: Memory, ids: dict[str, int], group: str | None = None) -> dict[str, Any]:
    """One memory as CST's ``MemoryJson`` (a container lists its members, unpicked)."""
    if isinstance(m, MemoryObject):
        info, evaluation, version, timestamp = m.read()
        members: list[dict[str, Any]] = []
    else:
        assert isinstance(m, MemoryContainer)
        info, evaluation, version, timestamp = None, 0.0, m.version, m.timestamp
        members = [memory_json(member, ids) for member in m.members]
    return {
        "name": m.name,
        "I": to_jsonable(info),
        "evaluation": evaluation,
        "timestamp": _cst_time(timestamp),
        "group": None if group is None else str(group),
        "memories": members,
        "id": ids.get(m.name),
        "version": version,
        "shared": shared_through(m),
    }


def shared_through(m: Memory) -> str | None:
    """``"redis"`` or ``"sqlite"`` for a memory other processes see; ``None`` for one of its own."""
    if isinstance(m, SharedMemoryObject):
        return "redis"
    if isinstance(m, PersistentMemoryObject):
        return "sqlite"
    return None


def codelet_json(c: Codelet, ids: dict[str, int]) -> dict[str, Any]:
    """One codelet as CST's ``CodeletJson``, with its ``threshold`` and ``proc_count``."""
    return {
        "name": c.name,
        "activation": c.activation,
        "threshold": c.threshold,
        "proc_count": c.proc_count,
        "timestamp": int(time.time() * 1000),
        "group": None if c.group is None else str(c.group),
        "broadcast": [memory_json(m, ids) for m in c.broadcast],
        "inputs": [memory_json(m, ids) for m in c.inputs],
        "outputs": [memory_json(m, ids) for m in c.outputs],
    }


def _cst_time(timestamp: float) -> int:
    """CST's timestamps are milliseconds; a stepped mind's are its cycle numbers, kept so."""
    return int(timestamp * 1000) if timestamp > 1e9 else int(timestamp)
