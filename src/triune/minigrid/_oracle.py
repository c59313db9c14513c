"""The shortest-path oracle: the fewest actions to success, read from the whole world.

It exists only to measure: the limit no agent that sees only its views can reach. From the
episode's first state it searches breadth first over the states the environment's own step
gives — the agent's cell and direction, what it carries and the whole grid (doors' states,
things moved) — stepping copies of the environment, so that the world's rules are its own.
It reads the environment's internals, which the agent never does; in a world that moves by
itself, each copy moves as the world would have, so the oracle knows that future too.
"""

from __future__ import annotations

import copy
from collections import deque
from typing import Any

ACTIONS = range(6)
"""Left, right, forward, pick up, drop, toggle (``done`` does nothing in these worlds)."""
MAX_STATES = 300_000
"""The most states one search keeps."""


def _key(env: Any) -> tuple[Any, ...]:
    world = env.unwrapped
    held = world.carrying
    return (
        tuple(world.agent_pos),
        int(world.agent_dir),
        None if held is None else (held.type, held.color),
        world.grid.encode().tobytes(),
    )


def oracle_steps(env: Any, seed: int) -> int | None:
    """The fewest actions that end the episode of ``seed`` with a reward.

    ``None`` when none is found within :data:`MAX_STATES` states.
    """
    env.reset(seed=seed)
    start = copy.deepcopy(env)
    seen = {_key(start)}
    queue: deque[tuple[Any, int]] = deque([(start, 0)])
    while queue and len(seen) < MAX_STATES:
        state, depth = queue.popleft()
        for action in ACTIONS:
            nxt = copy.deepcopy(state)
            _, reward, terminated, truncated, _ = nxt.step(action)
            if terminated or truncated:
                if reward > 0:
                    return depth + 1
                continue
            key = _key(nxt)
            if key not in seen:
                seen.add(key)
                queue.append((nxt, depth + 1))
    return None
