"""The interaction-cost study (section 4.6.1): the bot user, the menu costs, the ANOVA."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from triune.assistive import load_building
from triune.assistive._study import SCENARIOS, reach, simulate, study
from triune.experiments import REGISTRY, Context, Progress
from triune.experiments.assistive import _anova


def test_reaching_the_middle_of_a_menu() -> None:
    assert (reach(9), reach(36), reach(12)) == (5, 18, 6)


def test_a_bot_run_costed_by_hand() -> None:
    b = load_building()
    rng = np.random.default_rng(0)
    # At HALL1 with objectives all offered there: three times "Do" (5) + the action (5),
    # no navigation; with suggestions, three times "Accept Suggestion" (5).
    plain = simulate(b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=False)
    assert (plain.actions, plain.navigation, plain.accepted, plain.rooms) == (30, 0, 0, ("HALL1",))
    wide = simulate(b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=False, do_options=36)
    assert wide.actions == 3 * (5 + 18)
    helped = simulate(b, ["WATER", "COFFEE", "OJ"], "HALL1", rng, suggestions=True)
    assert (helped.actions, helped.accepted, helped.offered) == (15, 3, 3)
    # From ROOM3: RADIO at ROOM1 (2 links) first, then TV and LUNCH at ROOM2 (3 links, against
    # 4 to ROOM13): two trips of "Go to" (5) + a room among 12 (6).
    trip = simulate(b, ["TV", "RADIO", "LUNCH"], "ROOM3", rng, suggestions=False)
    assert trip.rooms == ("ROOM3", "ROOM1", "ROOM2")
    assert (trip.navigation, trip.actions, trip.total) == (22, 30, 52)


def test_suggestions_cut_the_cost_and_more_so_with_36_options() -> None:
    trips = study(load_building(), runs=100, seed=0)
    mean = {s.name: np.mean([t.total for t in trips[s.name]]) for s in SCENARIOS}
    no, yes, yes36, no36 = (mean[s.name] for s in SCENARIOS)
    assert yes < no
    assert yes36 / no36 < yes / no
    navigation = {s.name: [t.navigation for t in trips[s.name]] for s in SCENARIOS}
    assert all(v == navigation[SCENARIOS[0].name] for v in navigation.values())
    anova = _anova([[t.total for t in trips[s.name]] for s in SCENARIOS[:3]])
    assert anova["p"] is not None and anova["p"] < 1e-10
    assert anova["df"] == [2, 297]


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


def test_the_quick_experiment_agrees_with_the_thesis(tmp_path: Path) -> None:
    outcome = REGISTRY.get("assistive").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    assert [c.agrees for c in outcome.checks] == [True] * len(outcome.checks)
    assert outcome.numbers["cost_study"]["runs"] == 30
    assert outcome.numbers["elv2"] == {"max_do_activation": 0.0, "suggestions": []}
    drawings = 2 if shutil.which("dot") else 0  # Figures 4.4 and 4.6 need Graphviz
    assert len(outcome.figures) == 5 + drawings
    for figure in outcome.figures:
        assert (tmp_path / figure.file).stat().st_size > 5_000
