"""Whole episodes in MiniGrid's own worlds, the agent seeing only the observations."""

from __future__ import annotations

import pytest

pytest.importorskip("minigrid", reason="the MiniGrid tests need the extra minigrid")

from triune.cli import main
from triune.minigrid import GridAgent
from triune.minigrid._episode import make_env, run_episode
from triune.minigrid._hidden import ObservationOnly, PastTheObservationError


@pytest.mark.parametrize(
    ("env_id", "steps", "size"),
    [
        # from (1, 1) facing east the goal at (3, 3) is in view: 2 forward, right, 2 forward
        ("MiniGrid-Empty-5x5-v0", 5, 5),
        # the goal at (4, 4): 3 forward, right, 3 forward
        ("MiniGrid-Empty-6x6-v0", 7, 6),
    ],
)
def test_in_an_empty_room_the_agent_walks_the_hand_counted_path(
    env_id: str, steps: int, size: int
) -> None:
    for seed in (0, 1):
        episode = run_episode(make_env(env_id), seed, env_id)
        max_steps = 4 * size * size
        assert (episode.success, episode.steps) == (True, steps)
        assert episode.reward == pytest.approx(1 - 0.9 * steps / max_steps)


@pytest.mark.parametrize(
    "env_id", ["MiniGrid-DoorKey-8x8-v0", "MiniGrid-FourRooms-v0", "MiniGrid-MultiRoom-N6-v0"]
)
def test_whole_episodes_succeed_on_fixed_seeds(env_id: str) -> None:
    env = make_env(env_id)
    episodes = [run_episode(env, seed, env_id) for seed in range(5)]
    assert all(e.success for e in episodes), [e.behaviors for e in episodes if not e.success]


def test_on_doorkey_the_network_picks_up_the_key_then_unlocks_the_door() -> None:
    episode = run_episode(make_env("MiniGrid-DoorKey-8x8-v0"), 0)
    chosen = [b for b in episode.behaviors if b != "EXPLORE"]
    assert chosen[:2] == ["PICK_UP(key,yellow)", "UNLOCK(yellow)"] and chosen[-1] == "GO_TO_GOAL"


def test_nothing_reaches_past_the_observation() -> None:
    world = ObservationOnly(make_env("MiniGrid-Empty-5x5-v0"))
    observation, _ = world.reset(seed=0)
    GridAgent(observation)  # an agent is made from the observation alone
    with pytest.raises(PastTheObservationError, match="'unwrapped' is past the observation"):
        world.unwrapped  # noqa: B018
    with pytest.raises(PastTheObservationError):
        world.agent_pos  # noqa: B018


def test_the_command_runs_episodes(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["minigrid", "run", "MiniGrid-Empty-5x5-v0", "--episodes", "2", "--json"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 3 and '"success": true' in lines[0] and '"summary"' in lines[-1]
    assert main(["minigrid", "run", "MiniGrid-Nope-v0"]) == 2
    assert capsys.readouterr().err.strip() == (
        "triune: error: minigrid: no environment called 'MiniGrid-Nope-v0'"
    )
