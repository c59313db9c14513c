"""The mind's graph as the server lays it out: Graphviz's dot, or two columns without it."""

from __future__ import annotations

import shutil
from typing import Any

import pytest

from tests.web_client import get_json
from triune import Mind, codelet
from triune.inspector import InspectorServer
from triune.inspector._graph_layout import Layouts, Structure, layout
from triune.inspector._mind_json import mind_json

DOT = shutil.which("dot")
LAYOUTS = [
    pytest.param(
        DOT, "dot", marks=pytest.mark.skipif(DOT is None, reason="Graphviz is not installed")
    ),
    pytest.param("/nonexistent/dot", "columns", id="columns"),
]


def grouped_mind() -> Mind:
    """200 codelets in 5 groups, w{c} reading m{200 + c} and writing m{c}, among 1,000 memories."""
    mind = Mind(seed=0)
    for g in range(5):
        mind.create_group(f"g{g}")
    for i in range(1000):
        mind.create_memory_object(f"m{i}", 0)
    for c in range(200):
        mind.insert_codelet(
            codelet(inputs=[f"m{200 + c}"], outputs=[f"m{c}"], name=f"w{c}", group=f"g{c % 5}")(
                lambda v: v
            )
        )
    return mind


def overlapping(boxes: list[list[float]]) -> int:
    """How many pairs of ``[x, y, width, height]`` boxes overlap."""
    ordered = sorted(boxes, key=lambda b: b[1])
    count = 0
    for i, a in enumerate(ordered):
        for b in ordered[i + 1 :]:
            if b[1] >= a[1] + a[3]:
                break
            count += a[0] < b[0] + b[2] and b[0] < a[0] + a[2]
    return count


def inside(inner: list[float], outer: list[float]) -> bool:
    return (
        outer[0] <= inner[0]
        and inner[0] + inner[2] <= outer[0] + outer[2]
        and outer[1] <= inner[1]
        and inner[1] + inner[3] <= outer[1] + outer[3]
    )


def label_box(node: dict[str, Any]) -> list[float]:
    """Where a dot label lies: its width about its centre, 10 px high above its baseline."""
    text = node["label"]
    return [text["x"] - text["width"] / 2, text["y"] - 8, text["width"], 10]


STRUCTURE = Structure.of(mind_json(grouped_mind()))


@pytest.mark.parametrize(("command", "by"), LAYOUTS)
def test_200_codelets_in_groups_and_1000_memories_have_a_box_each_and_none_overlap(
    command: str, by: str
) -> None:
    laid = layout(STRUCTURE, frozenset(), dot_command=command)
    assert laid["by"] == by
    kinds = [n["kind"] for n in laid["nodes"]]
    assert kinds.count("codelet") == 200 and kinds.count("memory") == 1000
    assert overlapping([n["box"] for n in laid["nodes"]]) == 0
    assert len(laid["edges"]) == 400  # a read and a write each
    assert [g["label"]["text"] for g in laid["groups"]] == [f"▾ g{g} (40)" for g in range(5)]
    boxes = {g["key"]: g["box"] for g in laid["groups"]}
    for node in laid["nodes"]:
        if node["kind"] == "codelet":
            assert inside(node["box"], boxes[node["group"]]), node
            if by == "dot":
                assert inside(label_box(node), node["box"]), node
    assert all(
        n["box"][0] >= 0 and n["box"][0] + n["box"][2] <= laid["width"] for n in laid["nodes"]
    )
    assert all(
        n["box"][1] >= 0 and n["box"][1] + n["box"][3] <= laid["height"] for n in laid["nodes"]
    )


@pytest.mark.parametrize(("command", "by"), LAYOUTS)
def test_a_folded_group_is_one_node_with_its_codelets_reads_and_writes(
    command: str, by: str
) -> None:
    laid = layout(STRUCTURE, frozenset({"g0", "no such group"}), dot_command=command)
    groups = [n for n in laid["nodes"] if n["kind"] == "group"]
    assert [(g["name"], g["label"]["text"]) for g in groups] == [("g0", "40 codelets")]
    assert [n["kind"] for n in laid["nodes"]].count("codelet") == 160
    folded = [e for e in laid["edges"] if e["group"] == "g0"]
    assert len(folded) == 80 and all(e["codelet"] is None for e in folded)
    assert sorted(e["memory"] for e in folded if e["kind"] == "write") == sorted(
        f"m{c}" for c in range(0, 200, 5)
    )
    header = next(g for g in laid["groups"] if g["key"] == "g0")
    assert header["folded"] and header["label"]["text"] == "▸ g0 (40)"
    assert overlapping([n["box"] for n in laid["nodes"]]) == 0


def test_without_dot_the_columns_say_why() -> None:
    laid = layout(STRUCTURE, frozenset(), dot_command="/nonexistent/dot")
    assert laid["why"] == "/nonexistent/dot could not be run: No such file or directory"
    codelets = [n["box"] for n in laid["nodes"] if n["kind"] == "codelet"]
    memories = [n["box"] for n in laid["nodes"] if n["kind"] == "memory"]
    assert max(b[0] + b[2] for b in codelets) < min(b[0] for b in memories)  # two columns


def test_names_dot_would_read_as_syntax_are_labels_like_any_other() -> None:
    mind = Mind(seed=0)
    odd = ['a "quoted" name', "back\\slash", "<html>", "x:port", "{braces}; -> edge"]
    for name in odd:
        mind.create_memory_object(name, 0)
    mind.insert_codelet(
        codelet(inputs=odd[:2], outputs=odd[2:], name="c -> d")(lambda a, b: (a, a, a))
    )
    for command in (DOT, "/nonexistent/dot"):
        if command is None:
            continue
        laid = layout(Structure.of(mind_json(mind)), frozenset(), dot_command=command)
        assert sorted(n["label"]["text"] for n in laid["nodes"]) == sorted([*odd, "c -> d"])
        assert sorted((e["kind"], e["memory"]) for e in laid["edges"]) == sorted(
            [
                ("read", odd[0]),
                ("read", odd[1]),
                ("write", odd[2]),
                ("write", odd[3]),
                ("write", odd[4]),
            ]
        )


def test_a_layout_is_worked_out_once_per_structure_and_folding() -> None:
    layouts, view = Layouts(), mind_json(grouped_mind())
    first = layouts(view, frozenset())
    assert layouts(view, frozenset()) is first
    assert layouts(view, frozenset({"g1"})) is not first


def test_the_graph_route_folds_the_groups_it_is_given() -> None:
    with InspectorServer(grouped_mind()) as server:
        whole = get_json(f"{server.url}graph", server.token)
        folded = get_json(f"{server.url}graph?fold=g0&fold=g3&fold=", server.token)
    assert [n["kind"] for n in whole["nodes"]].count("codelet") == 200
    assert sorted(n["name"] for n in folded["nodes"] if n["kind"] == "group") == ["g0", "g3"]
