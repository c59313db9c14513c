"""A behavior network in a mind that acts on a world: a Python object or a Gymnasium env."""

from __future__ import annotations

from typing import Any

import pytest

from triune import Mind
from triune.bn import ActionCodelet, Behavior, BehaviorNetwork, Goals, GymWorld, NetworkBinding
from triune.errors import ValidationError


class Switch:
    """A lamp: TURN_ON makes it on, TURN_OFF off; it remembers every act."""

    def __init__(self) -> None:
        self.on = False
        self.acts: list[str] = []

    def propositions(self) -> set[str]:
        return {"on"} if self.on else {"off"}

    def act(self, behavior: str) -> None:
        self.acts.append(behavior)
        self.on = behavior == "TURN_ON"


def lamp() -> BehaviorNetwork:
    return BehaviorNetwork(
        [
            Behavior("TURN_ON", ["off"], add=["on"], delete=["off"]),
            Behavior("TURN_OFF", ["on"], add=["off"], delete=["on"]),
        ],
        goals=Goals(permanent=["on"]),
    )


def test_each_selection_is_handed_to_the_world_and_the_next_cycle_sees_what_came_of_it() -> None:
    world = Switch()
    mind = Mind(seed=0)
    binding = NetworkBinding(mind, lamp(), world=world)
    assert binding.state.info == frozenset({"off"})  # the first cycle sees the world as it is
    assert mind.codelets[-1] is binding.action and binding.action.group == "body_interface"
    states = []
    for _ in range(40):
        mind.step()
        states.append(binding.state.info)
    selected = [name for name, _ in binding.history if name is not None]
    assert world.acts == selected and selected[0] == "TURN_ON"  # the goal wants it on
    assert binding.action is not None and binding.action.acted == len(selected)
    first = next(i for i, (name, _) in enumerate(binding.history) if name)
    assert states[first] == frozenset({"on"}) and states[first - 1] == frozenset({"off"})
    for i, (name, _) in enumerate(binding.history):  # what each act did, the state shows at once
        if name is not None:
            assert states[i] == frozenset({"on" if name == "TURN_ON" else "off"}), i


def test_a_world_without_the_two_methods_is_refused_by_name() -> None:
    with pytest.raises(ValidationError, match="a world needs propositions\\(\\) and act"):
        ActionCodelet(object())  # type: ignore[arg-type]


class Line:
    """A gymnasium env of our own: a walk on cells 0..3; reaching 3 ends the episode (reward 1)."""

    def __init__(self) -> None:
        import gymnasium

        self.action_space = gymnasium.spaces.Discrete(2)  # 0 left, 1 right
        self.observation_space = gymnasium.spaces.Discrete(4)
        self.cell = 0
        self.resets: list[int | None] = []

    def reset(self, *, seed: int | None = None) -> tuple[int, dict[str, Any]]:
        self.resets.append(seed)
        self.cell = 0
        return self.cell, {"reset": True}

    def step(self, action: int) -> tuple[int, float, bool, bool, dict[str, Any]]:
        self.cell = max(0, min(3, self.cell + (1 if action == 1 else -1)))
        done = self.cell == 3
        return self.cell, 1.0 if done else 0.0, done, False, {"cell": self.cell}


def test_a_gymnasium_env_is_a_world_whose_actions_are_the_behaviors() -> None:
    pytest.importorskip("gymnasium")
    env = Line()
    world = GymWorld(
        env, lambda cell: {"at_start"} if cell == 0 else set(), behaviors=["LEFT", "RIGHT"], seed=7
    )
    assert world.actions == {"LEFT": 0, "RIGHT": 1} and env.resets == [7]
    assert world.propositions() == frozenset({"at_start"})
    for _ in range(3):
        world.act("RIGHT")  # the third reaches cell 3: the episode ends, the env resets
    assert world.episodes == 1 and env.resets == [7, 8] and world.rewards == [0.0, 0.0, 1.0]
    assert world.propositions() == frozenset({"at_start"}) and world.last_info == {"reset": True}
    world.act("LEFT")
    assert world.last_info == {"cell": 0}
    with pytest.raises(ValidationError, match="'JUMP' has no action; actions: LEFT, RIGHT"):
        world.act("JUMP")
    with pytest.raises(ValidationError, match="3 behaviors, but the action space"):
        GymWorld(Line(), lambda cell: set(), behaviors=["A", "B", "C"])
    with pytest.raises(ValidationError, match="give actions"):
        GymWorld(Line(), lambda cell: set())


def test_a_network_in_a_mind_walks_a_gymnasium_env_to_its_goal_episode_after_episode() -> None:
    pytest.importorskip("gymnasium")
    env = Line()
    world = GymWorld(
        env, lambda cell: {"left_open"} if cell > 0 else {"at_start"}, {"FORWARD": 1}, seed=0
    )
    network = BehaviorNetwork(
        [Behavior("FORWARD", [], add=["at_goal"], delete=["at_start"])],
        goals=Goals(permanent=["at_goal"]),
    )
    mind = Mind(seed=0)
    NetworkBinding(mind, network, world=world)
    mind.run(200)
    assert world.episodes >= 2 and sum(world.rewards) == world.episodes  # one reward an episode
