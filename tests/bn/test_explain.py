"""Explaining a selection, and recording steps."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.bn.test_engine import explorer
from triune.bn import Behavior, BehaviorNetwork, Goals, Recorder
from triune.errors import ValidationError


def recorded_spbn() -> Recorder:
    net = explorer(soft=True, theta=0.3)
    net.set_state(["not_hungry", "foundFood"])
    recorder = Recorder(net)
    recorder.run(3)
    return recorder


def test_the_winner_is_explained_term_by_term() -> None:
    """Step 1 of test_found_food_while_fed_spbn_eats: EAT wins with 0.3825."""
    e = recorded_spbn().explain(1, "EAT")
    assert e.selected == "EAT" and e.reason.startswith("selected: the highest executable")
    assert e.previous == pytest.approx(0.06)
    assert e.terms["state"] == pytest.approx(0.05) and e.terms["forward"] == pytest.approx(0.2625)
    forward = [c for c in e.contributions if c.term == "forward"]
    assert [(c.source, c.proposition) for c in forward] == [("EXPLORE", "hungry")]
    assert forward[0].amount == pytest.approx(0.2625)
    assert e.final == 0.0 and e.theta_now == pytest.approx(0.27)
    assert "EAT at step 1" in e.text() and "+0.2625  hungry from EXPLORE" in e.text()


def test_a_behavior_that_cannot_run_says_what_is_missing() -> None:
    e = recorded_spbn().explain(1, "FORAGE")
    assert not e.executable and e.missing == ["hungry"]
    assert e.reason == "not selected: not executable (missing hungry)"
    assert "executable: no, missing hungry" in e.text()


def test_below_threshold_and_beaten_are_told_apart() -> None:
    recorder = recorded_spbn()
    below = recorder.explain(0, "EAT")
    assert below.reason == "not selected: below θ_now (0.06 < 0.3)"
    beaten = recorder.explain(2, "EXPLORE")
    assert beaten.reason.startswith("not selected: EAT was higher")


def test_takes_and_spared_conflicters_are_itemized() -> None:
    net = BehaviorNetwork(
        [Behavior("A", ["p"], [], ["q"], ["r"]), Behavior("B", ["r"], [], ["s"], ["p"])],
        state=["p", "r"],
        goals=Goals(permanent=["q", "s"], protected=["p"]),
    )
    net.set_activation("A", 0.3)
    net.set_activation("B", 0.2)
    recorder = Recorder(net)
    recorder.run(1)
    b = recorder.explain(0, "B")
    (take,) = [c for c in b.contributions if c.term == "take"]
    assert take.source == "A" and take.amount == pytest.approx(-0.2) and "capped" in take.note
    (protect,) = [c for c in b.contributions if c.term == "protect"]
    assert protect.amount == pytest.approx(-0.02)
    a = recorder.explain(0, "A")
    (spared,) = [c for c in a.contributions if c.term == "take"]
    assert spared.amount == 0.0 and spared.note.startswith("(spared")


def test_the_recorder_keeps_every_term(tmp_path: Path) -> None:
    recorder = recorded_spbn()
    assert recorder.activations().shape == (3, 3)
    assert recorder.term("forward")[1].tolist() == pytest.approx([0.0, 0.525, 0.2625])
    (first, second) = recorder.selections()
    assert first[:2] == (1, "EAT") and first[2] == pytest.approx(0.3825)
    assert second[:2] == (2, "EAT") and second[2] == pytest.approx(1.5 / 2.7375 * 0.585)
    data = recorder.to_json()
    assert data[1]["terms"]["forward"]["EAT"] == pytest.approx(0.2625)
    assert data[1]["executable"] == ["EXPLORE", "EAT"] and data[1]["theta_now"] == pytest.approx(
        0.27
    )
    figure = recorder.plot(tmp_path / "activations.png", title="spBN")
    assert (tmp_path / "activations.png").stat().st_size > 5000 and figure is not None
    with pytest.raises(ValidationError, match=r"unknown term 'heat'"):
        recorder.term("heat")
    with pytest.raises(ValidationError, match=r"step 9 was not recorded; recorded: 0\.\.2"):
        recorder.explain(9, "EAT")
    with pytest.raises(ValidationError, match="unknown behaviors"):
        recorder.plot(behaviors=["SLEEP"])
