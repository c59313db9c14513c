"""Describing a mind's parts as JSON data, for snapshots: reading changes nothing."""

from __future__ import annotations

from typing import Any, Protocol

from triune._jsonable import to_jsonable
from triune.core._coalition import Coalition
from triune.core._codelet import Codelet
from triune.core._failure import CodeletFailure
from triune.core._groups import GroupContents
from triune.core._memory import Memory
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import MemoryObject
from triune.core._mind_state import Mind as SavedMind
from triune.core._workspace import GlobalWorkspace


class Mind(SavedMind, Protocol):
    """What a snapshot reads of a mind: what saving it reads, and its groups and failures."""

    @property
    def mode(self) -> str: ...

    @property
    def group_names(self) -> tuple[str, ...]: ...

    @property
    def failure_count(self) -> int: ...

    @property
    def errors(self) -> tuple[CodeletFailure, ...]: ...

    def group(self, name: str) -> GroupContents: ...

    def memory_group(self, name: str) -> str | None: ...

    def coalitions(self) -> tuple[Coalition, ...]: ...


def snapshot_mind(mind: Mind) -> dict[str, Any]:
    """The whole mind as JSON data, as :meth:`Mind.snapshot` returns it."""
    groups = {name: mind.group(name) for name in mind.group_names}
    return {
        "mode": mind.mode,
        "seed": mind.seed,
        "step": mind.step_count,
        "memories": [describe_memory(m, mind.memory_group(m.name)) for m in mind.memories],
        "codelets": [describe_codelet(c) for c in mind.codelets],
        "coalitions": [list(co.names) for co in mind.coalitions()],
        "groups": {
            name: {
                "codelets": [c.name for c in contents.codelets],
                "memories": [m.name for m in contents.memories],
            }
            for name, contents in groups.items()
        },
        "failure_count": mind.failure_count,
        "errors": [to_jsonable(f) for f in mind.errors],
    }


def describe_memory(m: Memory, group: str | None) -> dict[str, Any]:
    """A memory with its group, as a snapshot lists it."""
    return {"name": m.name, "kind": m.kind, "group": group, **describe(m)}


def describe_codelet(c: Codelet) -> dict[str, Any]:
    """A codelet's parameters, wiring, counts and last error, as a snapshot lists them."""
    entry: dict[str, Any] = {
        "name": c.name,
        "class": f"{type(c).__module__}.{type(c).__qualname__}",
        "group": c.group,
        "activation": c.activation,
        "threshold": c.threshold,
        "period": c.period,
        "on_change": c.on_change,
        "inputs": [m.name for m in c.inputs],
        "outputs": [m.name for m in c.outputs],
        "broadcast": [m.name for m in c.broadcast],
        "proc_count": c.proc_count,
        "error_count": c.error_count,
        "last_error": to_jsonable(c.last_error),
    }
    if isinstance(c, GlobalWorkspace):
        entry["spotlight"] = to_jsonable(c.spotlight)
    return entry


def describe(m: Memory) -> dict[str, Any]:
    """A memory as JSON data, without drawing from a container's policy."""
    if isinstance(m, MemoryContainer):
        return {
            "name": m.name,
            "kind": m.kind,
            "policy": m.policy.value,
            "version": m.version,
            "timestamp": m.timestamp,
            "members": [describe(member) for member in m.members],
        }
    if isinstance(m, MemoryObject):
        info, evaluation, version, timestamp = m.read()
    else:
        info, evaluation, version, timestamp = m.info, m.evaluation, m.version, m.timestamp
    return {
        "name": m.name,
        "kind": m.kind,
        "info": to_jsonable(info),
        "evaluation": evaluation,
        "version": version,
        "timestamp": timestamp,
    }
