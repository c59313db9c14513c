"""A behavior network inside a mind: each behavior a codelet (thesis sections 3.3.1 and 4.5).

The binding creates, with a common prefix (``bn`` by default), the memory
objects

- ``bn.state``: the world state S(t), a set of propositions (written by you); for an
  extended network a mapping proposition → truth value;
- ``bn.goals``: the :class:`~triune.bn.Goals` (yours to change; achieved
  once-only goals are dropped from it);
- ``bn.activation``: every behavior's activation at the end of the last step;
- ``bn.selected``: the behavior selected at the last step, or ``None``; for an extended
  network the tuple of every behavior that ran (empty when none did);
- ``bn.theta``: θ_now after the last step;
- ``bn.advice``: a learner's advice, proposition → weight (``{}`` by default): goal energy
  for the behaviors that add the advised propositions (written by you, or by a learner's
  codelet; :meth:`NetworkBinding.advise`);

a memory container ``bn.proposals``, into which each behavior codelet writes
its new activation before normalization, and the codelets

- one :class:`BehaviorCodelet` per behavior, in declaration order: reads the
  state, the goals and the previous activations and computes its own terms of
  Expressions 4.3-4.8;
- a :class:`SelectionCodelet`: clamps and scales the proposals (4.9), selects
  (4.10), drops achieved once-only goals and writes the activations, the
  selection and θ_now.

In stepped mode one cycle of the mind is one step of the network, and the
activations and selections are exactly those of :class:`BehaviorNetwork` for
the same inputs (to the last bit: each behavior adds the same links in the
same order as the engine), in the spBN and in an extended network alike.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from triune.bn._advice import checked_advice
from triune.bn._dynamics import Selection
from triune.bn._extended import resource_uses
from triune.bn._links import Floats
from triune.bn._network import BehaviorNetwork
from triune.bn._scenario import Scenario
from triune.bn._timeline_input import TimelineInput
from triune.bn._world import ActionCodelet, World
from triune.core import Codelet, Group, MemoryContainer, MemoryObject, Mind


class BehaviorCodelet(Codelet):
    """One behavior: computes its activation for this step from the previous ones."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self, binding: NetworkBinding, index: int) -> None:
        prefix = binding.prefix
        super().__init__(
            f"{prefix}:{binding.links.names[index]}",
            inputs=[
                f"{prefix}.state",
                f"{prefix}.goals",
                f"{prefix}.activation",
                f"{prefix}.advice",
                *([f"{prefix}.selected"] if binding.mode.carries else []),
            ],
            outputs=[f"{prefix}.proposals"],
        )
        self.behavior = binding.links.names[index]
        self._binding = binding
        self._index = index

    def proc(self) -> None:
        """Write the mode's proposal (the thesis': α_y + state + goals − protect + … − take)."""
        b = self._binding
        alpha = b.previous()
        y = self._index
        inputs = b.inputs()
        terms = b.mode.behavior_terms(b.links, y, alpha, inputs, b.carried())
        raw = b.mode.proposal(float(alpha[y]), terms, inputs)
        self.write(f"{b.prefix}.proposals", raw, evaluation=raw)


class SelectionCodelet(Codelet):
    """Normalizes the proposals, selects at most one behavior, and publishes the step."""

    default_group = Group.CENTRAL_EXECUTIVE

    def __init__(self, binding: NetworkBinding) -> None:
        prefix = binding.prefix
        super().__init__(
            f"{prefix}:selection",
            inputs=[f"{prefix}.proposals", f"{prefix}.state", f"{prefix}.goals"],
            outputs=[f"{prefix}.activation", f"{prefix}.selected", f"{prefix}.theta"],
        )
        self._binding = binding

    def proc(self) -> None:
        """Expressions 4.9 and 4.10, then the bookkeeping of the step."""
        b = self._binding
        proposals = b.proposals
        raw = np.asarray(
            [proposals.member(f"{b.prefix}:{name}").info for name in b.links.names],
            dtype=np.float64,
        )
        carry = b.carried()
        scaled = b.mode.settle(raw, b.previous(), carry, b.parameters.pi)
        theta_now = float(self.read(f"{b.prefix}.theta"))
        selection = b.select(scaled, theta_now, carry, raw)
        b.mode.drop_achieved(b.goals.info, b.truth())
        names = b.links.names
        self.write(
            f"{b.prefix}.activation",
            dict(zip(names, selection.activation.tolist(), strict=True)),
        )
        winner = None if selection.selected is None else names[selection.selected]
        written = b.mode.selected_value(names, selection)
        self.write(f"{b.prefix}.selected", written, evaluation=selection.selected_activation or 0.0)
        self.write(f"{b.prefix}.theta", selection.theta_after)
        b.history.append((winner, selection.selected_activation))


NOTHING = Selection(np.zeros(0), None, None, 0.0, 0.0)
"""No behavior selected: what a fresh selection memory holds."""
HISTORY_KEEP = 100_000
"""How many recent selections a :class:`NetworkBinding` keeps by default."""


class NetworkBinding:
    """Puts ``network`` into ``mind``: memory objects and codelets (see the module's documentation).

    The binding takes the network's behaviors, parameters, state, goals and
    activations as they are; later changes to ``network`` do not reach it. Given a
    :class:`~triune.bn.Scenario` (a network file), it also inserts the file's timeline as a
    body-interface codelet (:class:`~triune.bn.TimelineInput`, :attr:`timeline`) that runs
    first in each cycle, so that the file runs in the mind as ``triune bn run`` runs it.

    Args:
        mind: The mind to insert into (stepped or real time).
        network: The behavior network, or a scenario (a network with its timeline).
        world: A world to act on (:class:`~triune.bn.World`): an
            :class:`~triune.bn.ActionCodelet` (:attr:`action`) then runs after the selection
            in each cycle, hands the selected behavior to the world and writes what is true
            in it into the state memory, which starts as the world is.
        prefix: Prefix of the memory and codelet names.
        group: The group of the codelets and memories.
    """

    def __init__(
        self,
        mind: Mind,
        network: BehaviorNetwork | Scenario,
        *,
        prefix: str = "bn",
        group: str = Group.CENTRAL_EXECUTIVE,
        keep: int = HISTORY_KEEP,
        world: World | None = None,
    ) -> None:
        scenario = network if isinstance(network, Scenario) else None
        if scenario is not None:
            network = scenario.network
        assert isinstance(network, BehaviorNetwork)
        self.prefix = prefix
        self.links = network.links
        self.parameters = network.parameters
        self.mode = network.mode
        """How the network steps: the engine's mode object."""
        self.resources = dict(network.resources)
        self._uses = resource_uses([dict(b.uses) for b in network.behaviors], self.resources)
        self.history: deque[tuple[str | None, float | None]] = deque(maxlen=keep)
        """(selected behavior, its activation) of the most recent ``keep`` steps, in order."""
        initial = self.mode.state_value(network.truth)
        self.state: MemoryObject = mind.create_memory_object(
            f"{prefix}.state", initial, group=group
        )
        self.goals: MemoryObject = mind.create_memory_object(
            f"{prefix}.goals", network.goals.copy(), group=group
        )
        self.activation: MemoryObject = mind.create_memory_object(
            f"{prefix}.activation", network.activations, group=group
        )
        self.selected: MemoryObject = mind.create_memory_object(
            f"{prefix}.selected", self.mode.selected_value(self.links.names, NOTHING), group=group
        )
        self.theta: MemoryObject = mind.create_memory_object(
            f"{prefix}.theta", network.theta_now, group=group
        )
        self.advice: MemoryObject = mind.create_memory_object(
            f"{prefix}.advice", network.advice, group=group
        )
        self.proposals: MemoryContainer = mind.create_memory_container(
            f"{prefix}.proposals", "max", group=group
        )
        self._inputs: tuple[tuple[int, ...], Any] | None = None
        self._truth: tuple[int, dict[str, float]] | None = None
        self._previous: tuple[int, np.ndarray[Any, np.dtype[np.float64]]] | None = None
        self.codelets: list[Codelet] = [
            mind.insert_codelet(BehaviorCodelet(self, i), group=group) for i in range(self.links.n)
        ]
        self.codelets.append(mind.insert_codelet(SelectionCodelet(self), group=group))
        self.timeline: TimelineInput | None = None
        """The file's timeline, first in each cycle (given a scenario; else ``None``)."""
        if scenario is not None:
            self.timeline = TimelineInput(scenario.timeline, prefix, mode=self.mode)
            mind.insert_codelet(self.timeline, before=self.codelets[0])
        self.action: ActionCodelet | None = None
        """The codelet that hands each selection to ``world`` (given one; else ``None``)."""
        if world is not None:
            self.action = ActionCodelet(world, prefix, mode=self.mode)
            self.set_state(world.propositions())  # the first cycle sees the world
            mind.insert_codelet(self.action)

    def set_state(self, propositions: Iterable[str] | Mapping[str, float]) -> None:
        """Write the world state: the true propositions, or (extended) their truth values."""
        self.state.set(self.mode.state_value(propositions))

    def advise(self, weights: Mapping[str, float]) -> None:
        """Write a learner's advice (proposition → weight; ``{}`` withdraws it)."""
        self.advice.set(checked_advice(weights, "network binding"))

    def truth(self) -> dict[str, float]:
        """The truth values the state memory holds, kept while it holds them."""
        version = self.state.version
        if self._truth is None or self._truth[0] != version:
            self._truth = (version, self.mode.truth_of(self.state.info))
        return self._truth[1]

    def inputs(self) -> Any:
        """What this cycle's step reads (the mode's inputs), computed once for every codelet.

        The parts that depend on the state alone are kept while the state holds.
        """
        key = (self.state.version, self.activation.version, self.advice.version)
        if self._inputs is not None and self._inputs[0] == key:
            return self._inputs[1]
        same_state = self._inputs is not None and self._inputs[0][0] == key[0]
        kept = self._inputs[1] if same_state and self._inputs is not None else None
        inputs = self.mode.inputs(self.links, self.truth(), self.goals.info, self.advice.info, kept)
        self._inputs = (key, inputs)
        return inputs

    def select(
        self, scaled: Floats, theta_now: float, carry: Any = None, raw: Floats | None = None
    ) -> Selection:
        """The selection of a step from the scaled activations (and the proposals, ``raw``)."""
        amounts = list(self.resources.values())
        return self.mode.select(
            scaled,
            self.inputs(),
            theta_now,
            self.parameters.theta,
            self._uses,
            amounts,
            carry,
            raw,
        )

    def carried(self) -> Any:
        """What the last step carried over (kept in the selection memory), for the mode."""
        return self.mode.carried(self.selected.info)

    def previous(self) -> np.ndarray[Any, np.dtype[np.float64]]:
        """The activations at the end of the last step, in declaration order."""
        version = self.activation.version
        if self._previous is None or self._previous[0] != version:
            values = self.activation.info
            vector = np.asarray([values[name] for name in self.links.names], dtype=np.float64)
            self._previous = (version, vector)
        return self._previous[1]
