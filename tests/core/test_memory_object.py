"""MemoryObject: name, info, evaluation, timestamp, version, observers."""

from __future__ import annotations

import itertools

import pytest

from triune import MemoryObject
from triune.core import Memory
from triune.errors import ValidationError


def test_creation_is_not_a_write() -> None:
    mo = MemoryObject("temperature", info=20.0, evaluation=0.5)
    assert (mo.name, mo.info, mo.evaluation, mo.version) == ("temperature", 20.0, 0.5, 0)


def test_every_write_increments_the_version_and_stamps_the_clock() -> None:
    ticks = itertools.count(100)
    mo = MemoryObject("x", clock=lambda: float(next(ticks)))
    assert mo.timestamp == 100.0
    mo.set(1)
    mo.info = 2
    mo.evaluation = 0.25
    assert (mo.info, mo.evaluation, mo.version, mo.timestamp) == (2, 0.25, 3, 103.0)


def test_set_without_evaluation_keeps_it() -> None:
    mo = MemoryObject("x", evaluation=0.7)
    mo.set("a")
    assert mo.evaluation == 0.7
    mo.set("b", evaluation=0.1)
    assert (mo.info, mo.evaluation) == ("b", 0.1)


def test_read_returns_the_four_fields_of_one_write() -> None:
    mo = MemoryObject("x", clock=lambda: 7.0)
    mo.set([1, 2], evaluation=0.5)
    assert mo.read() == ([1, 2], 0.5, 1, 7.0)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "0.5", True])
def test_a_bad_evaluation_is_rejected_naming_the_memory_and_nothing_is_written(bad: object) -> None:
    mo = MemoryObject("percept", info="old")
    with pytest.raises(
        ValidationError, match=r"memory 'percept': evaluation must be a finite number"
    ):
        mo.set("new", evaluation=bad)  # type: ignore[arg-type]
    assert (mo.info, mo.version) == ("old", 0)


@pytest.mark.parametrize("bad", ["", "   ", None, 3])
def test_a_name_must_be_a_non_empty_string(bad: object) -> None:
    with pytest.raises(ValidationError, match="non-empty string"):
        MemoryObject(bad)


def test_observers_are_called_once_per_write_with_the_memory() -> None:
    mo = MemoryObject("x")
    seen: list[tuple[Memory, int]] = []
    observer = lambda m: seen.append((m, m.version))  # noqa: E731
    mo.add_observer(observer)
    mo.set(1)
    mo.evaluation = 0.5
    mo.remove_observer(observer)
    mo.set(2)
    assert seen == [(mo, 1), (mo, 2)]


def test_removing_a_missing_observer_is_ignored() -> None:
    mo = MemoryObject("x")
    mo.remove_observer(print)
    mo.set(1)
    assert mo.version == 1


def test_repr_names_the_memory() -> None:
    assert repr(MemoryObject("x", info=3)) == "<MemoryObject 'x' v0 info=3>"
