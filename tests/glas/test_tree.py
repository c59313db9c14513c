"""Solution trees: validation, vectors, JSON."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from triune.errors import FileFormatError, ValidationError
from triune.glas import SolutionTree

NAMES: dict[str, Any] = {
    "stimulus_names": ["U", "1", "2", "A", "B", "X", "Y"],
    "action_names": ["I", "L", "R"],
}
ONE_TWO_AX = ([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])


def test_the_1_2_ax_tree_of_section_5_3_2() -> None:
    tree = SolutionTree(*ONE_TWO_AX, **NAMES)
    assert tree.n == 7
    assert tree.to_vector() == [0, 1, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 6, 0, 1, 1, 1, 1, 2, 2]
    assert tree.kinds() == ("root", "start", "start", "intermediate", "intermediate", "end", "end")
    assert tree.children(2) == [4] and tree.start_of(6) == 2 and tree.start_of(3) == 3
    assert tree.stimulus_name(5) == "X" and tree.action_name(2) == "R"


def test_the_figure_5_7_structure() -> None:
    tree = SolutionTree([0, 1, 1, 2, 2, 3, 4, 6], [0] * 8, [0] * 8)
    assert tree.kinds() == (
        "root",
        "start",
        "start",
        "intermediate",
        "end",
        "intermediate",
        "end",
        "end",
    )


def test_vector_and_json_round_trip(tmp_path: Path) -> None:
    tree = SolutionTree(*ONE_TWO_AX, **NAMES)
    assert SolutionTree.from_vector(tree.to_vector(), **NAMES) == tree
    data = tree.to_json()
    assert data == {
        "parents": [0, 1, 1, 2, 3, 4, 5],
        "stimuli": [0, 1, 2, 3, 4, 5, 6],
        "actions": [0, 1, 1, 1, 1, 2, 2],
        **NAMES,
    }
    tree.save(tmp_path / "tree.json")
    assert SolutionTree.load(tmp_path / "tree.json") == tree
    assert (
        SolutionTree.from_json(
            {k: data[k] for k in ("parents", "stimuli", "actions")}
        ).stimulus_names
        is None
    )


@pytest.mark.parametrize(
    ("args", "kwargs", "message"),
    [
        (([0, 1], [0, 1, 2], [0, 1]), {}, "must have the same length, got 2, 3 and 2"),
        (
            ([0, 2], [0, 1], [0, 1]),
            {},
            "node 2 has parent 2; a parent must be an earlier node, 1..1",
        ),
        (([0, 1, 0], [0, 1, 1], [0, 1, 1]), {}, "node 3 has parent 0"),
        (
            ([1, 1], [0, 1], [0, 1]),
            {},
            "the root (node 1) must be (parent 0, stimulus 0, action 0), got (1, 0, 0)",
        ),
        (([0, 1], [3, 1], [0, 1]), {}, "got (0, 3, 0)"),
        (([0, 1], [0, 7], [0, 1]), NAMES, "stimuli[1] (node 2) is 7, out of range 0..6"),
        (([0, 1], [0, 1], [0, 3]), NAMES, "actions[1] (node 2) is 3, out of range 0..2"),
        (([0, 1], [0, -1], [0, 1]), {}, "out of range 0..4095"),
        (([], [], []), {}, "at least one node"),
        (([0, 1.5], [0, 1], [0, 1]), {}, "parents[1] must be an integer"),
        (([0, 1], [0, 1], [0, 1]), {"action_names": ["I", "I"]}, "lists a name twice"),
    ],
)
def test_invalid_trees_are_named(
    args: tuple[list[int], ...], kwargs: dict[str, list[str]], message: str
) -> None:
    with pytest.raises(ValidationError) as info:
        SolutionTree(*args, **kwargs)  # type: ignore[arg-type]
    assert message in str(info.value)


def test_bad_files(tmp_path: Path) -> None:
    path = tmp_path / "tree.json"
    path.write_text(json.dumps({"parents": [0, 2], "stimuli": [0, 1], "actions": [0, 1]}))
    with pytest.raises(FileFormatError, match=f"{path}: solution tree: node 2 has parent 2"):
        SolutionTree.load(path)
    path.write_text(json.dumps({"parents": [0], "stimuli": [0]}))
    with pytest.raises(FileFormatError, match="the tree has no 'actions' list"):
        SolutionTree.load(path)
    path.write_text(json.dumps({"parents": [0], "stimuli": [0], "actions": [0], "colour": 1}))
    with pytest.raises(FileFormatError, match="unknown key 'colour'"):
        SolutionTree.load(path)
    path.write_text("[1, 2")
    with pytest.raises(FileFormatError, match="not valid JSON"):
        SolutionTree.load(path)
    with pytest.raises(FileFormatError, match="cannot read the file"):
        SolutionTree.load(tmp_path / "missing.json")
    with pytest.raises(ValidationError, match="a solution vector has 3N integers, got 4"):
        SolutionTree.from_vector([0, 1, 0, 1])
