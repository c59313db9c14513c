"""Closing the loop in a mind: a world the selected behaviors act on, and the codelet that acts.

A world is any object with two methods (:class:`World`): ``propositions()``, what is true in
it now, and ``act(behavior)``, carrying out a behavior the network selected. :class:`GymWorld`
makes one of a Gymnasium environment whose actions are the behaviors. :class:`ActionCodelet`,
in the body interface, runs last in each cycle: it hands the selected behavior to the world,
then writes what is true in the world into the network's state memory, which the behaviors
read in the next cycle.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any, Protocol, runtime_checkable

from triune.bn._modes import NetworkMode, network_mode
from triune.core import Codelet, Group
from triune.errors import ValidationError


@runtime_checkable
class World(Protocol):
    """What a behavior network in a mind acts on."""

    def propositions(self) -> Iterable[str] | Mapping[str, float]:
        """The propositions true in the world now (for an extended network: or their truth)."""
        ...

    def act(self, behavior: str) -> None:
        """Carry out ``behavior``, which the network just selected."""
        ...


class GymWorld:
    """A Gymnasium environment as a :class:`World`: its actions are the network's behaviors.

    Each selected behavior becomes one ``env.step(action)``; ``observe`` turns an observation
    into the propositions true in it. When an episode ends (``terminated`` or ``truncated``)
    the environment is reset at once (seeded from ``seed``, the next seed each episode), and
    the propositions are those of the new episode's first observation: the network goes on in
    a fresh episode. :attr:`episodes`, :attr:`rewards` and :attr:`last_info` say how it went.

    Args:
        env: The environment (a ``gymnasium.Env``).
        observe: From an observation to the propositions true in it.
        actions: Each behavior's action; default, a ``Discrete`` space's actions by the
            behaviors' names in ``behaviors`` order (``behaviors`` then required).
        behaviors: The network's behaviors, in order, for the default ``actions``.
        seed: Seeds the first reset; each later episode resets with the next seed.

    Raises:
        ValidationError: no ``actions`` and no ``behaviors``, or more behaviors than the
            space's actions.
    """

    def __init__(
        self,
        env: Any,
        observe: Callable[[Any], Iterable[str]],
        actions: Mapping[str, Any] | None = None,
        *,
        behaviors: Iterable[str] = (),
        seed: int = 0,
    ) -> None:
        self.env = env
        self.observe = observe
        if actions is None:
            names = list(behaviors)
            size = getattr(env.action_space, "n", None)
            if not names:
                raise ValidationError(
                    "GymWorld: give actions (behavior → action), or behaviors for a Discrete space"
                )
            if size is None or len(names) > int(size):
                raise ValidationError(
                    f"GymWorld: {len(names)} behaviors, but the action space {env.action_space} "
                    "does not have that many discrete actions; give actions"
                )
            actions = {name: i for i, name in enumerate(names)}
        self.actions = dict(actions)
        self._seed = seed
        self.episodes = 0
        """How many episodes have ended."""
        self.rewards: list[float] = []
        """The reward of each step, in order."""
        self.last_info: dict[str, Any] = {}
        """The ``info`` of the last step or reset."""
        self._observation, self.last_info = env.reset(seed=seed)

    def propositions(self) -> frozenset[str]:
        """The propositions true in the last observation."""
        return frozenset(self.observe(self._observation))

    def act(self, behavior: str) -> None:
        """Step the environment with ``behavior``'s action (resetting it when an episode ends).

        Raises:
            ValidationError: ``behavior`` has no action.
        """
        if behavior not in self.actions:
            known = ", ".join(self.actions)
            raise ValidationError(
                f"GymWorld: behavior {behavior!r} has no action; actions: {known}"
            )
        observation, reward, terminated, truncated, info = self.env.step(self.actions[behavior])
        self.rewards.append(float(reward))
        self.last_info = dict(info)
        if terminated or truncated:
            self.episodes += 1
            observation, info = self.env.reset(seed=self._seed + self.episodes)
            self.last_info = dict(info)
        self._observation = observation


class ActionCodelet(Codelet):
    """Body interface: hands the selected behavior to a world, then writes the world's state.

    It reads ``<prefix>.selected`` and writes ``<prefix>.state``. Insert it after the
    network's selection (``NetworkBinding(..., world=...)`` does), so that each cycle acts
    on that cycle's selection and the next cycle's behaviors see the world that came of it.

    For an extended network ``<prefix>.selected`` holds every behavior that ran, and each is
    handed to the world in the order taken; the world's propositions may then be truth values.

    Args:
        world: The world.
        prefix: The network's memories' prefix.
        mode: The network's mode (how its selection memory says what ran).
    """

    default_group = Group.BODY_INTERFACE

    def __init__(
        self, world: World, prefix: str = "bn", *, mode: NetworkMode | None = None
    ) -> None:
        if not isinstance(world, World):
            raise ValidationError(
                f"action codelet: a world needs propositions() and act(behavior), got "
                f"{type(world).__name__}"
            )
        super().__init__("act", inputs=[f"{prefix}.selected"], outputs=[f"{prefix}.state"])
        self.world = world
        self.prefix = prefix
        self.mode = mode or network_mode("spbn")
        self.acted = 0
        """How many selected behaviors it has handed to the world."""

    def proc(self) -> None:
        """Act on the cycle's selection (if any), then write what is true in the world."""
        selected = self.read(f"{self.prefix}.selected")
        for behavior in self.mode.ran(selected):
            self.world.act(behavior)
            self.acted += 1
        self.write(f"{self.prefix}.state", self.mode.state_value(self.world.propositions()))

    def state(self) -> dict[str, Any]:
        """What it keeps of its own: how often it acted."""
        return {"acted": self.acted}

    def restore(self, state: dict[str, Any]) -> None:
        """Take back a state of :meth:`state`."""
        self.acted = int(state["acted"])
