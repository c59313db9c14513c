"""The interaction-cost study (section 4.6.1): the bot user, the menu costs, the ANOVA."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from triune.assistive.screen import MenuScreen
from triune.assistive.users import (
    SCENARIOS,
    Cost,
    MiddleOfMenu,
    ScreenCosts,
    Trip,
    cost,
    costs,
    drive,
    large_menus,
    reach,
    simulate,
    study,
)
from triune.assistive.world import load_building
from triune.errors import ValidationError
from triune.experiments import REGISTRY, Context, Progress
from triune.experiments._assistive_costs import anova as _anova


def test_reaching_the_middle_of_a_menu() -> None:
    assert (reach(9), reach(36), reach(12)) == (5, 18, 6)


def _costs(trip: Trip, large_menu: bool = False) -> tuple[Cost, Cost]:
    b = load_building()
    return (
        cost(trip, ScreenCosts(b, large_menu)),
        cost(trip, MiddleOfMenu(b, 36 if large_menu else 9)),
    )


def test_a_bot_run_at_hall1_costed_by_hand() -> None:
    b = load_building()
    rng = np.random.default_rng(0)
    # HALL1's Do menu is WATER, COFFEE, OJ. On the screen each is "Do" (4 moves and a
    # selection: 5) and then its place (1, 2, 3): 3 · 5 + 6 = 21, in whatever order. The
    # thesis' rule: 3 · (5 + 5) = 30.
    plain = simulate(b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=False)
    assert (plain.accepted, plain.rooms) == (0, ("HALL1",))
    assert [m.kind for m in plain.moves] == ["menu"] * 3
    assert _costs(plain) == (Cost(21, 0), Cost(30, 0))
    # With a 36-option Do menu holding WATER at the last place, COFFEE at the first and OJ in
    # the middle: 3 · 5 + 36 + 1 + 18 = 70 on the screen; 3 · (5 + 18) = 69 by the thesis' rule.
    menu = [f"OTHER_{k}" for k in range(36)]
    menu[35], menu[0], menu[17] = "WATER", "COFFEE", "OJ"
    wide = simulate(
        b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=False, layout={"HALL1": tuple(menu)}
    )
    assert _costs(wide, large_menu=True) == (Cost(70, 0), Cost(69, 0))
    # With suggestions: "Accept Suggestion" three times, 6 each on the screen (5 by the rule).
    helped = simulate(b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=True)
    assert (helped.accepted, helped.offered) == (3, 3)
    assert _costs(helped) == (Cost(18, 0), Cost(15, 0))


def test_a_bot_run_with_trips_costed_by_hand() -> None:
    b = load_building()
    # From ROOM3: RADIO at ROOM1 (2 links) first, then TV and LUNCH at ROOM2 (3 links, against
    # 4 to ROOM13). On the screen: "Go to" (3 moves and a selection: 4), then ROOM1, third of
    # the other rooms (HALL1, ROOM2, ROOM1, ...): 3, so 7; from ROOM1, ROOM2 is second: 4 + 2.
    # Actions: RADIO first of ROOM1's menu (5 + 1), TV and LUNCH first and second of ROOM2's
    # (5 + 1, 5 + 2): 19. By the thesis' rule: two trips of 5 + 6 and three actions of 5 + 5.
    trip = simulate(
        b, ["TV", "RADIO", "LUNCH"], "ROOM3", np.random.default_rng(0), suggestions=False
    )
    assert trip.rooms == ("ROOM3", "ROOM1", "ROOM2")
    assert [(m.kind, m.room, m.target) for m in trip.moves][:2] == [
        ("go", "ROOM3", "ROOM1"),
        ("menu", "ROOM1", "RADIO"),
    ]
    screen, thesis = _costs(trip)
    assert (screen.navigation, screen.actions, screen.total) == (13, 19, 32)
    assert (thesis.navigation, thesis.actions, thesis.total) == (22, 30, 52)


def test_driving_the_screen_counts_moves_and_selections() -> None:
    class Hall:
        def actions_here(self) -> list[str]:
            return ["WATER", "COFFEE", "OJ"]

        def destinations(self) -> list[str]:
            return ["COR1"]

        def suggestion(self) -> str | None:
            return "OJ"

    assert drive(MenuScreen(Hall()), ["ACCEPT_SUGGESTION"]) == 6
    assert drive(MenuScreen(Hall()), ["DO", "OJ"]) == 5 + 3
    assert drive(MenuScreen(Hall()), ["GO_TO", "COR1"]) == 4 + 1
    with pytest.raises(ValidationError, match="the do menu has no option 'TV'"):
        drive(MenuScreen(Hall()), ["DO", "TV"])


def test_the_36_option_menus_hold_each_room_s_actions_once() -> None:
    b = load_building()
    menus = large_menus(b, np.random.default_rng(5))
    assert set(menus) == set(b.room_names)
    for room, menu in menus.items():
        assert len(menu) == 36
        assert sorted(a for a in menu if not a.startswith("OTHER_")) == sorted(b.room(room).pois)
    assert large_menus(b, np.random.default_rng(5)) == menus


def test_suggestions_cut_the_cost_and_more_so_with_36_options() -> None:
    b = load_building()
    trips = study(b, runs=100, seed=0)
    for model in ("screen", "thesis"):
        by = costs(b, trips, model)
        mean = {s.name: np.mean([c.total for c in by[s.name]]) for s in SCENARIOS}
        no, yes, yes36, no36 = (mean[s.name] for s in SCENARIOS)
        assert yes < no
        assert yes36 / no36 < yes / no
        navigation = {s.name: [c.navigation for c in by[s.name]] for s in SCENARIOS}
        assert all(v == navigation[SCENARIOS[0].name] for v in navigation.values())
    screen = costs(b, trips, "screen")
    anova = _anova([[c.total for c in screen[s.name]] for s in SCENARIOS[:3]])
    assert anova["p"] is not None and anova["p"] < 0.05
    assert anova["df"] == [2, 297]
    for s in SCENARIOS[:3]:  # the runs of a scenario differ: each box has a width
        q1, q3 = np.percentile([c.total for c in screen[s.name]], [25, 75])
        assert q3 > q1
    with pytest.raises(ValidationError, match="model must be one of screen, thesis"):
        costs(b, trips, "abacus")


def test_the_same_seed_gives_the_same_study() -> None:
    b = load_building()
    assert study(b, runs=10, seed=3) == study(b, runs=10, seed=3)
    assert study(b, runs=10, seed=3) != study(b, runs=10, seed=4)


def test_the_anova_by_hand_and_by_scipy() -> None:
    stats = pytest.importorskip("scipy.stats")
    # grand mean 3.5; between 3·1.5² · 2 = 13.5 on 1 df; within 2 + 2 = 4 on 4 df: F = 13.5
    result = _anova([[1, 2, 3], [4, 5, 6]])
    assert result["F"] == pytest.approx(13.5) and result["df"] == [1, 4]
    assert result["p"] == pytest.approx(stats.f_oneway([1, 2, 3], [4, 5, 6]).pvalue)


def test_the_quick_experiment_says_what_agrees_and_what_differs(tmp_path: Path) -> None:
    outcome = REGISTRY.get("assistive").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("assistive")  # a verdict, and its summary finished prose
    # Our p is far from the thesis' 4.5e-74, and the first suggestion at HALL1 is water (a
    # three-way tie broken by declaration order), not the thesis' orange juice.
    assert [c.quantity for c in outcome.differing] == [
        "one-way ANOVA over the three scenarios: p",
        "HALL1: what the first suggestion is",
    ]
    assert outcome.status == "differs"
    first = outcome.numbers["figure_4_8"]["first"]
    assert (first["step"], first["suggestion"]) == (21, "SU_WATER")
    assert first["tied"] == ["DO_WATER_AT_HALL1", "DO_COFFEE_AT_HALL1", "DO_OJ_AT_HALL1"]
    assert outcome.numbers["cost_study"]["runs"] == 30
    elv2 = outcome.numbers["elv2"]
    assert (elv2["max_do_activation"], elv2["go_ever_executable"], elv2["suggestions"]) == (
        0.0,
        False,
        [],
    )
    drawings = 2 if shutil.which("dot") else 0  # Figures 4.4 and 4.6 need Graphviz
    assert len(outcome.figures) == 5 + drawings
    for figure in outcome.figures:
        assert (tmp_path / figure.file).stat().st_size > 5_000


def test_the_figures_docs_assistive_md_quotes() -> None:
    b = load_building()
    trips = study(b, runs=100, seed=0)
    means = {
        model: [round(float(np.mean([c.total for c in by[s.name]])), 1) for s in SCENARIOS]
        for model, by in ((m, costs(b, trips, m)) for m in ("screen", "thesis"))
    }
    assert means == {"screen": [32.6, 28.8, 28.8, 79.5], "thesis": [50.5, 35.5, 35.5, 89.5]}
    ps = {
        model: _anova([[c.total for c in costs(b, trips, model)[s.name]] for s in SCENARIOS[:3]])
        for model in ("screen", "thesis")
    }
    if ps["screen"]["p"] is not None:
        assert f"{ps['screen']['p']:.1e}" == "1.9e-07" and f"{ps['thesis']['p']:.1e}" == "2.0e-38"
    text = (Path(__file__).resolve().parents[2] / "docs" / "assistive.md").read_text()
    for quoted in ("32.6", "28.8 (−12%)", "79.5 (28.8 is −64%)", "50.5", "89.5 (35.5 is −60%)"):
        assert quoted in text
    assert "p = 1.9·10⁻⁷ on the screen's costs and 2.0·10⁻³⁸ by the thesis' rule" in text
