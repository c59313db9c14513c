"""Tracer: what ran, what was written, what was broadcast, without changing the run."""

from __future__ import annotations

import pytest

from triune import Codelet, GlobalWorkspace, Mind, codelet
from triune.errors import ValidationError
from triune.trace import Tracer, format_cycle


class Boom(Codelet):
    def proc(self) -> None:
        raise KeyError("missing")


def build(seed: int = 0) -> Mind:
    mind = Mind(seed=seed)
    mind.create_memory_object("x", 0)
    mind.create_memory_object("y")
    container = mind.create_memory_container("c", "random_flat")
    container.set("a", 1)
    container.set("b", 2)
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["y"], name="inc", activation=0.5)(lambda v: v + 1)
    )
    mind.insert_codelet(codelet(inputs=["c"], name="reader", threshold=0.5)(lambda v: None))
    mind.insert_codelet(Boom("boom"))
    mind.insert_codelet(GlobalWorkspace())
    return mind


def test_a_record_says_who_ran_what_changed_and_what_was_broadcast() -> None:
    record = Tracer(build()).step()
    assert record.step == 1
    assert record.ran == ("inc", "boom", "global_workspace")
    assert record.skipped == ("reader",)
    assert [(f.codelet, f.type) for f in record.failures] == [("boom", "KeyError")]
    assert [(w.memory, w.version, w.info) for w in record.writes] == [("y", 1, 1)]
    (spotlight,) = record.spotlights
    assert spotlight.coalition == ("inc",) and spotlight.contents == ("y",)


def test_the_text_of_a_cycle() -> None:
    text = format_cycle(Tracer(build()).step())
    assert text == "\n".join(
        [
            "cycle 1",
            "  ran        inc, boom, global_workspace",
            "  skipped    reader",
            "  wrote      y = 1  (v1)",
            "  spotlight  coalition [inc] at activation 0.5",
            "  broadcast  y",
            "  FAILED     boom in proc(): KeyError: 'missing'",
        ]
    )


def test_tracing_does_not_change_the_run() -> None:
    traced, plain = build(5), build(5)
    Tracer(traced).run(10)
    plain.run(10)
    first, second = traced.snapshot(), plain.snapshot()
    for snapshot in (first, second):  # tracebacks differ by the calling frames
        del snapshot["errors"]
        for entry in snapshot["codelets"]:
            if entry["last_error"] is not None:
                del entry["last_error"]["traceback"]
    assert first == second


def test_container_writes_show_every_member() -> None:
    mind = Mind()
    container = mind.create_memory_container("c")
    mind.insert_codelet(codelet(name="w")(lambda: container.set("m", 7, evaluation=0.5)))
    (write,) = Tracer(mind).step().writes
    assert (write.memory, write.info, write.evaluation) == ("c", {"m": 7}, None)


def test_records_are_json() -> None:
    data = Tracer(build()).step().to_json()
    assert data["failures"][0]["type"] == "KeyError" and "traceback" not in data["failures"][0]


def test_the_json_line_contract_of_docs_core_md() -> None:
    from triune import Codelet, Mind
    from triune.core import GlobalWorkspace
    from triune.trace import Tracer

    class Boom(Codelet):
        def proc(self) -> None:
            self.write("out", 1)
            raise RuntimeError("boom")

    mind = Mind(seed=0)
    mind.create_memory_object("out", 0)
    mind.insert_codelet(Boom("boom", outputs=["out"]))
    mind.insert_codelet(GlobalWorkspace())
    line = Tracer(mind).step().to_json()
    assert list(line) == ["step", "ran", "skipped", "failures", "writes", "spotlights"]
    assert list(line["failures"][0]) == ["codelet", "phase", "type", "message", "step", "time"]
    assert list(line["writes"][0]) == ["memory", "version", "info", "evaluation"]
    assert list(line["spotlights"][0]) == ["step", "time", "coalition", "activation", "contents"]


def test_a_tracer_keeps_only_the_recent_cycles() -> None:
    tracer = Tracer(Mind(), keep=3)
    tracer.run(5)
    assert [r.step for r in tracer.records] == [3, 4, 5]
    with pytest.raises(ValidationError, match="keep must be a whole number >= 1, got 0"):
        Tracer(Mind(), keep=0)
