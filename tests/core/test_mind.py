"""Mind: memories, codelets, groups, stepped mode, failures and snapshots."""

from __future__ import annotations

import json

import pytest

from triune import Codelet, Group, Mind, codelet
from triune.core import InProcessStore
from triune.errors import StateError, ValidationError, WiringError


class Append(Codelet):
    """Appends its name to the ``log`` memory: shows the order of a cycle."""

    def proc(self) -> None:
        self.write("log", [*self.read("log"), self.name])


class Boom(Codelet):
    def proc(self) -> None:
        raise ValueError(f"boom at {self.mind.step_count if self.mind else '?'}")


def test_memories_are_created_found_and_listed() -> None:
    mind = Mind()
    a = mind.create_memory_object("a", 1, 0.5, group=Group.PERCEPTION)
    c = mind.create_memory_container("c", "min")
    assert mind.memory("a") is a and mind.memory("c") is c
    assert mind.memories == (a, c)
    assert isinstance(mind.raw_memory, InProcessStore)
    assert mind.group("perception").memories == (a,)


def test_duplicate_and_missing_memories_fail_with_their_names() -> None:
    mind = Mind()
    mind.create_memory_object("a")
    with pytest.raises(WiringError, match="a memory called 'a' already exists"):
        mind.create_memory_container("a")
    with pytest.raises(WiringError, match="there is no memory 'b'; memories: a"):
        mind.memory("b")


def test_the_standard_groups_exist_and_users_add_their_own() -> None:
    mind = Mind()
    assert mind.group_names == (
        "body_interface",
        "perception",
        "memory",
        "consciousness",
        "central_executive",
        "language",
    )
    mind.create_group("motivation")
    c = mind.insert_codelet(codelet(lambda: None), group="motivation")
    assert mind.group("motivation").codelets == (c,)
    assert "motivation" in mind.group_names[6:]
    with pytest.raises(WiringError, match="group 'motivation' already exists"):
        mind.create_group("motivation")


def test_an_unknown_group_is_rejected_listing_the_groups() -> None:
    mind = Mind()
    with pytest.raises(
        ValidationError,
        match=r"codelet 'x': there is no group 'perceptoin'; groups: body_interface, perception",
    ):
        mind.insert_codelet(codelet(name="x")(lambda: None), group="perceptoin")
    with pytest.raises(ValidationError, match="memory object 'm': there is no group 'nope'"):
        mind.create_memory_object("m", group="nope")
    assert mind.codelets == () and mind.memories == ()


def test_a_missing_input_fails_at_wiring_time_naming_the_codelet_and_the_memory() -> None:
    mind = Mind()
    mind.create_memory_object("sensor")
    with pytest.raises(
        WiringError,
        match=(
            "codelet 'perception' asks for input 'sensr', "
            "but the mind has no memory called 'sensr'; memories: sensor"
        ),
    ):
        mind.insert_codelet(Append("perception", inputs=["sensr"]))
    with pytest.raises(WiringError, match="codelet 'perception' asks for output 'percept'"):
        mind.insert_codelet(Append("perception", inputs=["sensor"], outputs=["percept"]))
    assert mind.codelets == ()


def test_a_memory_of_another_mind_is_refused() -> None:
    other = Mind().create_memory_object("x")
    mind = Mind()
    mind.create_memory_object("x")
    with pytest.raises(WiringError, match="'x' is not this mind's memory"):
        mind.insert_codelet(Append(inputs=[other]))


def test_codelet_names_are_unique_and_a_codelet_lives_in_one_mind() -> None:
    mind = Mind()
    mind.create_memory_object("log", [])
    first = mind.insert_codelet(Append("a", outputs=["log"]))
    with pytest.raises(WiringError, match="already has a codelet called 'a'"):
        mind.insert_codelet(Append("a", outputs=["log"]))
    with pytest.raises(StateError, match="already inserted in a mind"):
        Mind().insert_codelet(first)


def test_a_cycle_runs_codelets_once_each_in_insertion_order() -> None:
    mind = Mind()
    log = mind.create_memory_object("log", [])
    for name in ["third", "first", "second"]:
        mind.insert_codelet(Append(name, outputs=["log"]))
    assert mind.step() == 1
    assert log.info == ["third", "first", "second"]
    mind.run(steps=2)
    assert log.info == ["third", "first", "second"] * 3 and mind.step_count == 3


def test_codelets_see_the_writes_of_earlier_codelets_in_the_same_cycle() -> None:
    mind = Mind()
    mind.create_memory_object("x", 0)
    y = mind.create_memory_object("y", 0)
    z = mind.create_memory_object("z", 0)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["y"], name="f")(lambda v: v + 1))
    mind.insert_codelet(codelet(inputs=["y"], outputs=["z"], name="g")(lambda v: v * 10))
    mind.step()
    assert (y.info, z.info) == (1, 10)


def test_timestamps_are_cycle_numbers_in_stepped_mode() -> None:
    mind = Mind()
    x = mind.create_memory_object("x")
    mind.insert_codelet(codelet(outputs=["x"])(lambda: 1))
    assert x.timestamp == 0.0
    mind.run(3)
    assert x.timestamp == 3.0 and mind.now() == 3.0


def test_on_change_codelets_run_first_and_then_only_after_an_input_write() -> None:
    mind = Mind()
    x = mind.create_memory_object("x", 0)
    calls: list[int] = []
    c = mind.insert_codelet(codelet(inputs=["x"], on_change=True)(calls.append))
    mind.run(3)
    assert calls == [0]
    x.set(5)
    mind.run(3)
    assert calls == [0, 5] and c.proc_count == 2


def test_a_failing_codelet_is_recorded_and_the_mind_keeps_running() -> None:
    mind = Mind()
    log = mind.create_memory_object("log", [])
    boom = mind.insert_codelet(Boom("boom"))
    mind.insert_codelet(Append("after", outputs=["log"]))
    mind.run(3)
    assert log.info == ["after"] * 3
    assert boom.error_count == 3 and boom.proc_count == 3
    assert mind.failure_count == 3
    first = mind.errors[0]
    assert (first.codelet, first.phase, first.type, first.message, first.step) == (
        "boom",
        "proc",
        "ValueError",
        "boom at 1",
        1,
    )
    assert "Traceback (most recent call last)" in first.traceback
    assert "raise ValueError" in first.traceback
    assert first.time is None
    assert boom.last_error is mind.errors[-1] and boom.last_error.step == 3
    assert str(first) == "codelet 'boom' raised in proc() at step 1: ValueError: boom at 1"


def test_the_failure_log_is_bounded_but_the_count_is_not() -> None:
    mind = Mind(error_log=2)
    mind.insert_codelet(Boom("boom"))
    mind.run(5)
    assert [f.step for f in mind.errors] == [4, 5] and mind.failure_count == 5
    mind.clear_errors()
    assert mind.errors == () and mind.failure_count == 5


def test_the_first_failure_of_a_codelet_is_logged_as_a_warning(
    caplog: pytest.LogCaptureFixture,
) -> None:
    mind = Mind()
    mind.insert_codelet(Boom("boom"))
    with caplog.at_level("WARNING", logger="triune"):
        mind.run(3)
    warnings = [r for r in caplog.records if r.levelname == "WARNING"]
    assert (
        len(warnings) == 1
        and "codelet 'boom' raised in proc() at step 1" in warnings[0].getMessage()
    )


def test_codelets_can_be_removed_and_memories_in_use_cannot() -> None:
    mind = Mind()
    mind.create_memory_object("log", [])
    a = mind.insert_codelet(Append("a", outputs=["log"]), group=Group.MEMORY)
    with pytest.raises(WiringError, match="memory 'log' is still used by codelets: a"):
        mind.remove_memory("log")
    assert mind.remove_codelet("a") is a
    assert a.mind is None and mind.codelets == () and mind.group("memory").codelets == ()
    mind.remove_memory("log")
    assert mind.memories == ()
    with pytest.raises(WiringError, match="there is no codelet 'a'"):
        mind.remove_codelet(a)


def test_a_codelet_inserted_during_a_cycle_runs_from_the_next_one() -> None:
    mind = Mind()
    log = mind.create_memory_object("log", [])

    class Spawner(Codelet):
        def proc(self) -> None:
            mind = self.mind
            if isinstance(mind, Mind) and mind.step_count == 1:  # a codelet that builds
                mind.insert_codelet(Append("child", outputs=["log"]))

    mind.insert_codelet(Spawner())
    mind.run(3)
    assert log.info == ["child", "child"]


def test_a_codelet_removed_during_a_cycle_does_not_run_in_it() -> None:
    mind = Mind()
    log = mind.create_memory_object("log", [])
    mind.insert_codelet(codelet(name="killer")(lambda: mind.remove_codelet("victim")))
    mind.insert_codelet(Append("victim", outputs=["log"]))
    mind.step()
    assert log.info == []


def test_rewire_changes_inputs_and_outputs() -> None:
    mind = Mind()
    mind.create_memory_object("a", 1)
    mind.create_memory_object("b", 2)
    out = mind.create_memory_object("out")
    c = mind.insert_codelet(codelet(inputs=["a"], outputs=["out"], name="copy")(lambda v: v))
    mind.rewire(c, inputs=["b"])
    mind.step()
    assert out.info == 2
    with pytest.raises(WiringError, match="asks for input 'zzz'"):
        mind.rewire("copy", inputs=["zzz"])
    assert [m.name for m in c.inputs] == ["b"]


def test_run_rejects_bad_step_counts() -> None:
    with pytest.raises(ValidationError, match="steps must be a whole number >= 0, got -1"):
        Mind().run(-1)


@pytest.mark.parametrize("seed", [-1, 1.5, "0", True])
def test_a_bad_seed_is_rejected(seed: object) -> None:
    with pytest.raises(ValidationError, match=r"seed \(or None\) must be a whole number >= 0"):
        Mind(seed=seed)  # type: ignore[arg-type]


def test_the_snapshot_is_json_and_names_everything() -> None:
    mind = Mind(seed=4)
    mind.create_memory_object("x", {1, 2}, group=Group.PERCEPTION)
    container = mind.create_memory_container("plans", "random_flat")
    container.set("eat", "bite", evaluation=0.9)
    mind.insert_codelet(Boom("boom", inputs=["x"], group="central_executive"))
    mind.step()
    snap = json.loads(mind.snapshot_json())
    assert snap["mode"] == "stepped" and snap["seed"] == 4 and snap["step"] == 1
    assert snap["memories"][0] == {
        "name": "x",
        "kind": "object",
        "group": "perception",
        "info": [1, 2],
        "evaluation": 0.0,
        "version": 0,
        "timestamp": 0.0,
    }
    assert snap["memories"][1]["policy"] == "random_flat"
    assert snap["memories"][1]["members"][0]["info"] == "bite"
    (entry,) = snap["codelets"]
    assert entry["name"] == "boom" and entry["group"] == "central_executive"
    assert entry["inputs"] == ["x"] and entry["error_count"] == 1
    assert entry["last_error"]["message"] == "boom at 1"
    assert snap["coalitions"] == [["boom"]]
    assert snap["groups"]["central_executive"]["codelets"] == ["boom"]
    assert snap["failure_count"] == 1 and snap["errors"][0]["type"] == "ValueError"


def test_taking_a_snapshot_does_not_draw_from_a_container() -> None:
    mind = Mind()
    container = mind.create_memory_container("c", "random_flat")
    for i in range(5):
        container.set(f"m{i}", i)
    state = container._rng.bit_generator.state
    mind.snapshot()
    assert container._rng.bit_generator.state == state


def test_a_codelet_can_be_inserted_before_another() -> None:
    mind = Mind()
    log = mind.create_memory_object("log", [])
    mind.insert_codelet(Append("b", outputs=["log"]))
    mind.insert_codelet(Append("c", outputs=["log"]))
    mind.insert_codelet(Append("a", outputs=["log"]), before="b")
    mind.step()
    assert log.info == ["a", "b", "c"] and [c.name for c in mind.codelets] == ["a", "b", "c"]
    with pytest.raises(WiringError, match="there is no codelet 'zz'"):
        mind.insert_codelet(Append("d", outputs=["log"]), before="zz")
