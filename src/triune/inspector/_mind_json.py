"""A mind as CST's REST view shows one (``MindJson``), so that CST's tools can read it.

The shape follows CST-Group/cst, ``src/main/java/br/unicamp/cst/io/rest`` (``MindJson``,
``MemoryJson`` and ``CodeletJson`` as of commit d1b727f): ``{"memories": [...], "codelets":
[...]}``, a memory with ``name``, ``I``, ``evaluation``, ``timestamp`` (milliseconds since the
epoch), ``group``, ``id`` and, for a container, its ``memories``; a codelet with ``name``,
``activation``, ``timestamp``, ``group``, ``broadcast``, ``inputs`` and ``outputs``, these
three lists of memories. A container's ``I`` and ``evaluation`` are those of the member its
policy picked last (as CST's container gives the member its policy picks; reading draws no
new pick). triune adds a memory's ``step`` (the cycle of its last write in stepped mode, else
``null``), ``version`` and ``shared`` (``"redis"`` or ``"sqlite"`` when other processes see it
through that store, else ``null``), a codelet's ``threshold`` and ``proc_count`` (how often
its ``proc()`` ran), and the mind's ``coalitions`` (each a list of codelet names). Values are
JSON: what is not JSON already is given as its own ``to_json()`` (registered state types) or
its dataclass fields, and anything else as ``{"type": ..., "repr": ...}``.
"""

from __future__ import annotations

import time
from typing import Any

from triune._jsonable import JSONValue, to_jsonable
from triune.core import Codelet, Memory, MemoryContainer, MemoryObject, Mind
from triune.stores import PersistentMemoryObject, SharedMemoryObject

REPR_CHARACTERS = 1000
"""The most characters of a value's ``repr`` sent when it is not JSON."""


def view_value(value: Any) -> JSONValue:
    """``value`` as JSON data for a viewer: never a bare ``repr`` (see the module's text)."""
    return to_jsonable(value, _not_json)


def _not_json(value: Any) -> JSONValue:
    to_json = getattr(type(value), "to_json", None)
    if callable(to_json):
        try:
            return to_jsonable(value.to_json(), _typed_repr)
        except Exception:  # a value's own to_json that fails: shown by its repr instead
            pass
    return _typed_repr(value)


def _typed_repr(value: Any) -> JSONValue:
    kind = type(value)
    return {"type": f"{kind.__module__}.{kind.__qualname__}", "repr": repr(value)[:REPR_CHARACTERS]}


def mind_json(mind: Mind) -> dict[str, Any]:
    """``mind`` in the shape of CST's ``MindJson`` (see the module's description)."""
    ids = {m.name: i for i, m in enumerate(mind.memories)}
    now = int(time.time() * 1000)
    return {
        "memories": [memory_json(m, ids, mind.memory_group(m.name), now) for m in mind.memories],
        "codelets": [codelet_json(c, ids, now) for c in mind.codelets],
        "coalitions": [list(co.names) for co in mind.coalitions()],
    }


def memory_json(
    m: Memory, ids: dict[str, int], group: str | None = None, now: int | None = None
) -> dict[str, Any]:
    """One memory as CST's ``MemoryJson``; a container also lists its members.

    ``now`` (milliseconds since the epoch, the time of the answer) stands for the time of a
    write stamped with a cycle number, which has none of its own.
    """
    now = int(time.time() * 1000) if now is None else now
    if isinstance(m, MemoryObject):
        info, evaluation, version, timestamp = m.read()
        members: list[dict[str, Any]] = []
    else:
        assert isinstance(m, MemoryContainer)
        picked = m.last_picked
        info = None if picked is None else picked.info
        evaluation = 0.0 if picked is None else picked.evaluation
        version, timestamp = m.version, m.timestamp
        members = [memory_json(member, ids, None, now) for member in m.members]
    stepped = timestamp < STAMPED_BY_CYCLE
    return {
        "name": m.name,
        "I": view_value(info),
        "evaluation": evaluation,
        "timestamp": now if stepped else int(timestamp * 1000),
        "step": int(timestamp) if stepped else None,
        "group": None if group is None else str(group),
        "memories": members,
        "id": ids.get(m.name),
        "version": version,
        "shared": shared_through(m),
    }


STAMPED_BY_CYCLE = 1e9
"""A timestamp below this is a cycle number (a stepped mind's), not seconds since the epoch."""


def shared_through(m: Memory) -> str | None:
    """``"redis"`` or ``"sqlite"`` for a memory other processes see; ``None`` for one of its own."""
    if isinstance(m, SharedMemoryObject):
        return "redis"
    if isinstance(m, PersistentMemoryObject):
        return "sqlite"
    return None


def codelet_json(c: Codelet, ids: dict[str, int], now: int | None = None) -> dict[str, Any]:
    """One codelet as CST's ``CodeletJson``, with its ``threshold`` and ``proc_count``.

    Its ``timestamp`` is ``now``, the time of the answer in milliseconds (CST's too).
    """
    now = int(time.time() * 1000) if now is None else now
    return {
        "name": c.name,
        "activation": c.activation,
        "threshold": c.threshold,
        "proc_count": c.proc_count,
        "timestamp": now,
        "group": None if c.group is None else str(c.group),
        "broadcast": [memory_json(m, ids, None, now) for m in c.broadcast],
        "inputs": [memory_json(m, ids, None, now) for m in c.inputs],
        "outputs": [memory_json(m, ids, None, now) for m in c.outputs],
    }
