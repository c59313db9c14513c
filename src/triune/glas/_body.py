"""On-line GLAS's body interface: the hold on a Gymnasium environment, the sensor, the actuator.

Any Gymnasium environment with discrete observations and actions will do. The
actuator's action steps the environment; the result waits in the
:class:`EnvironmentLink` until the sensor takes it.
"""

from __future__ import annotations

import threading
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

from triune._jsonable import to_jsonable
from triune.core import Codelet, Event, Group
from triune.errors import StateError, ValidationError

if TYPE_CHECKING:
    from triune.glas._executive import ActionSelection


LOG_KEEP = 100_000
"""How many recent steps the on-line agent's environment log keeps by default."""


class EnvironmentLink:
    """The body interface's hold on a Gymnasium environment with discrete spaces.

    The actuator's action steps the environment; the result waits here until the
    sensor takes it. An episode that ends is followed at once by a new one.
    """

    def __init__(self, env: Any, seed: int, keep: int = LOG_KEEP) -> None:
        from gymnasium import spaces

        if not isinstance(env.observation_space, spaces.Discrete) or not isinstance(
            env.action_space, spaces.Discrete
        ):
            raise ValidationError(
                "on-line GLAS needs an environment with discrete observations and actions, "
                f"got {env.observation_space} and {env.action_space}"
            )
        self.env = env
        self.seed = seed
        self.n_stimuli = int(env.observation_space.n)
        self.n_actions = int(env.action_space.n)
        self.started = False
        self.pending: tuple[int, float] | None = None
        self.observation: int | None = None
        self.steps = 0
        self.log: deque[dict[str, Any]] = deque(maxlen=keep)
        """One entry per recent step (at most ``keep``; :attr:`steps` counts them all): the
        stimulus answered, the action, the reward, and ``info``."""
        self._lock = threading.Lock()

    def start(self) -> int:
        """Reset the environment (seeded) and return the first observation."""
        with self._lock:
            observation, _ = self.env.reset(seed=self.seed)
            self.started = True
            self.observation = int(observation)
            return self.observation

    def act(self, action: int, greedy: int | None = None) -> dict[str, Any]:
        """Step the environment with ``action``; keep the result for the sensor.

        Returns:
            The step's entry in :attr:`log`.
        """
        with self._lock:
            if self.observation is None:
                raise StateError("the environment link was not started")
            answered = self.observation
            observation, reward, terminated, truncated, info = self.env.step(action)
            if terminated or truncated:
                observation, _ = self.env.reset()
            self.steps += 1
            entry = {
                "stimulus": answered,
                "action": int(action),
                "greedy": greedy,
                "reward": float(reward),
                "info": dict(info),
            }
            self.log.append(entry)
            self.observation = int(observation)
            self.pending = (int(observation), float(reward))
            return entry

    def take(self) -> tuple[int, float] | None:
        """The (next observation, reward) of the last step, once."""
        with self._lock:
            pending, self.pending = self.pending, None
            return pending

    def state(self) -> dict[str, Any]:
        """The link and its environment as JSON data (the environment needs ``get_state()``)."""
        getter = getattr(self.env.unwrapped, "get_state", None)
        if getter is None:
            raise StateError(
                f"{type(self.env.unwrapped).__name__} cannot be checkpointed: it has no get_state()"
            )
        return {
            "env": getter(),
            "np_random": to_jsonable(self.env.unwrapped.np_random.bit_generator.state),
            "started": self.started,
            "pending": self.pending,
            "observation": self.observation,
            "steps": self.steps,
            "log": list(self.log),
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state` (the environment must have ``set_state()``).

        Raises:
            StateError: the environment has no ``set_state()``.
        """
        env = self.env.unwrapped
        if not callable(getattr(env, "set_state", None)):
            raise StateError(
                f"{type(env).__name__} cannot be restored to a saved state: it has no set_state()"
            )
        self.env.reset(seed=self.seed)  # through the wrappers, which keep their own bookkeeping
        env.np_random.bit_generator.state = state["np_random"]
        env.set_state(state["env"])
        self.started = bool(state["started"])
        self.pending = (
            None
            if state["pending"] is None
            else (int(state["pending"][0]), float(state["pending"][1]))
        )
        self.observation = state["observation"]
        self.steps = int(state["steps"])
        self.log = deque(state["log"], maxlen=self.log.maxlen)


@dataclass(frozen=True)
class EnvironmentStepped(Event):
    """The actuator stepped the environment (published on its mind's events).

    Attributes:
        stimulus: The observation the action answered.
        action: The action sent.
        greedy: The action the tree in use would have taken (``None`` before the first tree).
        reward: The reward the environment gave.
        info: The environment's ``info`` for the step.
    """

    kind: ClassVar[str] = "environment_stepped"
    stimulus: int
    action: int
    greedy: int | None
    reward: float
    info: dict[str, Any]


class Sensor(Codelet):
    """Body interface: writes the reward of the last action, then the new stimulus."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, link: EnvironmentLink, period: float = 0.0005) -> None:
        super().__init__("sensor", outputs=["reward", "stimulus"], period=period)
        self.link = link

    def proc(self) -> None:
        """Sense: the first observation, or the result of the last step."""
        if not self.link.started:
            self.write("stimulus", self.link.start())
            return
        result = self.link.take()
        if result is not None:
            observation, reward = result
            self.write("reward", reward)
            self.write("stimulus", observation)


class Actuator(Codelet):
    """Body interface: sends each new action to the environment."""

    default_group = Group.BODY_INTERFACE

    def __init__(self, link: EnvironmentLink, selector: ActionSelection) -> None:
        super().__init__("actuator", inputs=["action"], on_change=True, period=0.0)
        self.link = link
        self.selector = selector
        self.sent = 0

    def state(self) -> dict[str, Any]:
        """What it keeps of its own: the version of the last action sent."""
        return {"sent": self.sent}

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.sent = int(state["sent"])

    def proc(self) -> None:
        """Act, once per action written."""
        action = self.input("action")
        if action.version > self.sent:
            self.sent = action.version
            entry = self.link.act(int(action.info), self.selector.last_greedy)
            mind = self.mind
            if mind is not None and mind.events.active:
                step = None if mind.is_running else mind.step_count
                mind.events.publish(EnvironmentStepped, step, **entry)
