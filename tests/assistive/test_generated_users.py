"""Users no one here wrote: generated profiles of order 1, 2 and 3."""

from __future__ import annotations

import json
import statistics
from pathlib import Path

import pytest

from triune.assistive.users import (
    BayesAgent,
    Markov1Agent,
    generate_profiles,
    parse_profile,
    simulate_days,
)
from triune.assistive.world import load_building
from triune.cli import main
from triune.errors import ValidationError

BUILDING = load_building()


@pytest.mark.parametrize("order", [1, 2, 3])
def test_a_profile_of_order_k_has_a_row_for_every_history_up_to_k(order: int) -> None:
    (data,) = generate_profiles(order, 1, 7, BUILDING, wants=4)
    user = parse_profile(data, BUILDING)  # valid
    rows = user.phases[0].rows
    assert len(rows) == 1 + sum(4**k for k in range(1, order + 1))  # START, 4, 16, 64
    assert {len(key) for key in rows} == set(range(order + 1))
    assert all(p >= 1e-3 * 0.99 for row in rows.values() for p in row.values())  # no zero


def test_the_same_seed_gives_the_same_users_and_another_seed_others() -> None:
    first = generate_profiles(2, 3, 11, BUILDING)
    assert first == generate_profiles(2, 3, 11, BUILDING)
    assert first != generate_profiles(2, 3, 12, BUILDING)
    assert len({json.dumps(d["transitions"], sort_keys=True) for d in first}) == 3


def test_phases_are_routines_drawn_anew() -> None:
    (data,) = generate_profiles(1, 1, 0, BUILDING, phases=2, phase_days=10)
    user = parse_profile(data, BUILDING)
    assert [p.from_day for p in user.phases] == [1, 11]
    assert user.phases[0].rows != user.phases[1].rows


def test_an_order_two_user_is_one_that_knowing_two_wants_helps() -> None:
    """The ceiling against the first-order counter, last 7 of 30 days, 5 users (seeded)."""
    gaps = []
    for data in generate_profiles(2, 5, 0, BUILDING):
        user = parse_profile(data, BUILDING)
        rates = []
        for agent in (BayesAgent(user), Markov1Agent()):
            last = simulate_days(user, BUILDING, agent, 30, seed=0)[-7:]
            rates.append(sum(d.accepted for d in last) / sum(d.wants for d in last))
        gaps.append(rates[0] - rates[1])
    assert statistics.mean(gaps) >= 0.1


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(ValidationError, match="--order must be 1, 2 or 3"):
        generate_profiles(4, 1, 0, BUILDING)
    with pytest.raises(ValidationError, match="--wants must be at most the building's 8"):
        generate_profiles(1, 1, 0, BUILDING, wants=9)
    with pytest.raises(ValidationError, match="--concentration must be in"):
        generate_profiles(1, 1, 0, BUILDING, concentration=0.0)


def test_the_command_writes_the_files_and_never_overwrites(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "users"
    args = ["assistive", "users", "generate", "--order", "3", "--count", "2", "--seed", "5"]
    assert main([*args, "-o", str(out)]) == 0
    files = sorted(out.iterdir())
    assert [f.name for f in files] == ["order3-5-1.json", "order3-5-2.json"]
    before = files[0].read_text()
    assert main([*args, "-o", str(out)]) == 2
    assert "exists already (nothing was written)" in capsys.readouterr().err
    assert files[0].read_text() == before
    assert main(["assistive", "simulate", "--user", str(files[0]), "--agent", "bayes",
                 "--days", "7", "--json"]) == 0  # fmt: skip
    assert main([*args, "--wants", "1", "-o", str(tmp_path / "none")]) == 2
    assert not (tmp_path / "none").exists()


@pytest.mark.parametrize("seed", [0, 1])
def test_the_learning_agent_beats_markov1_on_a_generated_second_order_user(seed: int) -> None:
    from triune.assistive.agent import LearningAgent

    (data,) = generate_profiles(2, 1, 0, BUILDING)  # the first user the generator gives
    user = parse_profile(data, BUILDING)

    def last_week(agent: object) -> float:
        days = simulate_days(user, BUILDING, agent, 30, seed)[-7:]  # type: ignore[arg-type]
        return sum(d.accepted for d in days) / sum(d.wants for d in days)

    assert last_week(LearningAgent(BUILDING)) >= last_week(Markov1Agent()) + 0.05
