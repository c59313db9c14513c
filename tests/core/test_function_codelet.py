"""The @codelet decorator."""

from __future__ import annotations

import pytest

from triune import FunctionCodelet, Mind, codelet


def test_bare_decorator_uses_the_function_name() -> None:
    @codelet
    def tick() -> None:
        return None

    assert isinstance(tick, FunctionCodelet) and tick.name == "tick"


def test_inputs_infos_are_passed_in_order_and_the_result_written_to_the_output() -> None:
    mind = Mind()
    mind.create_memory_object("a", 3)
    mind.create_memory_object("b", 4)
    total = mind.create_memory_object("total")

    @codelet(inputs=["b", "a"], outputs=["total"], name="subtract")
    def subtract(first: int, second: int) -> int:
        return first - second

    mind.insert_codelet(subtract)
    mind.step()
    assert (total.info, total.version) == (1, 1)


def test_returning_none_writes_nothing() -> None:
    mind = Mind()
    out = mind.create_memory_object("out", "kept")
    mind.insert_codelet(codelet(outputs=["out"])(lambda: None))
    mind.run(3)
    assert (out.info, out.version) == ("kept", 0)


def test_several_outputs_take_a_mapping_and_only_the_named_ones_are_written() -> None:
    mind = Mind()
    x = mind.create_memory_object("x")
    y = mind.create_memory_object("y")
    mind.insert_codelet(codelet(outputs=["x", "y"], name="split")(lambda: {"y": 2}))
    mind.step()
    assert (x.version, y.info, y.version) == (0, 2, 1)


def test_several_outputs_and_a_non_mapping_is_a_recorded_failure() -> None:
    mind = Mind()
    mind.create_memory_object("x")
    mind.create_memory_object("y")
    c = mind.insert_codelet(codelet(outputs=["x", "y"], name="split")(lambda: (1, 2)))
    mind.step()
    assert c.last_error is not None and c.last_error.type == "TypeError"
    assert "must return None or a mapping" in c.last_error.message


def test_into_a_container_a_codelet_writes_its_own_member() -> None:
    mind = Mind()
    plans = mind.create_memory_container("plans", "max")
    mind.insert_codelet(codelet(outputs=["plans"], name="explore")(lambda: "walk"))
    mind.insert_codelet(codelet(outputs=["plans"], name="eat")(lambda: "bite"))
    mind.run(2)
    assert [(m.name, m.info, m.version) for m in plans.members] == [
        ("explore", "walk", 1),
        ("eat", "bite", 1),
    ]


def test_options_reach_the_codelet() -> None:
    c = codelet(activation=0.5, threshold=0.25, period=0.01, on_change=True, group="perception")(
        lambda: None
    )
    assert (c.activation, c.threshold, c.period, c.on_change, c.group) == (
        0.5,
        0.25,
        0.01,
        True,
        "perception",
    )


def test_the_function_stays_callable() -> None:
    c = codelet(lambda v: v * 2)
    assert c.function(4) == 8
    with pytest.raises(TypeError):
        c.function()
