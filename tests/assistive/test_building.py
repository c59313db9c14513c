"""Building files: the default building, validation errors, and path planning."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from triune.assistive.world import load_building, parse_building
from triune.errors import FileFormatError, ValidationError


def small(**changes: Any) -> dict[str, Any]:
    data: dict[str, Any] = {
        "name": "flat",
        "rooms": [
            {"name": "A", "pois": ["WATER"]},
            {"name": "B"},
            {"name": "C", "pois": ["TV"]},
        ],
        "links": [{"between": ["A", "B"]}, {"between": ["B", "C"], "cost": 2.5}],
    }
    data.update(changes)
    return data


def test_the_default_building_is_the_reconstruction_of_figure_4_4() -> None:
    b = load_building()
    assert b.room_names == (
        "HALL1", "ROOM2", "ROOM1", "ROOM3", "COR1", "ELV1", "ELV2",
        "COR2", "HALL2", "ROOM12", "ROOM13", "ROOM14",
    )  # fmt: skip
    assert b.room("ROOM2").pois == ("TV", "LUNCH", "DINNER", "BREAKFAST", "WATER", "OJ")
    assert b.room("HALL1").pois == ("WATER", "COFFEE", "OJ")
    assert b.room("ROOM1").pois == ("RADIO",) and b.room("ROOM13").pois == ("TV",)
    assert len(b.links) == 12 and all(cost == 1.0 for *_, cost in b.links)
    assert b.neighbors("COR1") == ["ROOM3", "ROOM1", "HALL1", "ELV1"]
    assert b.neighbors("HALL1") == ["COR1", "ROOM2", "ELV2"]
    assert b.rooms_offering("WATER") == ["HALL1", "ROOM2"]
    assert b.actions() == ["WATER", "COFFEE", "OJ", "TV", "LUNCH", "DINNER", "BREAKFAST", "RADIO"]


def test_uniform_cost_paths_on_the_default_building() -> None:
    b = load_building()
    assert b.path("ROOM3", "HALL1") == ["ROOM3", "COR1", "HALL1"]
    # up by ELV1 (4 links), not round by ELV2 and HALL2 (6 links)
    assert b.path("ROOM3", "ROOM13") == ["ROOM3", "COR1", "ELV1", "COR2", "ROOM13"]
    assert b.path("HALL2", "ROOM2") == ["HALL2", "ELV2", "HALL1", "ROOM2"]
    assert b.path("ROOM1", "ROOM1") == ["ROOM1"]
    cost, _ = b.distances("ROOM3")
    assert cost["ROOM14"] == 4.0 and cost["HALL2"] == 4.0
    assert b.nearest_offering("ROOM3", ["RADIO", "TV"]) == "ROOM1"
    assert b.nearest_offering("ROOM1", ["TV", "LUNCH"]) == "ROOM2"  # 3 links against 4
    assert b.nearest_offering("ROOM1", ["SWIM"]) is None


def test_link_costs_steer_the_path() -> None:
    data = small(
        links=[
            {"between": ["A", "B"], "cost": 5},
            {"between": ["B", "C"]},
            {"between": ["A", "C"], "cost": 1},
        ]
    )
    b = parse_building(data)
    assert b.path("A", "B") == ["A", "C", "B"]
    assert b.distances("A")[0] == {"A": 0.0, "C": 1.0, "B": 2.0}


def test_a_file_round_trips(tmp_path: Path) -> None:
    path = tmp_path / "flat.json"
    path.write_text(json.dumps(small()))
    b = load_building(path)
    assert b.links == (("A", "B", 1.0), ("B", "C", 2.5))
    assert parse_building(b.to_json()) == b


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (small(links=[{"between": ["A", "Z"]}]), r"links\[0\] \(A–Z\): there is no room 'Z'"),
        (
            small(rooms=[{"name": "A"}, {"name": "B"}, {"name": "A"}]),
            r"rooms\[2\] \(A\): duplicate room \(first at rooms\[0\]\)",
        ),
        (
            small(links=[{"between": ["A", "B"]}, {"between": ["B", "A"]}]),
            r"links\[1\] \(B–A\): duplicate link \(first at links\[0\]\)",
        ),
        (small(rooms=[{"name": ""}]), r"rooms\[0\]: field 'name': a name must be a non-empty"),
        (
            small(links=[{"between": ["A", "B"], "cost": -1}, {"between": ["B", "C"]}]),
            r"links\[0\] \(A–B\): field 'cost' must be a number from 0 to 1e\+09, got -1",
        ),
        (small(links=[{"between": ["A", "B"]}]), "not connected: no path from A to C"),
        (small(links=[{"between": ["A", "A"]}]), r"links\[0\] \(A–A\): a link joins two"),
        (small(rooms=[{"name": "A", "pois": ["TV", "TV"]}]), "field 'pois' lists 'TV' twice"),
        (small(rooms=[{"name": "A", "floor": "1"}]), "field 'floor' must be an integer"),
        (small(rooms=[{"name": "A", "size": 3}]), r"rooms\[0\]: unknown key 'size'"),
        (small(rooms=[]), "rooms: must be a non-empty list"),
        (small(links=[{"between": ["A"]}]), "field 'between' must list two rooms"),
        ([], "the file: must be a JSON object, got list"),
    ],
)
def test_bad_buildings_fail_naming_the_file_and_the_entry(
    data: Any, message: str, tmp_path: Path
) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError, match=message) as info:
        load_building(path)
    assert str(info.value).startswith(f"{path}: ")


def test_unreadable_and_non_json_files_fail_clearly(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match="cannot read the file"):
        load_building(tmp_path / "missing.json")
    path = tmp_path / "broken.json"
    path.write_text('{"rooms": [')
    with pytest.raises(FileFormatError, match=r"broken.json: not valid JSON \(line 1, column"):
        load_building(path)


def test_asking_for_a_room_that_does_not_exist_lists_the_rooms() -> None:
    with pytest.raises(ValidationError, match="there is no room 'ROOM9'; rooms: HALL1, ROOM2"):
        load_building().path("ROOM9", "HALL1")
