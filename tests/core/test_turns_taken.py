"""The digest of a stepped cycle: every turn and every write in one event, for those who ask."""

from __future__ import annotations

import time

from triune import Codelet, Mind, codelet
from triune.core import (
    CodeletFailure,
    CodeletRan,
    CodeletSkipped,
    Event,
    MemoryObject,
    MemoryWritten,
    Turn,
    TurnsTaken,
)
from triune.core._turn import BELOW_THRESHOLD, NO_NEW_INPUT

from .test_events import pipeline


def digests(mind: Mind) -> list[TurnsTaken]:
    heard: list[TurnsTaken] = []
    mind.events.subscribe(
        lambda e: heard.append(e) if isinstance(e, TurnsTaken) else None, kinds=[TurnsTaken]
    )
    return heard


def summarized(mind: Mind) -> bool:
    return mind.summarized_turns  # read afresh: the mind changes it when subscriptions change


def test_a_cycle_is_summed_up_turn_by_turn_with_the_memories_each_turn_wrote() -> None:
    mind = pipeline()
    heard = digests(mind)
    mind.step()
    (first,) = heard
    assert first.step == 1
    assert first.codelets == ("count", "echo", "quiet", "broken")
    ran, echoed, quiet, broken = first.outcomes
    assert ran is None and echoed is None and quiet == BELOW_THRESHOLD
    assert isinstance(broken, CodeletFailure) and broken.type == "ValueError"
    assert broken.message == "boom"
    assert first.thresholds == (0.0, 0.0, 0.5, 0.0)
    assert first.activations == (0.0, 0.0, 0.2, 0.0)
    assert first.written == ("x", "z") and first.writers == ("count", "echo")
    assert all(s >= 0.0 for s in first.seconds) and len(first.seconds) == 4
    mind.step()
    second = heard[1]
    assert second.outcomes[1] == NO_NEW_INPUT  # nobody wrote y: echo waits
    assert second.written == ("x",) and second.writers == ("count",)


def test_a_write_between_cycles_has_no_writer_and_wakes_an_on_change_codelet() -> None:
    mind = pipeline()
    heard = digests(mind)
    mind.step()
    y = mind.memory("y")
    assert isinstance(y, MemoryObject)
    y.set(5)  # outside any turn
    mind.step()
    assert heard[1].written == ("y", "x", "z")
    assert heard[1].writers == (None, "count", "echo")
    assert heard[1].outcomes[1] is None  # echo ran: its input was written
    assert mind.memory("z").info == 5


def test_turns_gives_each_turn_with_what_it_wrote() -> None:
    mind = pipeline()
    heard = digests(mind)
    mind.step()
    count, echo, quiet, broken = heard[0].turns()
    assert count == Turn("count", None, heard[0].seconds[0], 0.0, 0.0, ("x",))
    assert echo.wrote == ("z",) and quiet.wrote == () and broken.wrote == ()
    assert quiet.outcome == BELOW_THRESHOLD and quiet.activation == 0.2


def test_the_digest_goes_only_to_those_who_name_it() -> None:
    mind = pipeline()
    everything: list[Event] = []
    stop = mind.events.subscribe(everything.append)
    assert not mind.events.wants(TurnsTaken) and not summarized(mind)
    mind.step()
    assert not any(isinstance(e, TurnsTaken) for e in everything)
    stop()
    heard = digests(mind)
    assert mind.events.wants(TurnsTaken) and summarized(mind)
    assert not mind.observed_turns  # no event per turn is built for a digest
    mind.step()
    assert len(heard) == 1


def test_the_digest_says_what_the_turn_and_write_events_say() -> None:
    mind = pipeline()
    turns: list[Event] = []
    mind.events.subscribe(turns.append, kinds=[CodeletRan, CodeletSkipped, MemoryWritten])
    heard = digests(mind)
    mind.run(3)
    for step, digest in enumerate(heard, start=1):
        events = [e for e in turns if e.step == step]
        ran = [e.codelet for e in events if isinstance(e, CodeletRan)]
        skipped = {e.codelet: e.reason for e in events if isinstance(e, CodeletSkipped)}
        writes = [(e.memory, e.writer) for e in events if isinstance(e, MemoryWritten)]
        assert ran == [
            c for c, o in zip(digest.codelets, digest.outcomes, strict=True) if o is None
        ]
        assert skipped == {
            c: o
            for c, o in zip(digest.codelets, digest.outcomes, strict=True)
            if isinstance(o, str)
        }
        assert writes == list(zip(digest.written, digest.writers, strict=True))


def test_a_codelet_removed_during_the_cycle_had_no_turn() -> None:
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)

    class Remover(Codelet):
        def proc(self) -> None:
            mind.remove_codelet("later")

    mind.insert_codelet(Remover("remover"))

    @codelet(outputs=["x"])
    def later() -> int:
        return 1

    mind.insert_codelet(later)
    heard = digests(mind)
    mind.step()
    assert heard[0].codelets == ("remover",) and heard[0].outcomes == (None,)
    assert heard[0].written == () and mind.memory("x").info == 0


def test_summing_up_changes_nothing_in_the_run() -> None:
    plain, summed = pipeline(), pipeline()
    digests(summed)
    plain.run(5)
    summed.run(5)
    assert plain.snapshot() == summed.snapshot()


def test_no_write_is_noted_for_a_digest_while_the_mind_runs_in_real_time() -> None:
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["x"], name="inc", period=0.001)(lambda v: v + 1)
    )
    heard = digests(mind)
    with mind.running():
        deadline = time.monotonic() + 10
        while mind.memory("x").info < 50:  # a watchdog, not a timing
            assert time.monotonic() < deadline
            time.sleep(0.005)
    mind.step()  # the writes of the real-time run are not this cycle's
    assert heard[-1].written == ("x",) and heard[-1].writers == ("inc",)


def odd_turns_mind() -> Mind:
    """A turn that runs, one below its threshold, one that fails, one on change (no new input
    after its first turn)."""
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.create_memory_object("y", 0)
    mind.create_memory_object("idle", 0)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
    low = codelet(outputs=["y"], name="low")(lambda: 1)
    low.threshold = 0.5
    mind.insert_codelet(low)

    @codelet(inputs=["x"], name="fails")
    def fails(x: int) -> None:
        raise ValueError(f"x is {x}")

    mind.insert_codelet(fails)
    mind.insert_codelet(
        codelet(inputs=["idle"], outputs=["y"], name="waits", on_change=True)(lambda v: v + 1)
    )
    return mind


def test_the_digest_alone_says_what_it_says_beside_the_turn_events() -> None:
    alone, beside = odd_turns_mind(), odd_turns_mind()
    beside.events.subscribe(lambda event: None, kinds=[CodeletRan])  # each turn observed
    heard, heard_beside = digests(alone), digests(beside)
    alone.run(3)
    beside.run(3)

    def shown(d: TurnsTaken) -> tuple[object, ...]:
        failures = tuple(None if isinstance(o, str | None) else str(o) for o in d.outcomes)
        plain = tuple(o if isinstance(o, str | None) else "failed" for o in d.outcomes)
        return d.step, d.codelets, plain, failures, d.written, d.writers, d.activations

    assert [shown(d) for d in heard] == [shown(d) for d in heard_beside]
    assert heard[0].outcomes[1] == BELOW_THRESHOLD and heard[1].outcomes[3] == NO_NEW_INPUT
    assert heard[0].outcomes[0] is None and not isinstance(heard[0].outcomes[2], str | None)
    assert alone.failure_count == beside.failure_count == 3
