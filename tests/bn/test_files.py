"""Network files: the format, its errors, and scenarios with timelines."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from triune.bn import SPBN, load_network, parse_network, save_network
from triune.errors import FileFormatError

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "networks" / "explorer.yaml"


def base() -> dict[str, Any]:
    return {
        "parameters": {
            "phi": 0.1,
            "gamma": 0.01,
            "delta": 0.02,
            "pi": 0.5,
            "theta": 1.0,
            "soft": True,
        },
        "behaviors": [
            {
                "name": "EAT",
                "preconditions": ["foundFood"],
                "soft_preconditions": ["hungry"],
                "add": ["not_hungry"],
                "delete": ["hungry"],
            },
            {"name": "EXPLORE", "preconditions": ["not_hungry"], "add": ["exploring"]},
        ],
        "state": ["foundFood"],
        "goals": {"permanent": ["exploring", "not_hungry"], "once_only": [], "protected": []},
        "timeline": [{"step": 2, "set": ["hungry"], "unset": ["not_hungry"]}],
    }


def test_the_issue_example_loads_from_yaml(tmp_path: Path) -> None:
    path = tmp_path / "net.yaml"
    path.write_text(
        "parameters: {phi: 0.1, gamma: 0.01, delta: 0.02, pi: 0.5, theta: 1.0, soft: true}\n"
        "behaviors:\n"
        "  - {name: EAT, preconditions: [foundFood], soft_preconditions: [hungry], "
        "add: [not_hungry], delete: [hungry]}\n"
        "state: [foundFood]\n"
        "goals: {permanent: [exploring, not_hungry], once_only: [], protected: []}\n"
        "timeline:\n"
        "  - {step: 20, set: [hungry], unset: [not_hungry]}\n"
    )
    scenario = load_network(path)
    net = scenario.network
    assert net.names == ("EAT",) and net.state == {"foundFood"}
    assert net.goals.permanent == {"exploring", "not_hungry"}
    assert net.parameters.pi == 0.5 and net.mode is SPBN
    assert scenario.timeline[0].step == 20 and scenario.source == str(path)


def test_a_timeline_changes_the_world_before_its_step(tmp_path: Path) -> None:
    data = base()
    data["timeline"] = [
        {"step": 3, "goals": {"once_only": ["rested"]}, "remove_goals": ["exploring"]},
        {"step": 2, "set": ["hungry"], "unset": ["not_hungry"]},
    ]
    scenario = parse_network(data, "inline")
    states = [sorted(r.state) for r in scenario.run(4)]
    assert states == [
        ["foundFood"],
        ["foundFood"],
        ["foundFood", "hungry"],
        ["foundFood", "hungry"],
    ]
    assert scenario.network.goals.once_only == {"rested"}
    assert scenario.network.goals.permanent == {"not_hungry"}


def test_json_and_yaml_round_trip(tmp_path: Path) -> None:
    scenario = parse_network(base(), "inline")
    for name in ("copy.json", "copy.yaml"):
        save_network(scenario, tmp_path / name)
        again = load_network(tmp_path / name)
        assert again.to_json() == scenario.to_json()
        assert [r.to_json() for r in again.run(4)] == [
            r.to_json() for r in parse_network(base()).run(4)
        ]
    assert not list(tmp_path.glob("*.partial"))


def test_the_example_file_loads() -> None:
    assert load_network(EXAMPLE).network.names == ("EXPLORE", "FORAGE", "EAT")


def broken(change: Any) -> dict[str, Any]:
    data = base()
    change(data)
    return data


CASES = [
    (
        lambda d: d.update(extra=1),
        "the file: unknown key 'extra'; allowed: version, name, description",
    ),
    (lambda d: d.pop("behaviors"), "the file: has no 'behaviors' list"),
    (lambda d: d["parameters"].update(beta=1), "parameters: unknown key 'beta'"),
    (
        lambda d: d["parameters"].update(phi="0.1"),
        "parameters: field 'phi': must be a number, got the text '0.1'",
    ),
    (
        lambda d: d["parameters"].update(soft="yes"),
        "parameters: field 'soft': must be true or false",
    ),
    (
        lambda d: d["parameters"].update(gamma=0),
        "parameters: gamma must be a finite number > 0 and <= 1e+06, got 0",
    ),
    (lambda d: d.update(behaviors={"EAT": {}}), "behaviors: must be a list, got a dict"),
    (
        lambda d: d["behaviors"][1].update(precondition=["x"]),
        "behaviors[1] (EXPLORE): unknown key 'precondition'; allowed: name, preconditions",
    ),
    (
        lambda d: d["behaviors"][0].update(add="not_hungry"),
        "behaviors[0] (EAT): field 'add': must be a list of proposition names, "
        "got the text 'not_hungry'",
    ),
    (
        lambda d: d["behaviors"][0].update(add=[3]),
        "behaviors[0] (EAT): field 'add': must hold non-empty proposition names, got 3",
    ),
    (
        lambda d: d["behaviors"][1].update(name="EAT"),
        "behaviors[1] (EAT): duplicate behavior name 'EAT' (first at behaviors[0])",
    ),
    (
        lambda d: d["behaviors"][1].update(name=""),
        "behaviors[1]: field 'name' must be a non-empty text, got the text ''",
    ),
    (
        lambda d: d["behaviors"][1].pop("name"),
        "behaviors[1]: field 'name' must be a non-empty text, got nothing",
    ),
    (
        lambda d: d["behaviors"].append("SLEEP"),
        "behaviors[2]: must be a mapping, got the text 'SLEEP'",
    ),
    (
        lambda d: d["behaviors"][0].update(preconditions=["hungry"]),
        "behaviors[0] (EAT): ['hungry'] are both preconditions and soft preconditions",
    ),
    (lambda d: d.update(state="foundFood"), "state: must be a list of proposition names"),
    (lambda d: d["goals"].update(someday=["x"]), "goals: unknown key 'someday'"),
    (
        lambda d: d["goals"].update(permanent=[None]),
        "goals: field 'permanent': must hold non-empty proposition names",
    ),
    (
        lambda d: d["timeline"][0].update(step=-1),
        "timeline[0]: field 'step' must be an integer >= 0, got the number -1",
    ),
    (lambda d: d["timeline"][0].update(when=1), "timeline[0]: unknown key 'when'"),
    (lambda d: d["timeline"][0].update(set="hungry"), "timeline[0]: field 'set': must be a list"),
    (lambda d: d.update(name=3), "name: must be text, got the number 3"),
]


@pytest.mark.parametrize(("change", "message"), CASES)
def test_each_bad_file_names_the_file_the_entry_and_the_field(
    change: Any, message: str, tmp_path: Path
) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(broken(change)))
    with pytest.raises(FileFormatError) as info:
        load_network(path)
    assert str(info.value).startswith(f"{path}: ")
    assert message in str(info.value)


def test_unreadable_and_unparsable_files(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match="cannot read the file"):
        load_network(tmp_path / "missing.yaml")
    (tmp_path / "net.txt").write_text("{}")
    with pytest.raises(FileFormatError, match=r"unknown kind of file '\.txt'"):
        load_network(tmp_path / "net.txt")
    (tmp_path / "bad.json").write_text('{"behaviors": [}')
    with pytest.raises(FileFormatError, match=r"bad.json: not valid JSON \(line 1, column 16\)"):
        load_network(tmp_path / "bad.json")
    (tmp_path / "bad.yaml").write_text("behaviors: [a, b\nstate: x")
    with pytest.raises(FileFormatError, match=r"bad.yaml: not valid YAML \(line 2"):
        load_network(tmp_path / "bad.yaml")
    (tmp_path / "list.yaml").write_text("- a\n- b\n")
    with pytest.raises(FileFormatError, match="the file: must be a mapping, got a list"):
        load_network(tmp_path / "list.yaml")
