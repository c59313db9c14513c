"""The triune agent: GLAS learning a routine, its prediction advising the thesis' network."""

from __future__ import annotations

import json
from collections import Counter

import pytest

from triune.assistive.agent import (
    CodeletAdviser,
    DirectAdviser,
    EngineSuggestionAgent,
    LearningAgent,
    MindSuggestionAgent,
    Prediction,
    RoutineLearner,
    prediction_advice,
)
from triune.assistive.users import (
    SHIPPED_PROFILES,
    Day,
    Markov1Agent,
    ThesisAgent,
    parse_profile,
    shipped_profile,
    simulate_days,
)
from triune.assistive.world import load_building
from triune.bn import Parameters
from triune.errors import ValidationError

from .test_simulated_users import SURE

BUILDING = load_building()


def accept_rate(days: list[Day], first: int) -> float:
    later = days[first - 1 :]
    return sum(d.accepted for d in later) / sum(d.wants for d in later)


def test_the_learner_predicts_a_sure_routine_and_says_how_often_it_held() -> None:
    learner = RoutineLearner(BUILDING.actions())
    assert learner.predict([]) is None  # nothing learned yet
    for _ in range(6):
        learner.record_day(["COFFEE", "WATER", "COFFEE", "WATER"])
    day = ["COFFEE", "WATER", "COFFEE", "WATER"]
    for k in range(4):
        prediction = learner.predict(day[:k])
        assert prediction is not None
        assert prediction.want == day[k] and prediction.confidence == 1.0
    first = learner.predict([])
    assert first is not None
    # six days, each starting with COFFEE: the day's start node answered six times
    assert first.reason() == "After the day's start you wanted COFFEE 6 of 6 times"


def test_the_reason_counts_what_the_node_answered() -> None:
    after = Prediction("RADIO", {"RADIO": 0.9, "TV": 0.1}, 10, ("WATER", "COFFEE"))
    assert after.reason() == "After WATER then COFFEE you wanted RADIO 9 of 10 times"
    root = Prediction("WATER", {"WATER": 0.75, "OJ": 0.25}, 8, ())
    assert root.reason() == "When nothing else applies, you wanted WATER 6 of 8 times"


def test_on_a_two_want_history_the_tree_says_which_history() -> None:
    two = shipped_profile("two-history", BUILDING)
    agent = LearningAgent(BUILDING)
    simulate_days(two, BUILDING, agent, 20, seed=0)
    learner = agent.learner
    # the profile: after WATER then COFFEE mostly RADIO, after RADIO then COFFEE mostly WATER
    after_water = learner.predict(["WATER", "COFFEE"])
    after_radio = learner.predict(["RADIO", "COFFEE"])
    assert after_water is not None and after_radio is not None
    assert (after_water.want, after_radio.want) == ("RADIO", "WATER")
    # the tree found says it this way: a start node "two wants back: RADIO" takes over from
    # the last want's start node, and the start node "last want: COFFEE" answers the rest
    tree = learner.tree
    kinds = tree.kinds()
    starts = {
        tree.stimulus_name(tree.stimuli[k]): k + 1 for k in range(tree.n) if kinds[k] == "start"
    }
    assert "2:RADIO" in starts and not tree.children(starts["1:COFFEE"])
    assert after_radio.context == ("RADIO", "*") and after_water.context == ("COFFEE",)
    # recount by hand, over the days learned from and the day in progress
    two_back: Counter[str] = Counter()
    after_coffee: Counter[str] = Counter()
    takes_over = {name.removeprefix("2:") for name in starts if name.startswith("2:")}
    for day in [*learner.days, learner.today]:
        for k, want in enumerate(day):
            if k >= 2 and day[k - 2] == "RADIO":
                two_back[want] += 1
            elif k >= 1 and day[k - 1] == "COFFEE" and (k < 2 or day[k - 2] not in takes_over):
                after_coffee[want] += 1
    assert after_radio.reason() == (
        f"After RADIO then any want you wanted WATER {two_back['WATER']} of "
        f"{sum(two_back.values())} times"
    )
    assert after_water.reason() == (
        f"After COFFEE you wanted RADIO {after_coffee['RADIO']} of "
        f"{sum(after_coffee.values())} times"
    )


def test_each_want_is_shown_to_glas_as_its_history_most_recent_first() -> None:
    learner = RoutineLearner(["WATER", "COFFEE", "RADIO"], depth=3)
    assert learner.positions == (1, 3, 2)
    learner.days = [("WATER", "COFFEE", "RADIO")]
    events = learner._events()
    names = [learner.stimuli[s] for s in events.stimuli.tolist()]
    # the last want, then three back, then two back; before the day's start: the day's start
    assert names == [
        *("1:START", "3:START", "2:START"),
        *("1:WATER", "3:START", "2:START"),
        *("1:COFFEE", "3:START", "2:WATER"),
    ]
    # only the last event of a want is rewarded, with the reward of a foreseen want
    assert events.rewards.tolist() == [0.0, 0.0, 4.0] * 3
    assert [learner.actions[a] for a in events.actions.tolist()[::3]] == [
        "WATER",
        "COFFEE",
        "RADIO",
    ]


def test_the_learner_learns_from_the_day_in_progress() -> None:
    learner = RoutineLearner(["WATER", "COFFEE"], depth=1)
    learner.record_day(["WATER", "WATER", "WATER"])
    before = learner.predict([])
    assert before is not None and (before.want, before.seen) == ("WATER", 3)
    # today started with COFFEE: the start of a day is now answered by what today showed
    learner.record_day(["COFFEE", "WATER", "COFFEE"], finished=False)
    during = learner.predict([])
    assert during is not None and (during.want, during.seen) == ("COFFEE", 1)
    assert list(learner.today) == ["COFFEE", "WATER", "COFFEE"] and learner.learned == 1
    learner.record_day(["COFFEE", "WATER", "COFFEE", "WATER"])
    assert not learner.today and learner.learned == 2 and len(learner.days) == 2


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("depth", 0, "depth"),
        ("depth", 7, "depth"),
        ("growth", 0, "growth"),
        ("reward", 0.0, "reward"),
        ("reward", float("nan"), "reward"),
    ],
)
def test_the_learner_refuses_settings_out_of_range(field: str, value: float, message: str) -> None:
    with pytest.raises(ValidationError, match=f"routine learner: {message}"):
        RoutineLearner(["WATER"], **{field: value})  # type: ignore[arg-type]


def test_the_learner_keeps_only_its_window_of_days() -> None:
    learner = RoutineLearner(["WATER", "RADIO"], window=2)
    for want in ("WATER", "RADIO", "RADIO"):
        learner.record_day([want, want])
    assert learner.days == [("RADIO", "RADIO"), ("RADIO", "RADIO")] and learner.learned == 3
    prediction = learner.predict([])
    assert prediction is not None and prediction.want == "RADIO"
    with pytest.raises(ValidationError, match="unknown want 'TV'"):
        learner.record_day(["TV"])
    with pytest.raises(ValidationError, match="distinct names other than START"):
        RoutineLearner(["START", "WATER"])


def test_the_advice_is_the_confidence_times_phi_over_gamma() -> None:
    prediction = Prediction("RADIO", {"RADIO": 0.9, "TV": 0.1}, 10, ())
    # the thesis' φ = 0.1 and γ = 0.01: 0.9 · 0.1 / 0.01 = 9
    assert prediction_advice(prediction, Parameters()) == {"DO_RADIO": pytest.approx(9.0)}
    assert prediction_advice(prediction, Parameters(phi=0.2, gamma=0.1)) == {
        "DO_RADIO": pytest.approx(1.8)
    }
    assert prediction_advice(None, Parameters()) == {}


def test_on_a_sure_routine_it_is_the_thesis_agent_then_the_oracle() -> None:
    sure = parse_profile(SURE, BUILDING)
    learning = simulate_days(sure, BUILDING, LearningAgent(BUILDING), 7)
    thesis = simulate_days(sure, BUILDING, ThesisAgent(BUILDING), 1)
    # day 1: nothing learned, no advice: the thesis' network, as the thesis agent
    assert (learning[0].accepted, learning[0].interactions) == (
        thesis[0].accepted,
        thesis[0].interactions,
    )
    # from day 2 every want was foreseen (one day shows every transition) and accepted:
    # 6 interactions each, as the oracle's (test_simulated_users)
    assert [(d.accepted, d.interactions) for d in learning[1:]] == [(4, 24)] * 6


def test_in_a_mind_it_suggests_as_on_the_engine() -> None:
    two = shipped_profile("two-history", BUILDING)
    engine, mind = LearningAgent(BUILDING), LearningAgent(BUILDING, backend="mind")
    assert isinstance(mind.adviser, CodeletAdviser) and isinstance(engine.adviser, DirectAdviser)
    assert isinstance(mind.agent, MindSuggestionAgent)
    assert isinstance(engine.agent, EngineSuggestionAgent)
    assert mind.adviser.routine in mind.agent.mind.codelets
    assert simulate_days(two, BUILDING, engine, 6, seed=3) == simulate_days(
        two, BUILDING, mind, 6, seed=3
    )
    assert mind.prediction == engine.prediction and mind.reason == engine.reason
    assert mind.agent.binding.advice.info == engine.agent.network.advice


@pytest.mark.parametrize("seed", [0, 1])
def test_it_beats_markov1_where_the_want_depends_on_two_before(seed: int) -> None:
    two = shipped_profile("two-history", BUILDING)
    learning = simulate_days(two, BUILDING, LearningAgent(BUILDING), 20, seed)
    markov = simulate_days(two, BUILDING, Markov1Agent(), 20, seed)
    # after COFFEE, markov1 can only guess (half RADIO, half WATER); GLAS's tree tells
    # WATER>COFFEE from RADIO>COFFEE. Days 8 to 20, on these seeds: 0.88 and 0.89 against
    # 0.70 and 0.71
    assert accept_rate(learning, 8) >= accept_rate(markov, 8) + 0.15


def test_the_command_runs_the_learning_agent_on_a_shipped_profile(
    capsys: pytest.CaptureFixture[str],
) -> None:
    from triune.cli import main

    assert main(["assistive", "simulate", "--user", "first-order", "--agent", "learning",
                 "--days", "7", "--json"]) == 0  # fmt: skip
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(lines) == 8 and lines[-1]["summary"]["agent"] == "learning"
    assert main(["assistive", "simulate", "--user", "first-order", "--agent", "learning",
                 "--days", "7"]) == 0  # fmt: skip
    out = capsys.readouterr().out
    assert "the routine GLAS learned from the last 6 days:" in out and "root" in out
    assert set(SHIPPED_PROFILES) == {"first-order", "two-history", "routine-change"}
    with pytest.raises(ValidationError, match="no shipped profile 'nobody'"):
        shipped_profile("nobody", BUILDING)


def test_with_the_go_behaviors_on_the_network_wanders_among_them() -> None:
    from triune.assistive.agent import EngineSuggestionAgent

    reached = []
    for room in ("ROOM3", "ROOM1", "HALL1", "ROOM2", "ELV2"):
        for advice in ({}, {"DO_RADIO": 10.0}):
            agent = EngineSuggestionAgent(BUILDING)
            agent.controller.perform_goto = True
            agent.controller.at(room)
            agent.advise(advice)
            made = []
            for _ in range(50):
                agent.step()
                assert agent.last_result is not None
                selected = agent.last_result.selected
                if selected is not None:
                    made.append(selected)
                    if selected.startswith("GO_"):
                        agent.controller.at(selected.removeprefix("GO_"))
            assert len(made) >= 45  # a selection nearly every step
            reached += [(room, bool(advice), s) for s in made if not s.startswith("GO_")]
    # unadvised, only GO behaviors; advised to RADIO, one DO behavior, from one room of five
    assert reached == [("ROOM2", True, "DO_RADIO_AT_ROOM1")]


def test_the_network_sees_the_agenda_at_the_time_of_each_want() -> None:
    import datetime as dt
    from pathlib import Path

    from triune.assistive.agent import Moment
    from triune.assistive.world import load_agenda

    example = Path(__file__).resolve().parents[2] / "examples" / "assistive" / "agenda.ics"
    agent = LearningAgent(BUILDING, load_agenda(example))  # coffee every day 10:00-10:30
    at_ten = dt.datetime(2026, 12, 16, 10, 0)  # the agenda begins on 2026-12-14
    agent.suggest(Moment(1, 2, "HALL1", at_ten, ("WATER", "OJ"), "COFFEE"))
    assert agent.agent.controller.time == at_ten
    assert "TIME_COFFEE" in agent.agent.controller.state()


def test_a_history_never_seen_is_a_guess_without_advice() -> None:
    guess = Prediction("TV", {}, 0, ("RADIO",))
    assert guess.confidence == 0.0 and prediction_advice(guess, Parameters()) == {}
    assert guess.reason() == "A guess: TV (this history was not seen in the days learned from)"
