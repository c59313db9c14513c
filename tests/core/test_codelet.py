"""Codelet: parameters validated, proc gated by the threshold, failures recorded."""

from __future__ import annotations

import pytest

from triune import Codelet, Mind, codelet
from triune.core import Binding, MindHost
from triune.errors import StateError, ValidationError, WiringError


class Counter(Codelet):
    def proc(self) -> None:
        self.write("count", (self.read("count") or 0) + 1)


class Fixed(Codelet):
    """Sets its activation from a value the test controls."""

    def __init__(self, value: object, **options: object) -> None:
        super().__init__("fixed", outputs=["count"], **options)  # type: ignore[arg-type]
        self.value = value

    def calculate_activation(self) -> float:
        return self.value  # type: ignore[return-value]

    def proc(self) -> None:
        self.write("count", (self.read("count") or 0) + 1)


def mind_with_count() -> Mind:
    mind = Mind()
    mind.create_memory_object("count", 0)
    return mind


@pytest.mark.parametrize("field", ["activation", "threshold"])
@pytest.mark.parametrize("bad", [1.5, -0.1, float("nan"), "0.5", True])
def test_activation_and_threshold_outside_the_unit_interval_are_rejected(
    field: str, bad: object
) -> None:
    with pytest.raises(
        ValidationError, match=rf"codelet 'counter': {field} must be a number in \[0, 1\], got "
    ):
        Counter("counter", **{field: bad})  # type: ignore[arg-type]
    c = Counter("counter")
    with pytest.raises(ValidationError, match=rf"codelet 'counter': {field} must be"):
        setattr(c, field, bad)
    assert getattr(c, field) == 0.0


def test_the_bounds_are_allowed() -> None:
    c = Counter(activation=1.0, threshold=0.0)
    c.activation, c.threshold = 0.0, 1.0
    assert (c.activation, c.threshold) == (0.0, 1.0)


@pytest.mark.parametrize("bad", [-1, float("inf"), "fast"])
def test_a_bad_period_is_rejected(bad: object) -> None:
    with pytest.raises(
        ValidationError, match=r"codelet 'Counter': period must be a finite number of seconds >= 0"
    ):
        Counter(period=bad)  # type: ignore[arg-type]


def test_the_name_defaults_to_the_class_name() -> None:
    assert Counter().name == "Counter"


def test_proc_runs_only_at_or_above_the_threshold() -> None:
    mind = mind_with_count()
    c = mind.insert_codelet(Counter(outputs=["count"], activation=0.4, threshold=0.5))
    mind.step()
    assert (c.proc_count, mind.memory("count").info) == (0, 0)
    c.activation = 0.5
    mind.step()
    assert (c.proc_count, mind.memory("count").info) == (1, 1)


def test_calculate_activation_is_called_before_the_threshold_check() -> None:
    mind = mind_with_count()
    c = mind.insert_codelet(Fixed(0.2, threshold=0.3))
    mind.step()
    assert (c.activation, c.proc_count) == (0.2, 0)
    c.value = 0.9
    mind.step()
    assert (c.activation, c.proc_count) == (0.9, 1)


def test_a_bad_calculated_activation_is_a_recorded_failure_and_proc_does_not_run() -> None:
    mind = mind_with_count()
    c = mind.insert_codelet(Fixed(2.0))
    mind.step()
    assert c.proc_count == 0 and c.error_count == 1
    failure = c.last_error
    assert failure is not None
    assert (failure.phase, failure.type, failure.step) == (
        "calculate_activation",
        "ValidationError",
        1,
    )
    assert "codelet 'fixed': activation must be a number in [0, 1], got 2.0" in failure.message


def test_inputs_and_outputs_are_looked_up_by_name() -> None:
    mind = Mind()
    a = mind.create_memory_object("a")
    b = mind.create_memory_object("b")
    c = mind.insert_codelet(Counter(inputs=["a"], outputs=[b]))
    assert c.input("a") is a and c.output("b") is b
    assert c.inputs == (a,) and c.outputs == (b,)
    with pytest.raises(WiringError, match="codelet 'Counter' has no input 'b'; its inputs: a"):
        c.input("b")
    with pytest.raises(WiringError, match="has no output 'a'; its outputs: b"):
        c.output("a")


def test_lookups_before_insertion_say_the_codelet_is_not_wired() -> None:
    with pytest.raises(WiringError, match="not inserted in a mind"):
        Counter(inputs=["a"]).input("a")


def test_read_and_write_by_name() -> None:
    mind = Mind()
    mind.create_memory_object("a", 2)
    b = mind.create_memory_object("b", 5)
    proposals = mind.create_memory_container("proposals")
    c = mind.insert_codelet(Counter("w", inputs=["a"], outputs=["b", "proposals"]))
    assert (c.read("a"), c.read("b")) == (2, 5)  # an output can be read back
    c.write("b", 7, evaluation=0.5)
    c.write("proposals", "mine", evaluation=0.9)
    assert (b.info, b.evaluation) == (7, 0.5)
    assert proposals.member("w").info == "mine" and proposals.evaluation == 0.9
    with pytest.raises(WiringError, match="codelet 'w' has no input 'zz'; its inputs: a"):
        c.read("zz")
    with pytest.raises(
        WiringError, match="codelet 'w' has no output 'a'; its outputs: b, proposals"
    ):
        c.write("a", 1)


def test_broadcast_memory_is_none_when_not_broadcast() -> None:
    assert Counter().broadcast == () and Counter().broadcast_memory("x") is None


def test_the_generator_is_seeded_by_the_mind_seed_and_the_name() -> None:
    def draws(seed: int, name: str) -> list[float]:
        mind = Mind(seed=seed)
        c = mind.insert_codelet(Counter(name))
        return list(c.rng.random(3))

    assert draws(1, "a") == draws(1, "a")
    assert draws(1, "a") != draws(2, "a")
    assert draws(1, "a") != draws(1, "b")
    assert list(Counter("a").rng.random(2)) == list(Counter("a").rng.random(2))


def bound(c: Codelet) -> tuple[Binding | None, MindHost | None]:
    return c.binding, c.mind  # read afresh: the type checker keeps no narrowing across calls


def test_a_codelet_is_tied_to_its_mind_by_one_binding() -> None:
    mind, other = Mind(seed=4), Mind()
    for m in (mind, other):
        m.create_memory_object("x", 1)
    c = mind.insert_codelet(codelet(inputs=["x"], name="c")(lambda x: None))
    binding = c.binding
    assert binding is not None and binding.mind is mind and c.mind is mind
    assert list(binding.inputs) == [mind.memory("x")] and c.inputs is binding.inputs
    assert binding.rng is c.rng  # drawn from the mind's seed and the codelet's name
    with pytest.raises(StateError, match="'c' is already inserted in a mind"):
        other.insert_codelet(c)
    mind.rewire(c, inputs=[])
    assert c.binding is binding and len(c.inputs) == 0 and len(c.input_specs) == 0
    mind.remove_codelet(c)
    assert bound(c) == (None, None) and len(c.inputs) == 0
    other.insert_codelet(c)  # free again, and wired as it was last given
    assert c.mind is other and len(c.inputs) == 0
