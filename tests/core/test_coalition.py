"""Coalitions: connected components of the codelet–memory graph."""

from __future__ import annotations

from triune import Mind, codelet
from triune.core import Codelet, find_coalitions


def noop(name: str, inputs: tuple[str, ...] = (), outputs: tuple[str, ...] = ()) -> Codelet:
    return codelet(name=name, inputs=inputs, outputs=outputs)(lambda *_: None)


def test_codelets_sharing_memories_transitively_form_one_coalition() -> None:
    mind = Mind()
    for name in "abcdef":
        mind.create_memory_object(name)
    mind.insert_codelet(noop("sensor", outputs=("a",)))
    mind.insert_codelet(noop("lonely"))
    mind.insert_codelet(noop("hearing", outputs=("d",)))
    mind.insert_codelet(noop("perceive", inputs=("a",), outputs=("b",)))
    mind.insert_codelet(noop("decide", inputs=("b", "c")))
    mind.insert_codelet(noop("listen", inputs=("d",), outputs=("e",)))
    coalitions = mind.coalitions()
    assert [co.names for co in coalitions] == [
        ("sensor", "perceive", "decide"),
        ("lonely",),
        ("hearing", "listen"),
    ]
    assert [m.name for m in coalitions[0].memories] == ["a", "b", "c"]
    assert [m.name for m in coalitions[0].outputs] == ["a", "b"]
    assert coalitions[1].memories == () and coalitions[1].outputs == ()


def test_the_activation_of_a_coalition_is_its_most_activated_codelet() -> None:
    mind = Mind()
    mind.create_memory_object("m")
    a = mind.insert_codelet(noop("a", outputs=("m",)))
    b = mind.insert_codelet(noop("b", inputs=("m",)))
    a.activation, b.activation = 0.3, 0.7
    (co,) = mind.coalitions()
    assert co.activation == 0.7 and a in co


def test_coalitions_follow_changes_of_wiring() -> None:
    mind = Mind()
    mind.create_memory_object("m")
    mind.create_memory_object("n")
    mind.insert_codelet(noop("a", outputs=("m",)))
    mind.insert_codelet(noop("b", inputs=("n",)))
    assert len(mind.coalitions()) == 2
    assert mind.coalitions() is mind.coalitions()
    mind.rewire("b", inputs=["m"])
    assert [co.names for co in mind.coalitions()] == [("a", "b")]
    mind.remove_codelet("a")
    assert [co.names for co in mind.coalitions()] == [("b",)]


def test_broadcast_lists_do_not_link_coalitions() -> None:
    mind = Mind()
    m = mind.create_memory_object("m")
    a = mind.insert_codelet(noop("a", outputs=("m",)))
    b = mind.insert_codelet(noop("b"))
    b._broadcast = (m,)
    assert len(find_coalitions([a, b])) == 2
