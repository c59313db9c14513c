"""MemoryContainer: several memories under one name, read through a policy."""

from __future__ import annotations

import threading
import time
from typing import Any

import numpy as np

from triune._seeding import derive_rng
from triune.core._memory import Memory, Observer, check_name
from triune.core._memory_object import Clock, MemoryObject, Reading
from triune.core._policy import Policy, choose
from triune.errors import ValidationError, WiringError


class MemoryContainer(Memory):
    """Several memories under one name; reading returns the info of the one the policy picks.

    This is CST's mechanism for *dynamic subsumption*: several codelets each
    write their own member, with an evaluation saying how much it matters, and
    readers of the container see the member the policy picks.

    - :attr:`Policy.MAX` / :attr:`Policy.MIN`: the member with the highest /
      lowest evaluation. Ties are broken by the container's seeded generator and
      the choice is kept until the next write to the container or any member.
    - :attr:`Policy.RANDOM_FLAT` / :attr:`Policy.RANDOM_PROPORTIONAL`: a fresh draw
      at every read, from the seeded generator.
    - :attr:`Policy.ITERATE`: each read moves to the next member, in insertion order.

    The container's :attr:`version` counts the writes to any member plus the
    changes of membership, so a codelet that runs on change sees both.

    Args:
        name: The container's name.
        policy: How a member is picked (a :class:`Policy` or its string value).
        seed: Seed of the generator that breaks ties and draws; a mind passes one
            derived from its own seed and the container's name.
        clock: Timestamps of membership changes and of members created here.

    Examples:
        >>> c = MemoryContainer("plan", policy="max", seed=0)
        >>> _ = c.set("explore", "walk", evaluation=0.2)
        >>> _ = c.set("eat", "bite", evaluation=0.9)
        >>> c.info
        'bite'
    """

    __slots__ = (
        "_cache",
        "_cache_version",
        "_clock",
        "_cursor",
        "_last",
        "_members",
        "_policy",
        "_rng",
    )

    kind = "container"

    def __init__(
        self,
        name: str,
        policy: Policy | str = Policy.MAX,
        *,
        seed: int | None = None,
        rng: np.random.Generator | None = None,
        clock: Clock = time.time,
    ) -> None:
        self._name = check_name(name, "memory container")
        self._policy = Policy.parse(policy, f"memory container {self._name!r}")
        self._rng = rng if rng is not None else derive_rng(seed, "container", self._name)
        self._clock = clock
        self._members: list[Memory] = []
        self._version = 0
        self._timestamp = clock()
        self._lock = threading.RLock()
        self._observers: tuple[Observer, ...] = ()
        self._cache: Memory | None = None
        self._cache_version = -1
        self._cursor = 0
        self._last: Memory | None = None

    @property
    def policy(self) -> Policy:
        """How a member is picked."""
        return self._policy

    @property
    def members(self) -> tuple[Memory, ...]:
        """The members, in insertion order."""
        return tuple(self._members)

    @property
    def info(self) -> Any:
        """The info of the member the policy picks now; ``None`` when empty."""
        member = self.pick()
        return None if member is None else member.info

    @property
    def evaluation(self) -> float:
        """The evaluation of the member returned by the latest read (0.0 when empty).

        Reading the evaluation does not draw again or move an iteration forward;
        before any read it picks a member as :attr:`info` would.
        """
        with self._lock:
            member = self._last if self._last in self._members else self.pick()
            return 0.0 if member is None else member.evaluation

    @property
    def last_picked(self) -> Memory | None:
        """The member the latest pick returned, if it is still a member (reading it draws none)."""
        with self._lock:
            return self._last if self._last in self._members else None

    def use_clock(self, clock: Clock) -> None:
        """Stamp membership changes, and the writes of every member, with ``clock`` from now on."""
        with self._lock:
            self._clock = clock
            members = tuple(self._members)
        for member in members:
            member.use_clock(clock)

    def pick(self) -> Memory | None:
        """Return the member the policy picks now, or ``None`` when the container is empty."""
        with self._lock:
            members = self._members
            if not members:
                return None
            policy = self._policy
            if policy is Policy.ITERATE:
                index = self._cursor % len(members)
                self._cursor = index + 1
                member = members[index]
            elif policy is Policy.MAX or policy is Policy.MIN:
                if self._cache_version != self._version or self._cache not in members:
                    values = [m.evaluation for m in members]
                    self._cache = members[choose(values, policy, self._rng)]
                    self._cache_version = self._version
                member = self._cache
            else:
                member = members[choose([m.evaluation for m in members], policy, self._rng)]
            self._last = member
            return member

    def member(self, name: str) -> Memory:
        """Return the member called ``name``.

        Raises:
            WiringError: no member has that name; the message lists the members.
        """
        for m in self._members:
            if m.name == name:
                return m
        names = ", ".join(m.name for m in self._members) or "none"
        raise WiringError(
            f"memory container {self._name!r} has no member {name!r}; members: {names}"
        )

    def add(self, memory: Memory) -> Memory:
        """Add an existing memory as a member and return it.

        Raises:
            WiringError: a member with the same name is already there.
        """
        if memory is self:
            raise ValidationError(f"memory container {self._name!r} cannot contain itself")
        with self._lock:
            self._add_locked(memory)
        self._notify()
        return memory

    def set(self, member: str, info: Any, evaluation: float | None = None) -> MemoryObject:
        """Write ``info`` (and ``evaluation``) into the member called ``member``.

        The member is created, as a :class:`MemoryObject`, if it does not exist
        yet: this is how a codelet publishes its proposal into a container.

        Raises:
            WiringError: the member exists and is not a memory object.
        """
        with self._lock:
            existing = next((m for m in self._members if m.name == member), None)
            if existing is None:
                created = MemoryObject(
                    member, info, 0.0 if evaluation is None else evaluation, clock=self._clock
                )
                self._add_locked(created)
        if existing is None:
            self._notify()
            return created
        if not isinstance(existing, MemoryObject):
            raise WiringError(
                f"memory container {self._name!r}: member {member!r} is a {existing.kind}, "
                "write to it directly"
            )
        existing.set(info, evaluation)
        return existing

    def remove(self, member: str | Memory) -> None:
        """Remove a member, by name or by object.

        Raises:
            WiringError: there is no such member.
        """
        with self._lock:
            target = self.member(member) if isinstance(member, str) else member
            if target not in self._members:
                raise WiringError(f"memory container {self._name!r} has no member {target.name!r}")
            self._members.remove(target)
            target.remove_observer(self._on_member_write)
            self._touch()
        self._notify()

    def bookkeeping(self) -> dict[str, Any]:
        """What a saved state needs besides the members' readings, as JSON data.

        Version, timestamp, the generator's state, the iteration cursor, and the names of the
        member a max/min pick holds and of the member read last.
        """
        with self._lock:
            held = self._cache if self._cache_version == self._version else None
            return {
                "version": self._version,
                "timestamp": self._timestamp,
                "rng": self._rng.bit_generator.state,
                "cursor": self._cursor,
                "pick": None if held is None else held.name,
                "last": None if self._last is None else self._last.name,
            }

    def restore(self, bookkeeping: dict[str, Any], members: list[tuple[str, Reading]]) -> None:
        """Take back a saved state: these members' readings, then :meth:`bookkeeping`'s values.

        Observers are not notified. A member that exists is kept and restored, one that is
        missing is created (as a memory object), one that is not named is removed.

        Raises:
            WiringError: a named member exists but is not a memory object.
        """
        with self._lock:
            existing = {m.name: m for m in self._members}
            kept: list[Memory] = []
            for name, reading in members:
                member = existing.pop(name, None)
                if member is None:
                    member = MemoryObject(name, clock=self._clock)
                    member.add_observer(self._on_member_write)
                elif not isinstance(member, MemoryObject):
                    raise WiringError(
                        f"memory container {self._name!r}: member {name!r} is a {member.kind}, "
                        "which a state cannot restore"
                    )
                member.restore(reading)
                kept.append(member)
            for dropped in existing.values():
                dropped.remove_observer(self._on_member_write)
            by_name = {m.name: m for m in kept}
            self._members = kept
            self._version = int(bookkeeping["version"])
            self._timestamp = float(bookkeeping["timestamp"])
            self._rng.bit_generator.state = bookkeeping["rng"]
            self._cursor = int(bookkeeping["cursor"])
            self._cache = by_name.get(bookkeeping["pick"])
            self._cache_version = self._version if self._cache is not None else -1
            self._last = by_name.get(bookkeeping["last"])

    def _add_locked(self, memory: Memory) -> None:
        if any(m.name == memory.name for m in self._members):
            raise WiringError(
                f"memory container {self._name!r} already has a member {memory.name!r}"
            )
        self._members.append(memory)
        memory.add_observer(self._on_member_write)
        self._touch()

    def _touch(self, now: float | None = None) -> None:
        self._version += 1
        self._timestamp = self._clock() if now is None else now

    def _on_member_write(self, _member: Memory) -> None:
        now = self._clock()  # read outside the lock, as MemoryObject.set does
        with self._lock:
            self._touch(now)
        self._notify()

    def _notify(self) -> None:
        for observer in self._observers:
            observer(self)


def written_value(memory: Memory) -> tuple[Any, int]:
    """A memory's info and version as a write event carries them.

    A memory object's info (the object itself); a container's, each member's info by name
    (no member is picked).
    """
    if isinstance(memory, MemoryObject):
        info, _, version, _ = memory.read()
        return info, version
    assert isinstance(memory, MemoryContainer)
    members = {m.name: m.info for m in memory.members if not isinstance(m, MemoryContainer)}
    return members, memory.version
