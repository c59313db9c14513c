"""The runtime's events: what a mind publishes, in order, and nothing when nobody listens."""

from __future__ import annotations

import logging
import threading
import time

import pytest

from triune import Codelet, GlobalWorkspace, Mind, codelet
from triune.core import (
    CoalitionsFormed,
    CodeletFailed,
    CodeletRan,
    CodeletSkipped,
    Event,
    MemoryObject,
    MemoryWritten,
    StepBegun,
    StepEnded,
    WorkspaceBroadcast,
)


class Quiet(Codelet):
    """Never above its threshold."""

    def calculate_activation(self) -> float:
        return 0.2

    def proc(self) -> None:
        raise AssertionError("a codelet below its threshold does not run")


def pipeline() -> Mind:
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.create_memory_object("y", 0)
    mind.create_memory_object("z", 0)

    @codelet(inputs=["x"], outputs=["x"])
    def count(x: int) -> int:
        return x + 1

    @codelet(inputs=["y"], outputs=["z"], on_change=True)
    def echo(y: int) -> int:
        return y  # nobody writes y: after its first turn it waits

    @codelet()
    def broken() -> None:
        raise ValueError("boom")

    mind.insert_codelet(count)
    mind.insert_codelet(echo)
    mind.insert_codelet(Quiet("quiet", threshold=0.5))
    mind.insert_codelet(broken)
    return mind


def describe(event: Event) -> tuple[object, ...]:
    detail = getattr(event, "codelet", None)
    extra = getattr(event, "reason", None)
    return (event.kind, event.step, detail, extra)


def test_a_stepped_cycle_publishes_every_turn_in_order() -> None:
    mind = pipeline()
    seen: list[Event] = []
    turns = [StepBegun, StepEnded, CodeletRan, CodeletSkipped, CodeletFailed]
    mind.events.subscribe(seen.append, kinds=turns)
    mind.run(2)
    assert [describe(e) for e in seen] == [
        ("step_begun", 1, None, None),
        ("codelet_ran", 1, "count", None),
        ("codelet_ran", 1, "echo", None),  # an on-change codelet runs on its first turn
        ("codelet_skipped", 1, "quiet", "below threshold"),
        ("codelet_failed", 1, "broken", None),
        ("step_ended", 1, None, None),
        ("step_begun", 2, None, None),
        ("codelet_ran", 2, "count", None),
        ("codelet_skipped", 2, "echo", "no new input"),
        ("codelet_skipped", 2, "quiet", "below threshold"),
        ("codelet_failed", 2, "broken", None),
        ("step_ended", 2, None, None),
    ]
    assert [e.sequence for e in seen] == sorted(e.sequence for e in seen)
    assert all(isinstance(e.time, float) for e in seen)
    ran = [e for e in seen if isinstance(e, CodeletRan)]
    assert all(e.seconds >= 0 for e in ran)
    failed = [e for e in seen if isinstance(e, CodeletFailed)]
    assert [f.failure.message for f in failed] == ["boom", "boom"]
    assert failed[0].failure is mind.errors[0]


def test_every_write_is_published_with_its_writer_and_value() -> None:
    mind = pipeline()
    writes: list[MemoryWritten] = []
    mind.events.subscribe(lambda e: writes.append(e) if isinstance(e, MemoryWritten) else None)
    y = mind.memory("y")
    assert isinstance(y, MemoryObject)
    y.set(41)  # outside any codelet's turn
    mind.run(2)
    late = mind.create_memory_object("late", "")  # created while observed: followed too
    late.set("hello")
    assert [(w.memory, w.version, w.writer, w.value, w.step) for w in writes] == [
        ("y", 1, None, 41, 0),
        ("x", 1, "count", 1, 1),
        ("z", 1, "echo", 41, 1),
        ("x", 2, "count", 2, 2),  # echo waits in step 2: y was not written after its first turn
        ("late", 1, None, "hello", 2),
    ]


def test_kinds_filter_and_unsubscribing_stops_the_events() -> None:
    mind = pipeline()
    steps: list[Event] = []
    unsubscribe = mind.events.subscribe(steps.append, kinds=[StepBegun, StepEnded])
    mind.step()
    assert [e.kind for e in steps] == ["step_begun", "step_ended"]
    assert mind.events.active
    unsubscribe()
    unsubscribe()  # twice does nothing
    mind.step()
    assert len(steps) == 2 and not mind.events.active


def test_events_change_nothing_in_the_run() -> None:
    plain, observed = pipeline(), pipeline()
    observed.events.subscribe(lambda event: None)
    plain.run(5)
    observed.run(5)
    assert plain.snapshot()["memories"] == observed.snapshot()["memories"]
    assert plain.failure_count == observed.failure_count == 5


def test_a_subscriber_that_raises_is_logged_and_the_others_still_hear(
    caplog: pytest.LogCaptureFixture,
) -> None:
    mind = pipeline()
    heard: list[Event] = []

    def broken(event: Event) -> None:
        raise RuntimeError("subscriber bug")

    mind.events.subscribe(broken)
    mind.events.subscribe(heard.append)
    with caplog.at_level(logging.ERROR, logger="triune.mind"):
        mind.step()
    assert "an event subscriber raised on step_begun" in caplog.text
    assert heard[0].kind == "step_begun" and heard[-1].kind == "step_ended"


def test_real_time_turns_publish_without_a_step() -> None:
    mind = Mind()
    mind.create_memory_object("x", 0)

    @codelet(inputs=["x"], outputs=["x"], period=0.001)
    def count(x: int) -> int:
        return x + 1

    mind.insert_codelet(count)
    ran: list[Event] = []
    lock = threading.Lock()

    def keep(event: Event) -> None:
        with lock:
            ran.append(event)

    mind.events.subscribe(keep, kinds=[CodeletRan])
    with mind.running():
        deadline = time.monotonic() + 10
        while len(ran) < 5 and time.monotonic() < deadline:
            time.sleep(0.005)
    assert len(ran) >= 5 and all(isinstance(e, CodeletRan) for e in ran)
    assert all(e.step is None and getattr(e, "codelet", None) == "count" for e in ran)
    assert not any(isinstance(e, CodeletSkipped) for e in ran)


def sense_and_spotlight() -> Mind:
    mind = Mind(seed=0)
    mind.create_memory_object("percept", 0)
    mind.create_memory_object("other", 0)

    @codelet(outputs=["percept"])
    def sense() -> int:
        return 1

    mind.insert_codelet(sense)
    mind.insert_codelet(GlobalWorkspace())
    return mind


def test_the_workspace_publishes_each_broadcast() -> None:
    mind = sense_and_spotlight()
    broadcasts: list[Event] = []
    mind.events.subscribe(broadcasts.append, kinds=[WorkspaceBroadcast])
    mind.run(2)
    assert [e.step for e in broadcasts] == [1, 2]
    first = broadcasts[0]
    assert isinstance(first, WorkspaceBroadcast) and first.workspace == "global_workspace"
    assert first.spotlight.coalition == ("sense",) and first.spotlight.contents == ("percept",)


def test_coalitions_are_published_when_worked_out_afresh_only() -> None:
    mind = sense_and_spotlight()
    formed: list[Event] = []
    mind.events.subscribe(formed.append, kinds=[CoalitionsFormed])
    mind.run(3)  # the wiring stays: worked out once, in the first broadcast
    assert [e.step for e in formed] == [1]
    mind.rewire("sense", outputs=["other"])
    mind.run(2)
    assert [e.step for e in formed] == [1, 4]
    last = formed[-1]
    assert isinstance(last, CoalitionsFormed)
    assert [co.names for co in last.coalitions] == [("sense",), ("global_workspace",)]


def observed(mind: Mind) -> bool:
    return mind.observed_turns  # read afresh: the type checker keeps no narrowing across calls


def test_a_mind_observes_its_turns_only_when_someone_wants_turn_or_write_events() -> None:
    mind = pipeline()
    ended: list[Event] = []
    stop_steps = mind.events.subscribe(ended.append, kinds=[StepEnded])
    assert mind.events.wants(StepEnded) and not mind.events.wants(CodeletRan)
    assert not observed(mind)  # the plain turns run: nobody hears them
    mind.run(2)
    assert [e.step for e in ended] == [1, 2]
    writes: list[Event] = []
    stop_writes = mind.events.subscribe(writes.append, kinds=[MemoryWritten])
    assert observed(mind)
    mind.step()
    # step 3: count writes x; echo waits (nobody writes y after its first turn)
    assert [(e.memory, e.writer) for e in writes if isinstance(e, MemoryWritten)] == [
        ("x", "count")
    ]
    stop_writes()
    assert not observed(mind)
    writes.clear()
    mind.step()
    assert writes == [] and ended[-1].step == 4
    stop_steps()
    assert not mind.events.active and not mind.events.wants(StepEnded)
