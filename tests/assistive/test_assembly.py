"""Algorithm 1 as corrected (docs/errata.md), on the default building."""

from __future__ import annotations

from triune.assistive.world import (
    PERFORM_GOTO,
    assemble,
    building_dot,
    load_building,
    network_dot,
    suggestion_of,
)


def test_the_default_network_has_a_go_per_room_and_a_do_per_point_of_interest() -> None:
    network = assemble(load_building())
    names = [b.name for b in network.behaviors]
    go = [n for n in names if n.startswith("GO_")]
    do = [n for n in names if n.startswith("DO_")]
    # 12 rooms; POIs: HALL1 3 + ROOM2 6 + ROOM1 1 + ROOM13 1
    assert (len(names), len(go), len(do)) == (23, 12, 11)
    assert do == [
        "DO_WATER_AT_HALL1", "DO_COFFEE_AT_HALL1", "DO_OJ_AT_HALL1",
        "DO_TV_AT_ROOM2", "DO_LUNCH_AT_ROOM2", "DO_DINNER_AT_ROOM2", "DO_BREAKFAST_AT_ROOM2",
        "DO_WATER_AT_ROOM2", "DO_OJ_AT_ROOM2", "DO_RADIO_AT_ROOM1", "DO_TV_AT_ROOM13",
    ]  # fmt: skip


def test_the_lists_of_a_few_behaviors() -> None:
    network = assemble(load_building())
    go = network.behavior("GO_COR1")
    assert go.preconditions == (PERFORM_GOTO,)
    assert go.soft_preconditions == ("AT_ROOM3", "AT_ROOM1", "AT_HALL1", "AT_ELV1")
    assert go.add == ("AT_COR1",)
    assert go.delete == ("AT_ROOM3", "AT_ROOM1", "AT_HALL1", "AT_ELV1")
    assert network.behavior("GO_ROOM14").soft_preconditions == ("AT_COR2",)
    do = network.behavior("DO_TV_AT_ROOM13")
    assert do.preconditions == ("AT_ROOM13",)
    assert do.soft_preconditions == ("PATH_ROOM13", "TIME_TV")  # TIME_<action>, not TIME_<room>
    assert do.add == ("DO_TV",) and do.delete == ()


def test_a_selected_do_behavior_is_its_action_suggested() -> None:
    assert suggestion_of("DO_WATER_AT_HALL1") == "SU_WATER"
    assert suggestion_of("DO_ORANGE_JUICE_AT_ROOM_2") == "SU_ORANGE_JUICE"
    assert suggestion_of("GO_HALL1") is None


def test_pictures_of_the_building_and_the_network() -> None:
    building = building_dot(load_building())
    assert building.startswith("graph building {")
    assert '"HALL1" [label="HALL1\\nWATER, COFFEE, OJ"];' in building
    assert '"ELV2" -- "HALL1";' in building and building.count(" -- ") == 12
    assert 'label="floor 2"' in building
    network = network_dot(load_building())
    assert "subgraph cluster_do" in network and "style=dashed;" in network
    do_part = network[network.index("cluster_do") : network.index("cluster_go")]
    assert '"DO_RADIO_AT_ROOM1" [label="DO_RADIO\\nAT_ROOM1"];' in do_part and "GO_" not in do_part
    # GO_COR1 deletes AT_HALL1, the precondition of the DO behaviors at HALL1: a conflicter
    assert '"GO_COR1" -> "DO_WATER_AT_HALL1" [color="#b22222"];' in network
    # GO_HALL1 adds AT_HALL1: their predecessor, a successor link without an arrow
    assert '"GO_HALL1" -> "DO_WATER_AT_HALL1" [arrowhead=none];' in network
