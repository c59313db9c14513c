"""The baselines beside the learning agent: variable-order counting, and the ceiling."""

from __future__ import annotations

import datetime as dt

import pytest

from triune.assistive.agent import Moment
from triune.assistive.users import (
    SIMULATED_AGENTS,
    BayesAgent,
    Markov1Agent,
    NgramAgent,
    parse_profile,
    simulate_days,
)
from triune.assistive.world import load_building
from triune.errors import ValidationError

BUILDING = load_building()
DAYS = [
    ["COFFEE", "WATER", "RADIO"],
    ["COFFEE", "WATER", "TV"],
    ["OJ", "WATER", "RADIO"],
    ["COFFEE", "WATER", "TV"],
]


def moment(day: int, history: list[str], want: str = "COFFEE") -> Moment:
    time = dt.datetime(2026, 1, 5, 8) + dt.timedelta(hours=len(history))
    return Moment(day, len(history), "ROOM3", time, tuple(history), want)


def lived(agent: NgramAgent | Markov1Agent, days: list[list[str]]) -> None:
    for day, wants in enumerate(days, 1):
        for i, want in enumerate(wants):
            agent.observe(moment(day, wants[:i], want), want, False)


def test_ngram_backs_off_from_the_longest_context_seen_twice() -> None:
    ngram, markov = NgramAgent(), Markov1Agent()
    lived(ngram, DAYS)
    lived(markov, DAYS)
    # the day's start: COFFEE began 3 of the 4 days
    assert ngram.suggest(moment(5, [])) == "COFFEE"
    # start > COFFEE > WATER was seen 3 times: TV twice, RADIO once. markov1 sees only
    # WATER, followed by RADIO twice and TV twice, and takes the first in name order
    assert ngram.suggest(moment(5, ["COFFEE", "WATER"])) == "TV"
    assert markov.suggest(moment(5, ["COFFEE", "WATER"])) == "RADIO"
    # start > OJ > WATER and OJ > WATER were seen once each (fewer than twice): back off to
    # WATER, which is followed by RADIO twice and TV twice: RADIO (name order)
    assert ngram.suggest(moment(5, ["OJ", "WATER"])) == "RADIO"
    # TV was never followed by anything: every want's frequency, WATER 4 times
    assert ngram.suggest(moment(5, ["TV"])) == "WATER"
    assert NgramAgent().suggest(moment(1, [])) is None  # nothing seen yet


def test_ngram_counts_only_the_days_in_its_window() -> None:
    ngram = NgramAgent(window=2)
    lived(ngram, DAYS)
    # on day 5 the window is days 4 and 5: start > COFFEE > WATER seen once (TV), so
    # back off to COFFEE > WATER, once as well, then WATER: once, then every want's
    # frequency over day 4 — COFFEE, WATER and TV once each: COFFEE (name order)
    assert ngram.suggest(moment(5, ["COFFEE", "WATER"])) == "COFFEE"
    assert [day for day, _ in ngram.days] == [4]
    assert NgramAgent(least=1).suggest(moment(5, ["OJ", "WATER"])) is None


PROFILE = {
    "version": 1,
    "name": "ana",
    "start": "ROOM3",
    "bci_accuracy": 0.9,
    "wants_per_day": 4,
    "phases": [
        {
            "from_day": 1,
            "transitions": {
                "START": {"COFFEE": 0.7, "WATER": 0.3},
                "COFFEE": {"WATER": 0.6, "RADIO": 0.4},
                "WATER": {"COFFEE": 1.0},
                "WATER>COFFEE": {"RADIO": 0.9, "OJ": 0.1},
                "RADIO": {"WATER": 1.0},
                "OJ": {"WATER": 1.0},
            },
        },
        {"from_day": 3, "transitions": {"START": {"TV": 1.0}, "TV": {"TV": 1.0}}},
    ],
}


def test_bayes_suggests_what_the_true_profile_makes_most_probable() -> None:
    ana = parse_profile(PROFILE, BUILDING)
    bayes = SIMULATED_AGENTS["bayes"].for_user(BUILDING, None, ana)
    assert isinstance(bayes, BayesAgent)
    assert bayes.suggest(moment(1, [])) == "COFFEE"  # 0.7
    assert bayes.suggest(moment(1, ["COFFEE"])) == "WATER"  # 0.6
    assert bayes.suggest(moment(1, ["COFFEE", "WATER"])) == "COFFEE"  # 1.0
    assert bayes.suggest(moment(1, ["COFFEE", "WATER", "COFFEE"])) == "RADIO"  # WATER>COFFEE
    assert bayes.suggest(moment(3, [])) == "TV"  # the routine of day 3 on
    with pytest.raises(ValidationError, match="bayes needs the user's profile"):
        SIMULATED_AGENTS["bayes"].for_user(BUILDING, None)


def test_bayes_is_taken_as_often_as_its_want_is_the_most_probable() -> None:
    """On a user whose every row has one want at 0.75, bayes is right 3 wants in 4."""
    rows = {"START": {"COFFEE": 0.75, "WATER": 0.25}}
    rows |= {w: {"COFFEE": 0.25, "WATER": 0.75} for w in ("COFFEE", "WATER")}
    user = parse_profile(PROFILE | {"wants_per_day": 8, "phases": [{"from_day": 1,
                         "transitions": rows}]}, BUILDING)  # fmt: skip
    days = simulate_days(user, BUILDING, BayesAgent(user), 300, seed=1)
    rate = sum(d.accepted for d in days) / sum(d.wants for d in days)
    assert rate == pytest.approx(0.75, abs=0.02)  # 2,400 wants: a standard error of 0.009
