"""The agents' two protocols: the suggestion agent's backends, and the simulated users' helpers.

A helper of simulated users is one class: this file defines one (``yesterday``: it suggests
what the user wanted at the same place of the day before), registers it, and the simulation and
the command line run it by its name.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import ClassVar

import pytest

from triune.assistive.agent import (
    BACKENDS,
    EngineSuggestionAgent,
    MindSuggestionAgent,
    Moment,
    SuggestionAgent,
)
from triune.assistive.users import (
    SIMULATED_AGENTS,
    SimulatedUser,
    UserAgent,
    register_user_agent,
    shipped_profile,
    simulate_days,
)
from triune.assistive.world import Agenda, Building, load_building
from triune.cli import main
from triune.errors import ValidationError

BUILDING = load_building()


class YesterdayAgent:
    """Suggests the want of the day before at the same place of the day (nothing on day 1)."""

    name: ClassVar[str] = "yesterday"

    def __init__(self) -> None:
        self.wanted: dict[int, str] = {}

    @classmethod
    def for_user(
        cls, building: Building, agenda: Agenda | None, profile: SimulatedUser | None = None
    ) -> UserAgent:
        return cls()

    def suggest(self, moment: Moment) -> str | None:
        return self.wanted.get(moment.index)

    def observe(self, moment: Moment, want: str, accepted: bool) -> None:
        self.wanted[moment.index] = want


@pytest.fixture
def yesterday() -> Iterator[type[UserAgent]]:
    register_user_agent(YesterdayAgent)
    yield YesterdayAgent
    SIMULATED_AGENTS.pop(YesterdayAgent.name)


def test_the_shipped_helpers_are_registered_classes_of_one_protocol() -> None:
    assert list(SIMULATED_AGENTS) == [
        "none",
        "thesis",
        "markov1",
        "ngram",
        "learning",
        "bayes",
        "oracle",
        "pomdp",
    ]
    profile = shipped_profile("first-order", BUILDING)
    for name, kind in SIMULATED_AGENTS.items():
        agent = kind.for_user(BUILDING, None, profile)
        assert isinstance(agent, kind) and agent.name == name
        days = simulate_days(profile, BUILDING, agent, 2, seed=0)
        assert len(days) == 2 and all(d.interactions > 0 for d in days)

    class Impostor(YesterdayAgent):
        name: ClassVar[str] = "oracle"

    with pytest.raises(ValidationError, match="'oracle' is registered already"):
        register_user_agent(Impostor)


def test_a_helper_defined_outside_runs_in_the_simulation_and_the_command(
    yesterday: type[UserAgent], capsys: pytest.CaptureFixture[str]
) -> None:
    profile = shipped_profile("first-order", BUILDING)
    days = simulate_days(profile, BUILDING, yesterday.for_user(BUILDING, None), 7, seed=0)
    none = SIMULATED_AGENTS["none"].for_user(BUILDING, None)
    assert simulate_days(profile, BUILDING, none, 7, 0)[0] == days[0]  # nothing to go by
    assert days[0].accepted == 0 and sum(d.accepted for d in days[1:]) > 0
    args = ["assistive", "simulate", "--user", "first-order", "--agent", "yesterday"]
    assert main([*args, "--days", "7", "--json"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert lines[-1]["summary"]["agent"] == "yesterday"
    assert [line["accepted"] for line in lines[:-1]] == [d.accepted for d in days]


@pytest.mark.parametrize("backend", list(BACKENDS))
def test_each_backend_is_a_suggestion_agent_that_suggests_alike(backend: str) -> None:
    kind = BACKENDS[backend]
    assert issubclass(kind, SuggestionAgent) and kind.backend == backend
    agent, reference = kind(), EngineSuggestionAgent()
    for a in (agent, reference):
        a.controller.at("HALL1")
        a.run(40)
    assert agent.steps == 40 and agent.suggestions == reference.suggestions
    assert list(agent.trace) == list(reference.trace)
    assert {MindSuggestionAgent.backend, EngineSuggestionAgent.backend} == set(BACKENDS)
