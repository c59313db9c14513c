"""triune bn check: every error of a network file at once, then what is likely a mistake."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from triune.bn import check_network
from triune.cli import main

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "networks" / "explorer.yaml"


def write(tmp_path: Path, text: str, name: str = "net.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def warnings_of(path: Path) -> list[tuple[str, str, str]]:
    report = check_network(path)
    assert report.errors == ()
    return [(w.kind, w.subject, w.message) for w in report.warnings]


def test_every_error_is_listed_at_once_each_as_loading_says_it(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """
version: 2
colour: red
parameters: {phi: fast}
behaviors:
  - name: A
    add: [x]
  - name: B
    adds: [y]
  - add: [z]
  - name: A
    add: [w]
timeline:
  - step: -1
""",
    )
    errors = check_network(path).errors
    assert errors == (
        f"{path}: the file: unknown key 'colour'; allowed: version, name, description, "
        "mode, parameters, resources, behaviors, state, goals, timeline",
        f"{path}: behaviors[1] (B): unknown key 'adds'; allowed: name, preconditions, "
        "soft_preconditions, add, delete, uses, description, world",
        f"{path}: behaviors[2]: field 'name' must be a non-empty text, got nothing",
        f"{path}: behaviors[3] (A): duplicate behavior name 'A' (first at behaviors[0])",
        f"{path}: field 'version': network file version 2 is newer than this triune reads (1); "
        "upgrade triune to read it",
        f"{path}: parameters: field 'phi': must be a number, got the text 'fast'",
        f"{path}: timeline[0]: field 'step' must be an integer >= 0, got the number -1",
    )


def test_every_field_of_an_entry_and_of_the_parameters_is_checked_on_its_own(
    tmp_path: Path,
) -> None:
    path = write(
        tmp_path,
        """
parameters: {theta: -1, gamma: x}
behaviors:
  - name: A
    add: p
    preconditions: 3
  - name: A
    add: [q]
goals: {permanent: [p]}
""",
    )
    assert check_network(path).errors == (
        f"{path}: behaviors[0] (A): field 'add': must be a list of proposition names, got the "
        "text 'p'",
        f"{path}: behaviors[0] (A): field 'preconditions': must be a list of proposition names, "
        "got the number 3",
        f"{path}: behaviors[1] (A): duplicate behavior name 'A' (first at behaviors[0])",
        f"{path}: parameters: theta must be a finite number >= 0 and <= 1e+06, got -1",
        f"{path}: parameters: field 'gamma': must be a number, got the text 'x'",
    )


def test_the_command_prints_errors_and_exits_2_and_warnings_exit_0(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    broken = write(tmp_path, "behaviors: [{name: A, adds: [x]}]\n", "broken.yaml")
    assert main(["bn", "check", str(broken)]) == 2
    out = capsys.readouterr().out.splitlines()
    assert out == [
        f"error: {broken}: behaviors[0] (A): unknown key 'adds'; allowed: name, "
        "preconditions, soft_preconditions, add, delete, uses, description, world"
    ]
    lonely = write(tmp_path, "behaviors: [{name: A, add: [x]}]\n", "lonely.yaml")
    assert main(["bn", "check", str(lonely), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["errors"] == [] and report["file"] == str(lonely)
    assert report["warnings"] == [
        {
            "kind": "named_once",
            "subject": "x",
            "message": "x: named only once in the whole file (a typo?)",
        }
    ]
    assert main(["bn", "check", str(EXAMPLE)]) == 0
    assert capsys.readouterr().out.strip() == f"{EXAMPLE}: no errors, no warnings"


def test_a_file_that_does_not_parse_is_one_error(tmp_path: Path) -> None:
    path = write(tmp_path, "behaviors: [\n")
    (error,) = check_network(path).errors
    assert error.startswith(f"{path}:")
    assert check_network(write(tmp_path, "[]\n", "list.yaml")).errors == (
        f"{tmp_path / 'list.yaml'}: the file: must be a mapping, got a list",
    )


def test_a_goal_or_precondition_nothing_makes_true_is_unreachable(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """
behaviors:
  - {name: EAT, preconditions: [food, food_seen], add: [full], delete: [food]}
  - {name: LOOK, add: [food_seen], delete: [full]}
state: [food]
goals: {permanent: [full, rich]}
timeline:
  - {step: 3, set: [rich_uncle]}
""",
    )
    found = warnings_of(path)
    assert (
        "unreachable",
        "rich",
        "rich: a goal that no behavior adds and that is not true at the start",
    ) in found
    assert not any(kind == "unreachable" and subject != "rich" for kind, subject, _ in found)


def test_a_behavior_whose_preconditions_never_all_hold_is_never_executable(
    tmp_path: Path,
) -> None:
    path = write(
        tmp_path,
        """
behaviors:
  - {name: OPEN, preconditions: [key], add: [open], delete: [key]}
  - {name: ENTER, preconditions: [open, invited], add: [inside], delete: [open]}
  - {name: FIND, add: [key], delete: [inside]}
goals: {permanent: [inside, invited, open, key]}
""",
    )
    found = warnings_of(path)
    # FIND makes key, then OPEN makes open: only "invited" is never made true
    assert (
        "never_executable",
        "ENTER",
        "ENTER: can never become executable: nothing makes invited true",
    ) in found
    assert [s for k, s, _ in found if k == "never_executable"] == ["ENTER"]


def test_a_behavior_without_effects_and_an_unthreatened_protected_goal(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """
behaviors:
  - {name: WAIT}
  - {name: WORK, add: [done, safe], delete: [rested]}
  - {name: REST, add: [rested, safe], delete: [done]}
state: [safe]
goals: {permanent: [done, rested], protected: [safe]}
""",
    )
    found = warnings_of(path)
    assert ("no_effects", "WAIT", "WAIT: adds nothing and deletes nothing") in found
    assert (
        "unthreatened",
        "safe",
        "safe: a protected goal that no behavior deletes (protecting it does nothing)",
    ) in found


def test_a_proposition_named_once_is_shown_with_the_closest_name(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """
behaviors:
  - {name: SEARCH, add: [foundFood], delete: [bored]}
  - {name: EAT, preconditions: [foodfound], add: [full], delete: [foundFood, bored]}
state: [bored]
goals: {permanent: [ful]}
""",
    )
    once = {s: m for k, s, m in warnings_of(path) if k == "named_once"}
    assert once["foodfound"].endswith("did you mean foundFood?")
    assert once["ful"] == "ful: named only once in the whole file (a typo?): did you mean full?"
    assert "bored" not in once and "foundFood" not in once


def test_bn_run_prints_the_warnings_once_to_stderr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write(tmp_path, "behaviors: [{name: A, add: [x]}, {name: B}]\n")
    assert main(["bn", "run", str(path), "--steps", "3", "--json"]) == 0
    captured = capsys.readouterr()
    assert captured.err.splitlines() == [
        f"warning: {path}: B: adds nothing and deletes nothing",
        f"warning: {path}: x: named only once in the whole file (a typo?)",
    ]
    assert len(captured.out.splitlines()) == 3


def test_the_example_with_typos_shows_each_of_them() -> None:
    path = EXAMPLE.parent / "typos.yaml"
    found = {(w.kind, w.subject) for w in check_network(path).warnings}
    assert {
        ("unreachable", "foodfound"),
        ("unreachable", "ful"),
        ("never_executable", "EAT"),
        ("no_effects", "IDLE"),
        ("named_once", "foodfound"),
        ("named_once", "ful"),
    } <= found
