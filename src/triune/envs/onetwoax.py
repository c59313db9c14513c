"""The 1-2-AX working-memory task as a Gymnasium environment (``triune/OneTwoAX-v0``).

Each observation is a stimulus code; the agent answers it with an action (I,
L or R) and receives the task's reward (see :func:`reward`); the next observation is the
next stimulus. Needs the ``gym`` extra (``pip install 'triune[gym]'``).

Generators:

- ``thesis`` (default): stimuli drawn uniformly from {1, 2, A, B, X, Y}
  (observation codes 0..6); an episode is ``episode_length`` stimuli, then it
  is truncated.
- ``standard``: the outer-loop/inner-pair stream of the PBWM literature, with
  the cue C and the probe Z (codes 7 and 8, observation codes 0..8); an epoch
  is ``outer_loops`` outer loops (25 by default) and an episode is ``epochs``
  epochs (1 by default), then it terminates.

``reset(options={"stimuli": [...]})`` replays a given sequence instead (the
episode ends with it), which is how the rewards of Table 5.3 are checked.

Every ``step`` returns in ``info``: ``stimulus`` (the stimulus answered),
``correct_action`` (its correct action), ``target`` (whether that is R),
``outer_loop`` (its outer loop in the episode, from 0; in the thesis stream a
digit begins an outer loop) and ``epoch`` (``outer_loop // outer_loops``).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from triune.envs._ids import ENV_ID
from triune.envs._onetwoax_rules import (
    ACTIONS,
    RIGHT,
    STIMULI,
    ReplayStream,
    StandardStream,
    Stimulus,
    Stream,
    ThesisStream,
    reward,
)
from triune.errors import ValidationError

GENERATORS = ("thesis", "standard")


class OneTwoAXEnv(gym.Env[np.int64, np.int64]):
    """The 1-2-AX task (see the module's documentation).

    Args:
        generator: ``thesis`` or ``standard``.
        episode_length: Stimuli per episode of the thesis stream.
        outer_loops: Outer loops per epoch.
        epochs: Epochs per episode of the standard stream.
        render_mode: ``"ansi"`` renders the last step as text, or ``None``.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}  # noqa: RUF012  # Gymnasium's own

    def __init__(
        self,
        generator: str = "thesis",
        episode_length: int = 100,
        outer_loops: int = 25,
        epochs: int = 1,
        render_mode: str | None = None,
    ) -> None:
        if generator not in GENERATORS:
            raise ValidationError(
                f"1-2-AX: unknown generator {generator!r}; generators: {', '.join(GENERATORS)}"
            )
        if min(episode_length, outer_loops, epochs) < 1:
            raise ValidationError(
                f"1-2-AX: episode_length, outer_loops and epochs must be >= 1, got "
                f"{episode_length}, {outer_loops} and {epochs}"
            )
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValidationError(f"1-2-AX: unknown render mode {render_mode!r}; modes: ansi")
        self.generator = generator
        self.episode_length = episode_length
        self.outer_loops = outer_loops
        self.epochs = epochs
        self.render_mode = render_mode
        self.n_stimuli = 7 if generator == "thesis" else 9
        self.observation_space = spaces.Discrete(self.n_stimuli)
        self.action_space = spaces.Discrete(3)
        self.stimulus_names = STIMULI[: self.n_stimuli]
        self.action_names = ACTIONS
        self._stream: Stream | None = None
        self._current: Stimulus | None = None
        self._upcoming: Stimulus | None = None
        self._steps = 0
        self._last: dict[str, Any] | None = None

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.int64, dict[str, Any]]:
        """Start an episode; returns the first stimulus and ``{"outer_loop": 0, "epoch": 0}``.

        Options:
            stimuli: Replay this sequence of stimulus codes instead of generating one.
        """
        super().reset(seed=seed)
        self._steps = 0
        self._last = None
        replay = (options or {}).get("stimuli")
        if replay is not None:
            codes = [int(c) for c in replay]
            if not codes or any(not 0 <= c < self.n_stimuli for c in codes):
                raise ValidationError(
                    f"1-2-AX: replayed stimuli must be codes 0..{self.n_stimuli - 1}"
                )
            self._stream = ReplayStream(self.np_random, codes)
        else:
            self._stream = self.new_stream()
        first = self._stream.next()
        if first is None:
            raise ValidationError("1-2-AX: the stream is empty")
        self._current = first
        self._upcoming = self._stream.next()
        loop = self._current.outer_loop
        return np.int64(self._current.code), {"outer_loop": loop, "epoch": loop // self.outer_loops}

    def new_stream(self) -> Stream:
        """The generator's stream, drawn from the environment's generator."""
        if self.generator == "thesis":
            return ThesisStream(self.np_random)
        return StandardStream(self.np_random)

    def reward_of(self, stimulus: int, chosen: int, correct: int) -> float:
        """The reward of answering ``stimulus`` with ``chosen`` (see :func:`reward`)."""
        return reward(stimulus, chosen, correct)

    def step(self, action: np.int64 | int) -> tuple[np.int64, float, bool, bool, dict[str, Any]]:
        """Answer the current stimulus; returns the next one, the reward, and the step's info."""
        if self._current is None or self._stream is None:
            raise ValidationError("1-2-AX: call reset() before step()")
        if not self.action_space.contains(np.int64(action)):
            raise ValidationError(f"1-2-AX: action must be 0 (I), 1 (L) or 2 (R), got {action!r}")
        answered = self._current
        chosen = int(action)
        value = self.reward_of(answered.code, chosen, answered.correct)
        self._steps += 1
        info = {
            "stimulus": answered.code,
            "correct_action": answered.correct,
            "target": answered.correct == RIGHT,
            "outer_loop": answered.outer_loop,
            "epoch": answered.outer_loop // self.outer_loops,
        }
        self._last = {**info, "action": chosen, "reward": value}
        upcoming = self._upcoming
        terminated = upcoming is None
        truncated = False
        last_loop = self.outer_loops * self.epochs
        if (
            upcoming is not None
            and self.generator == "standard"
            and upcoming.outer_loop >= last_loop
        ):
            terminated = True
        if (
            self.generator == "thesis"
            and self._steps >= self.episode_length
            and upcoming is not None
        ):
            truncated = True
        if upcoming is not None and not terminated:
            self._current = upcoming
            self._upcoming = self._stream.next()
        next_code = np.int64(self._current.code)
        return next_code, value, terminated, truncated, info

    def get_state(self) -> dict[str, Any]:
        """The environment's whole state as JSON data (for checkpoints)."""
        if self._stream is None or self._current is None:
            raise ValidationError("1-2-AX: there is no state before reset()")
        return {
            "stream": type(self._stream).__name__,
            "stream_state": self._stream.state(),
            "current": dict(vars(self._current)),
            "upcoming": None if self._upcoming is None else dict(vars(self._upcoming)),
            "steps": self._steps,
        }

    def set_state(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`get_state`: the episode continues from there."""
        try:
            stream = self.restored_stream(state["stream"])
        except (KeyError, TypeError):
            stream = None
        if stream is None:
            raise ValidationError("1-2-AX: not a state of get_state()")
        if set(state) != {"stream", "stream_state", "current", "upcoming", "steps"}:
            raise ValidationError(
                "1-2-AX: a state has the fields stream, stream_state, current, upcoming, steps"
            )
        current = _stimulus(state["current"], "current")
        upcoming = None if state["upcoming"] is None else _stimulus(state["upcoming"], "upcoming")
        steps = state["steps"]
        if type(steps) is not int or steps < 0:
            raise ValidationError(f"1-2-AX: field 'steps' must be a count >= 0, got {steps!r}")
        stream.restore(state["stream_state"])
        self._stream = stream
        self._current = current
        self._upcoming = upcoming
        self._steps = steps
        self._last = None

    def restored_stream(self, kind: str) -> Stream | None:
        """A stream of the kind a saved state names, before it takes its state back."""
        kinds: dict[str, type[Stream]] = {
            "ThesisStream": ThesisStream,
            "StandardStream": StandardStream,
            "ReplayStream": ReplayStream,
        }
        if kind not in kinds:
            return None
        stream = kinds[kind].__new__(kinds[kind])
        Stream.__init__(stream, self.np_random)
        return stream

    def render(self) -> str | None:
        """The last step as text (``render_mode="ansi"``)."""
        if self.render_mode != "ansi":
            return None
        if self._last is None:
            return "1-2-AX: no step yet"
        last = self._last
        return (
            f"stimulus {STIMULI[last['stimulus']]} -> {ACTIONS[last['action']]} "
            f"(correct {ACTIONS[last['correct_action']]}), reward {last['reward']:+g}"
        )


def register() -> None:
    """Register ``triune/OneTwoAX-v0`` with Gymnasium (done when :mod:`triune.envs` is imported)."""
    if ENV_ID not in gym.envs.registry:
        gym.register(id=ENV_ID, entry_point="triune.envs.onetwoax:OneTwoAXEnv")


def _stimulus(data: Any, field: str) -> Stimulus:
    ok = (
        isinstance(data, dict)
        and set(data) == {"code", "correct", "outer_loop"}
        and all(type(v) is int for v in data.values())
        and 0 <= data["code"] < len(STIMULI)
        and 0 <= data["correct"] < len(ACTIONS)
        and data["outer_loop"] >= 0
    )
    if not ok:
        raise ValidationError(
            f"1-2-AX: field {field!r} must be a stimulus {{code, correct, outer_loop}}, got "
            f"{data!r:.60}"
        )
    return Stimulus(**data)
