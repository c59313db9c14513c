"""A stepped mind's whole state as JSON data, and taking it back exactly.

The state (format ``triune-mind-state``, version 1) holds the step, every memory (an
object's info, evaluation, version and timestamp; a container's members, policy
bookkeeping and generator), and for every codelet its generator, activation, threshold,
counts and what it keeps of its own (``Codelet.state()``). Infos and codelet states are
encoded by :mod:`triune.core._state_values`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Protocol

import numpy as np

from triune._checks import is_number, is_whole
from triune._limits import brief
from triune.core._codelet import Codelet
from triune.core._memory import Memory
from triune.core._memory_container import MemoryContainer
from triune.core._memory_object import MemoryObject, Reading
from triune.core._state_values import decode, encode
from triune.core._stepped import SteppedScheduler
from triune.errors import ValidationError


class Mind(Protocol):
    """What saving and restoring read of a mind."""

    @property
    def seed(self) -> int | None: ...

    @property
    def step_count(self) -> int: ...

    @property
    def memories(self) -> tuple[Memory, ...]: ...

    @property
    def codelets(self) -> tuple[Codelet, ...]: ...

    def memory(self, name: str) -> Memory: ...

    def codelet(self, name: str) -> Codelet: ...


FORMAT = "triune-mind-state"
VERSION = 1


def save_mind(mind: Mind) -> dict[str, Any]:
    """The mind's state (see the module's description).

    Raises:
        ValidationError: a value that cannot be saved, naming the memory or codelet.
    """
    memories: dict[str, Any] = {}
    for memory in mind.memories:
        where = f"memory {memory.name!r}"
        if isinstance(memory, MemoryContainer):
            memories[memory.name] = _save_container(memory, where)
        elif isinstance(memory, MemoryObject):
            memories[memory.name] = {"kind": "object", **_save_reading(memory.read(), where)}
        else:
            raise ValidationError(f"{where}: a {memory.kind} cannot be saved")
    codelets = {c.name: _save_codelet(c) for c in mind.codelets}
    return {
        "format": FORMAT,
        "version": VERSION,
        "seed": mind.seed,
        "step": mind.step_count,
        "memories": memories,
        "codelets": codelets,
    }


def restore_mind(mind: Mind, state: Any, stepper: SteppedScheduler) -> None:
    """Take back ``state`` into ``mind``; everything is checked before anything changes.

    Raises:
        ValidationError: naming the field that is wrong.
    """
    state = _object(state, "the state")
    if state.get("format") != FORMAT:
        raise ValidationError(f"format: {brief(state.get('format'))} is not a {FORMAT}")
    if state.get("version") != VERSION:
        raise ValidationError(
            f"version: mind state version {brief(state.get('version'))} is not known "
            f"(this triune reads version {VERSION})"
        )
    step = _count(state.get("step"), "step")
    memories = _same_names(state.get("memories"), "memories", [m.name for m in mind.memories])
    codelets = _same_names(state.get("codelets"), "codelets", [c.name for c in mind.codelets])
    plans = [_plan_memory(mind, name, saved) for name, saved in memories.items()]
    codelet_plans = [_plan_codelet(mind.codelet(n), saved) for n, saved in codelets.items()]
    backup = save_mind(mind)
    try:
        for apply in plans:
            apply()
        for apply in codelet_plans:
            apply()
    except ValidationError:
        restore_mind(mind, backup, stepper)
        raise
    stepper.step_count = step


def _save_reading(reading: Reading, where: str) -> dict[str, Any]:
    return {
        "info": encode(reading.info, f"{where}: info"),
        "evaluation": reading.evaluation,
        "version": reading.version,
        "timestamp": reading.timestamp,
    }


def _save_container(container: MemoryContainer, where: str) -> dict[str, Any]:
    members: dict[str, Any] = {}
    for member in container.members:
        if not isinstance(member, MemoryObject):
            raise ValidationError(
                f"{where}: member {member.name!r} is a {member.kind}; a state saves containers "
                "of memory objects"
            )
        members[member.name] = _save_reading(member.read(), f"{where}, member {member.name!r}")
    return {
        "kind": "container",
        "policy": container.policy.value,
        **container.bookkeeping(),
        "members": members,
    }


def _save_codelet(c: Codelet) -> dict[str, Any]:
    where = f"codelet {c.name!r}"
    return {
        "activation": c.activation,
        "threshold": c.threshold,
        "proc_count": c.proc_count,
        "error_count": c.error_count,
        "rng": c.rng.bit_generator.state,
        "state": encode(c.state(), f"{where}: state"),
    }


def _plan_memory(mind: Mind, name: str, saved: Any) -> Any:
    where = f"memories.{name}"
    saved = _object(saved, where)
    memory = mind.memory(name)
    if saved.get("kind") != memory.kind:
        raise ValidationError(
            f"{where}.kind: {brief(saved.get('kind'))}, but the mind's {name!r} is a {memory.kind}"
        )
    if isinstance(memory, MemoryContainer):
        if saved.get("policy") != memory.policy.value:
            raise ValidationError(
                f"{where}.policy: {brief(saved.get('policy'))}, but the mind's container "
                f"picks by {memory.policy.value}"
            )
        members = _object(saved.get("members"), f"{where}.members")
        readings = [(n, _reading(r, f"{where}.members.{n}")) for n, r in members.items()]
        names = set(members)
        for key in ("pick", "last"):
            if saved.get(key) is not None and saved.get(key) not in names:
                raise ValidationError(f"{where}.{key}: {brief(saved.get(key))} is not a member")
        bookkeeping = {
            "version": _count(saved.get("version"), f"{where}.version"),
            "timestamp": _number(saved.get("timestamp"), f"{where}.timestamp"),
            "rng": _rng_state(memory.bookkeeping()["rng"], saved.get("rng"), f"{where}.rng"),
            "cursor": _count(saved.get("cursor"), f"{where}.cursor"),
            "pick": saved.get("pick"),
            "last": saved.get("last"),
        }
        return lambda: memory.restore(bookkeeping, readings)
    assert isinstance(memory, MemoryObject)
    reading = _reading(saved, where)
    return lambda: memory.restore(reading)


def _plan_codelet(c: Codelet, saved: Any) -> Any:
    where = f"codelets.{c.name}"
    saved = _object(saved, where)
    activation = _unit(saved.get("activation"), f"{where}.activation")
    threshold = _unit(saved.get("threshold"), f"{where}.threshold")
    proc_count = _count(saved.get("proc_count"), f"{where}.proc_count")
    error_count = _count(saved.get("error_count"), f"{where}.error_count")
    rng = _rng_state(c.rng.bit_generator.state, saved.get("rng"), f"{where}.rng")
    own = decode(_object(saved.get("state"), f"{where}.state"), f"{where}.state")

    def apply() -> None:
        c.activation, c.threshold = activation, threshold
        c.proc_count, c.error_count = proc_count, error_count
        c.rng.bit_generator.state = rng
        try:
            c.restore(own)
        except ValidationError as exc:
            raise ValidationError(f"{where}.state: {exc}") from None
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise ValidationError(f"{where}.state: does not fit the codelet: {exc!r}") from None

    return apply


def _reading(saved: Any, where: str) -> Reading:
    saved = _object(saved, where)
    if "info" not in saved:
        raise ValidationError(f"{where}.info is missing")
    return Reading(
        decode(saved["info"], f"{where}.info"),
        _number(saved.get("evaluation"), f"{where}.evaluation"),
        _count(saved.get("version"), f"{where}.version"),
        _number(saved.get("timestamp"), f"{where}.timestamp"),
    )


def _rng_state(current: Mapping[str, Any], saved: Any, where: str) -> Any:
    saved = _object(saved, where)
    if saved.get("bit_generator") != current["bit_generator"]:
        raise ValidationError(
            f"{where}.bit_generator: {brief(saved.get('bit_generator'))}, but the generator is "
            f"a {current['bit_generator']}"
        )
    trial = getattr(np.random, current["bit_generator"])()
    try:
        trial.state = saved
    except (KeyError, TypeError, ValueError, OverflowError) as exc:
        raise ValidationError(f"{where}: not a generator state: {exc!r}") from None
    return saved


def _same_names(data: Any, where: str, names: list[str]) -> dict[str, Any]:
    value = _object(data, where)
    missing = [n for n in names if n not in value]
    extra = [n for n in value if n not in names]
    if missing or extra:
        parts = []
        if missing:
            parts.append(f"the mind has {', '.join(map(repr, missing))} but the state does not")
        if extra:
            parts.append(f"the state has {', '.join(map(repr, extra))} but the mind does not")
        raise ValidationError(f"{where}: {'; '.join(parts)} (restore into a mind wired alike)")
    return value


def _object(value: Any, where: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ValidationError(f"{where}: must be an object, got {brief(value)}")
    return dict(value)


def _count(value: Any, where: str) -> int:
    if not is_whole(value) or value < 0:
        raise ValidationError(f"{where}: must be a whole number >= 0, got {brief(value)}")
    return int(value)


def _number(value: Any, where: str) -> float:
    if not is_number(value):
        raise ValidationError(f"{where}: must be a finite number, got {brief(value)}")
    return float(value)


def _unit(value: Any, where: str) -> float:
    number = _number(value, where)
    if not 0.0 <= number <= 1.0:
        raise ValidationError(f"{where}: must be in [0, 1], got {brief(value)}")
    return number
