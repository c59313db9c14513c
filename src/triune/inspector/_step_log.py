"""What each step of a mind did, kept for the inspector's page: its recent history in memory."""

from __future__ import annotations

import struct
import threading
from collections import deque
from collections.abc import Callable, Iterator
from typing import Any, cast

from triune._checks import whole
from triune._jsonable import to_jsonable
from triune.core import (
    Event,
    Memory,
    MemoryObject,
    Mind,
    TurnsTaken,
    WorkspaceBroadcast,
    written_value,
)
from triune.inspector._kept import PLAIN, PLAIN_TYPES, Kept, Written, outcome_text

KEEP = 10_000
"""How many recent steps a :class:`StepLog` keeps."""
CHECKPOINT = 100
"""Every this many steps a :class:`StepLog` notes every memory's last write, so that the
values at any step are a merge of fewer than this many steps."""
_VERSION = struct.Struct("q")
SHARED = 1_000
"""How many distinct lists of names (codelets, memories, writers) a :class:`StepLog` shares
among its steps before it starts sharing afresh."""


class StepLog:
    """The recent steps of a stepped mind, one summary each, heard from its events.

    It asks for the digest of each step (:class:`~triune.core.TurnsTaken`) and the
    workspace broadcasts, not for an event per turn, so a mind it follows keeps nearly all
    its speed. A summary (:meth:`latest`, :meth:`at`) is JSON data: ``step``; ``time``;
    ``outcomes`` (for each codelet that had its turn: ``"ran"``, the reason it was skipped,
    or ``"failed: <type>: <message>"``); ``seconds`` (how long each turn that ran took);
    ``writes`` (each memory written, with its ``value``, ``version`` and ``writer`` at the end
    of the step); ``spotlights``; and ``activations`` (each codelet's activation and
    threshold at the end of the step).

    Args:
        mind: The mind to follow.
        keep: How many recent steps to keep (older ones are dropped; a trace store keeps
            them all).
    """

    def __init__(self, mind: Mind, keep: int = KEEP) -> None:
        self.mind = mind
        self.steps: deque[Kept] = deque(maxlen=whole(keep, "step log", "keep", 1))
        """The recent steps, oldest first."""
        self.changed = threading.Condition()
        self.on_keep: Callable[[], None] | None = None
        """Called (in the mind's thread) each time a step is kept: a server wakes its streams."""
        self._every = min(CHECKPOINT, self.steps.maxlen or 1)
        self._unnoted = 0
        self._merged: dict[str, tuple[Any, int, str | None]] = {}  # up to the last checkpoint
        self._checkpoints: deque[tuple[int, dict[str, tuple[Any, int, str | None]]]] = deque(
            maxlen=(self.steps.maxlen or 1) // self._every + 2
        )
        self._spotlights: list[Any] = []
        self._shared: dict[tuple[Any, ...], tuple[Any, ...]] = {}
        self._memories: dict[str, Memory] = {}  # every memory by name, looked up again on a miss
        self._plain: frozenset[str] = frozenset()  # those that are plain memory objects
        self._unsubscribe = self._follow()

    def _follow(self) -> Any:
        return self.mind.events.subscribe(self._heard, [TurnsTaken, WorkspaceBroadcast])

    def close(self) -> None:
        """Stop following the mind."""
        self._unsubscribe()

    def latest(self) -> dict[str, Any] | None:
        """The last step's summary, or ``None`` before the first."""
        last = self.latest_kept()
        return None if last is None else last.summary()

    def latest_kept(self) -> Kept | None:
        """The last step as kept, or ``None`` before the first."""
        with self.changed:
            return self.steps[-1] if self.steps else None

    def last_step(self) -> int | None:
        """The number of the last step kept (``None`` before the first)."""
        with self.changed:
            return self.steps[-1].step if self.steps else None

    def at(self, step: int) -> dict[str, Any] | None:
        """The summary of ``step`` if it is still kept, else ``None``."""
        kept = self._kept_at(step)
        return None if kept is None else kept.summary()

    def _kept_at(self, step: int) -> Kept | None:
        with self.changed:
            if not self.steps:
                return None
            index = step - self.steps[0].step
            return self.steps[index] if 0 <= index < len(self.steps) else None

    def wait(self, after: int, timeout: float) -> bool:
        """Wait until a step after ``after`` is kept; ``False`` on timeout."""
        with self.changed:
            return self.changed.wait_for(
                lambda: bool(self.steps) and self.steps[-1].step > after, timeout
            )

    def writes_at(self, step: int) -> dict[str, tuple[Any, int, str | None]]:
        """Every memory's last write up to the end of ``step``, by name (since the log began).

        A row is value, version, writer. Older writes than the steps kept count too: the
        log notes every memory's last write every :data:`CHECKPOINT` steps.
        """
        with self.changed:
            base: dict[str, tuple[Any, int, str | None]] = {}
            after = -1
            for at, merged in reversed(self._checkpoints):
                if at <= step:
                    base, after = merged, at
                    break
        return {**base, **self.writes_between(after, step)}

    def writes_between(self, after: int, last: int) -> dict[str, tuple[Any, int, str | None]]:
        """Every memory's last write in the steps after ``after`` up to ``last``, by name.

        Each write is a row: value, version, writer (:func:`write_json` names them).
        """
        with self.changed:
            newest_first = []
            for kept in reversed(self.steps):  # the newest are wanted: stop at the first older
                if kept.step <= after:
                    break
                if kept.step <= last:
                    newest_first.append(kept.written)
        merged: dict[str, tuple[Any, int, str | None]] = {}
        for w in reversed(newest_first):  # no dict per step: the pairs go straight in
            rows = zip(w.values, w.versions, w.writers, strict=True)
            merged.update(zip(w.names, rows, strict=True))
        return merged

    def memory_history(self, name: str) -> dict[str, list[Any]]:
        """Every kept write of memory ``name``: the steps, values, versions and writers."""
        steps: list[int] = []
        values: list[Any] = []
        versions: list[int] = []
        writers: list[str | None] = []
        version_at = _VERSION.unpack_from
        for k, i in self._listing(name, lambda k: k.columns()[0]):
            _, written, packed, written_by = k.columns()
            steps.append(k.step)
            values.append(written[i])
            versions.append(version_at(packed, 8 * i)[0])
            writers.append(written_by[i])
        return {"steps": steps, "values": values, "versions": versions, "writers": writers}

    def codelet_history(self, name: str) -> dict[str, list[Any]]:
        """Codelet ``name``'s activation, threshold and outcome at every kept step it had a turn."""
        steps: list[int] = []
        activations: list[float] = []
        thresholds: list[float] = []
        outcomes: list[str] = []
        for k, i in self._listing(name, lambda k: k.codelets):
            steps.append(k.step)
            activations.append(k.activations[i])
            thresholds.append(k.thresholds[i])
            outcomes.append(outcome_text(k.outcomes[i]))
        return {
            "steps": steps,
            "activations": activations,
            "thresholds": thresholds,
            "outcomes": outcomes,
        }

    def _listing(
        self, name: str, names_of: Callable[[Kept], tuple[str, ...]]
    ) -> Iterator[tuple[Kept, int]]:
        """Each kept step whose ``names_of`` lists ``name``, with its place in that list."""
        with self.changed:
            kept = list(self.steps)
        where: dict[int, int] = {}  # by the list's id: steps mostly share their lists
        for k in kept:
            names = names_of(k)
            i = where.get(id(names))
            if i is None:
                i = where[id(names)] = names.index(name) if name in names else -1
            if i >= 0:
                yield k, i

    def kept(self) -> tuple[int | None, int | None]:
        """The first and last steps kept (``None`` before the first)."""
        with self.changed:
            if not self.steps:
                return None, None
            return self.steps[0].step, self.steps[-1].step

    def _keep(self, kept: Kept) -> None:
        with self.changed:
            self.steps.append(kept)
            self.changed.notify_all()
            self._unnoted += 1
            if self._unnoted >= self._every:  # every step since the last note is still kept
                self._note(kept.step)
        if self.on_keep is not None:
            self.on_keep()

    def _share(self, names: tuple[Any, ...]) -> tuple[Any, ...]:
        """One tuple for the lists of names steps repeat (less memory, histories found once)."""
        shared = self._shared.setdefault(names, names)
        if len(self._shared) > SHARED:
            self._shared = {names: names}
        return shared

    def _note(self, step: int) -> None:
        """Note every memory's last write up to ``step`` (the changed lock held)."""
        since = self._checkpoints[-1][0] if self._checkpoints else -1
        news = []
        for kept in reversed(self.steps):
            if kept.step <= since:
                break
            news.append(kept.written)
        merged = self._merged
        for w in reversed(news):
            rows = zip(w.values, w.versions, w.writers, strict=True)
            merged.update(zip(w.names, rows, strict=True))
        self._checkpoints.append((step, dict(merged)))
        self._unnoted = 0

    def _heard(self, event: Event) -> None:
        if type(event) is WorkspaceBroadcast:
            self._spotlights.append(to_jsonable(event.spotlight))
            return
        assert isinstance(event, TurnsTaken)
        last_writer = dict(zip(event.written, event.writers, strict=True))  # the last counts
        names, writers = tuple(last_writer), tuple(last_writer.values())
        if not self._memories.keys() >= last_writer.keys():  # one made since: look again
            self._memories = {m.name: m for m in self.mind.memories}
            self._plain = frozenset(n for n, m in self._memories.items() if type(m) is MemoryObject)
            names = tuple(n for n in names if n in self._memories)  # a removed one: not shown
            writers = tuple(last_writer[n] for n in names)
        memories = list(map(self._memories.__getitem__, names))
        if self._plain.issuperset(names):  # the commonest: plain memory objects, read together
            values, versions = MemoryObject.values_of(cast(list[MemoryObject], memories))
        else:
            read = [written_value(m) for m in memories]
            values, versions = tuple([v for v, _ in read]), tuple([n for _, n in read])
        if not PLAIN_TYPES.issuperset(map(type, values)):  # taken now: a mutable may change
            values = tuple([v if type(v) in PLAIN else to_jsonable(v) for v in values])
        spotlights, self._spotlights = self._spotlights, []
        kept = Kept(
            event.step if event.step is not None else 0,
            (self._share(event.codelets), event.outcomes, event.seconds),
            (event.activations, event.thresholds),
            Written.of(self._share(names), values, versions, self._share(writers)),
            spotlights,
        )
        self._keep(kept)
