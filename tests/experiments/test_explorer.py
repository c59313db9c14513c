"""The explorer experiment: the spBN agent eats food it finds before it is hungry; Maes' cannot."""

from __future__ import annotations

from pathlib import Path

from triune.bn import MAES, SPBN
from triune.bn.explorer import table_4_1, table_4_2
from triune.experiments import REGISTRY, Context, Progress
from triune.experiments.explorer import _theta_note, _thetas_eating_early, run_agent


def test_the_two_networks_are_tables_4_1_and_4_2() -> None:
    maes, spbn = table_4_1(), table_4_2()
    assert maes.behavior("EAT").preconditions == ("hungry", "foundFood")
    assert spbn.behavior("EAT").preconditions == ("foundFood",)
    assert spbn.behavior("EAT").soft_preconditions == ("hungry",)
    assert (maes.mode, spbn.mode) == (MAES, SPBN)
    assert maes.goals.permanent == spbn.goals.permanent == {"exploring", "not_hungry"}


def test_only_the_spbn_agent_eats_before_it_is_hungry() -> None:
    for seed in range(3):
        maes = run_agent("maes", seed, 200)
        spbn = run_agent("spbn", seed, 200)
        assert maes["meals"] > 0 and maes["meals_before_hungry"] == 0
        assert spbn["meals_before_hungry"] > 0
        assert set(spbn["early_meal_ticks"]) <= set(spbn["meal_ticks"])


def test_the_same_seed_gives_the_same_run() -> None:
    assert run_agent("spbn", 5, 100) == run_agent("spbn", 5, 100)


def test_the_quick_run_agrees_with_the_thesis(tmp_path: Path) -> None:
    outcome = REGISTRY.get("explorer").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("explorer")  # a verdict, and its summary finished prose
    assert [c.agrees for c in outcome.checks] == [True, True, True, None]
    assert outcome.status == "agrees"
    assert {row["theta"] for row in outcome.numbers["theta_sweep"]} == {0.1, 0.3, 1.0}
    # The claim holds at θ = 0.3 and 0.1, not at the default θ = 1, and the text says so.
    assert outcome.checks[3].ours == "0.1, 0.3"
    assert "in every seed at θ = 0.1, 0.3, not at the default θ = 1." in outcome.summary
    (figure,) = outcome.figures
    assert (tmp_path / figure.file).stat().st_size > 20_000


def test_the_text_does_not_claim_what_the_numbers_deny() -> None:
    sweep = [
        {"theta": 0.3, "agent": "spbn", "meals_before_hungry_min": 0.0,
         "meals_before_hungry_mean": 0.0, "selections_mean": 400.0},
        {"theta": 0.3, "agent": "maes", "meals_before_hungry_min": 0.0,
         "meals_before_hungry_mean": 0.0, "selections_mean": 400.0},
    ]  # fmt: skip
    assert _thetas_eating_early(sweep) == []
    assert _theta_note(sweep, []).startswith(
        "At no θ of the sweep does the spBN agent eat before it is hungry in every seed"
    )
