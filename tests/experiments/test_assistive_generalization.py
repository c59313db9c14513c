"""The assistive-generalization experiment: its figures of merit and goals, on runs made by hand."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from triune.assistive.users import generate_profiles
from triune.assistive.world import load_building
from triune.experiments import REGISTRY, Context, Progress
from triune.experiments._generalization_runs import THRESHOLDS, run_one
from triune.experiments._generalization_text import QUICK_REASON, checks
from triune.experiments.assistive_generalization import _curve, _metrics, _per_user


def _runs(accepted: list[int], interactions: list[int], suggested: list[int]) -> np.ndarray:
    """One user, one seed: days of 8 wants."""
    days = [(a, i, s, 8) for a, i, s in zip(accepted, interactions, suggested, strict=True)]
    return np.asarray([[days]], dtype=np.float64)


def test_the_figures_of_merit_are_over_the_last_week() -> None:
    # nine days; the first two (all wrong, 9 interactions a want) are left out of the week
    runs = _runs([0, 0, 8, 8, 4, 4, 4, 2, 2], [72] * 2 + [8] * 2 + [40] * 5, [8] * 9)
    found = _metrics(runs)
    # the week: 32 accepted of 56 wants; 56 shown, 24 wrong over 7 days; 216 interactions
    assert found["accept_rate_last_7_days"] == pytest.approx(32 / 56)
    assert found["wrong_per_day"] == pytest.approx(24 / 7)
    assert found["interactions_per_want"] == pytest.approx(216 / 56)
    assert found["own_choices_share"] == pytest.approx(24 / 56)
    assert _per_user(runs) == [pytest.approx(32 / 56)]


def test_the_curve_counts_interactions_saved_against_no_agent() -> None:
    none = _runs([0] * 7, [60] * 7, [0] * 7)
    curves = np.zeros((1, 1, len(THRESHOLDS), 7, 4))
    curves[..., 3] = 8
    curves[:, :, :, :, 1] = 60  # the higher thresholds hold every suggestion back
    curves[:, :, 0, :, :3] = (6, 30, 8)  # at 0: 6 of 8 right, 2 wrong a day, 30 interactions
    first, last = _curve(curves, none)[0], _curve(curves, none)[-1]
    assert first == {
        "min_confidence": 0.0,
        "saved_per_want": pytest.approx(30 / 8),
        "wrong_per_day": pytest.approx(2.0),
        "accept_rate": pytest.approx(6 / 8),
    }
    assert (last["saved_per_want"], last["wrong_per_day"]) == (0.0, 0.0)


def _table(rates: dict[str, tuple[float, float, float]]) -> dict[str, dict[str, object]]:
    return {
        str(o): {a: {"accept_rate_last_7_days": r[o - 1]} for a, r in rates.items()}
        for o in (1, 2, 3)
    }


RATES = {
    "none": (0.0, 0.0, 0.0),
    "oracle": (1.0, 1.0, 1.0),
    "markov1": (0.66, 0.40, 0.35),
    "ngram": (0.62, 0.55, 0.40),
    "learning": (0.64, 0.54, 0.41),
    "learning-network": (0.64, 0.53, 0.41),
    "bayes": (0.70, 0.64, 0.63),
}


def test_the_goals_are_judged_by_their_rules() -> None:
    verdicts = {c.quantity: c.agrees for c in checks(_table(RATES), True, 20, 5, 30)}
    assert verdicts == {
        "the oracle's accept rate, every order": True,
        "the accept rate without an agent, every order": True,
        # 0.64 − 0.40 and 0.63 − 0.35, both at least 0.1
        "the generated users are of their order: bayes less markov1": True,
        # 0.64 ≥ 0.60, 0.54 ≥ 0.53, 0.41 ≥ 0.38
        "learning against ngram, accept rate, every order": True,
        # 0.70 − 0.64 = 0.06 > 0.05 already on order 1
        "learning against the ceiling (bayes), accept rate, every order": False,
        # 0.54 ≥ 0.45 and 0.41 ≥ 0.40
        "learning against markov1, accept rate, orders 2 and 3": True,
        "the triune agent through its network against GLAS' prediction shown as is": True,
    }
    behind = {**RATES, "learning": (0.64, 0.52, 0.41)}  # 0.52 < 0.55 − 0.02
    found = {c.quantity: c.agrees for c in checks(_table(behind), True, 20, 5, 30)}
    assert not found["learning against ngram, accept rate, every order"]


def test_a_quick_run_leaves_the_goals_without_a_verdict() -> None:
    found = checks(_table(RATES), False, 1, 1, 8)
    assert [c.agrees for c in found[:2]] == [True, True]
    assert all(c.agrees is None and c.not_comparable == QUICK_REASON for c in found[2:])


def test_the_threshold_curve_replays_the_run_it_was_recorded_from() -> None:
    (data,) = generate_profiles(2, 1, 0, load_building())
    result = run_one((data, "ngram", 3, 8))
    # at 0 every suggestion is shown again: the same days, to the interaction
    assert np.array_equal(result["curve"][0], result["days"])
    shown = result["curve"][:, :, 2].sum(axis=1)
    assert all(a >= b for a, b in itertools.pairwise(shown))  # fewer as it rises


@pytest.mark.over_budget(reason="nine agents, a POMDP and GLAS among them, on three users")
def test_the_quick_run_is_judged_and_says_so(tmp_path: Path) -> None:
    outcome = REGISTRY.get("assistive-generalization").run(
        Context(seed=0, quick=True, directory=tmp_path, progress=Progress(enabled=False))
    )
    outcome.validate("assistive-generalization")
    assert outcome.status == "agrees" and all(c.reference_source == "ours" for c in outcome.checks)
    assert set(outcome.numbers["table"]) == {"1", "2", "3"}
    assert len(outcome.numbers["min_confidence_curve"]["learning"]) == len(THRESHOLDS)
