"""An LSTM in PyTorch, supervised on the correct action, as the archibrain re-implementation does.

Each outer loop is one sequence: the memory is reset when a new one begins (as
archibrain does: it gives the network the loop boundaries for free) and, when
it ends, one Adam step is taken on the cross-entropy between the network's
outputs and the correct actions. Needs the ``baselines`` extra (torch).
"""

from __future__ import annotations

from typing import cast

import torch
from torch import nn

Network = tuple[nn.LSTM, nn.Linear, torch.Tensor, torch.optim.Adam]
"""An LSTM, its linear head, the one-hot rows of the stimuli, and Adam on both."""

State = tuple[torch.Tensor, torch.Tensor]
"""An LSTM's hidden and cell states."""


def lstm_step(
    lstm: nn.LSTM, one_hot: torch.Tensor, state: State | None
) -> tuple[torch.Tensor, State]:
    """One step of ``lstm``: what its ``forward`` computes, through the same operator.

    ``forward`` checks its arguments and its weights' layout at every call, which costs more
    than the step itself for one stimulus; this calls the operator it ends in, with the
    same weights, flags and zero initial state, so that the numbers are the same to the bit.
    """
    if state is None:
        zeros = torch.zeros(1, 1, lstm.hidden_size, dtype=one_hot.dtype)
        state = (zeros, zeros)
    out, hidden, cell = torch.lstm(
        one_hot,
        state,
        cast("list[torch.Tensor]", lstm._flat_weights),
        True,
        1,
        0.0,
        lstm.training,
        False,
        False,
    )
    return out, (hidden, cell)


def seeded_network(
    n_stimuli: int, n_actions: int, hidden: int, learning_rate: float, generator: torch.Generator
) -> Network:
    """An LSTM and its head, every weight drawn uniformly in ±0.2 from ``generator``, on one thread.

    Row ``s`` of the one-hot table is stimulus ``s``, shaped as a sequence of one step.
    """
    torch.set_num_threads(1)
    lstm = nn.LSTM(n_stimuli, hidden)
    head = nn.Linear(hidden, n_actions)
    with torch.no_grad():
        for parameter in (*lstm.parameters(), *head.parameters()):
            parameter.copy_(torch.empty_like(parameter).uniform_(-0.2, 0.2, generator=generator))
    optimizer = torch.optim.Adam(
        [*lstm.parameters(), *head.parameters()], lr=learning_rate, foreach=True
    )
    return lstm, head, torch.eye(n_stimuli).unsqueeze(1), optimizer


class SupervisedLSTM:
    """One-hot stimuli in, action scores out; trained once per outer loop.

    Args:
        n_stimuli: Observation codes.
        n_actions: Action codes.
        seed: Seeds the weights.
        hidden: LSTM units.
        learning_rate: Adam's step size.
    """

    def __init__(
        self,
        n_stimuli: int,
        n_actions: int,
        seed: int,
        hidden: int = 32,
        learning_rate: float = 0.01,
    ) -> None:
        self.n_stimuli = n_stimuli
        self.lstm, self.head, self._codes, self.optimizer = seeded_network(
            n_stimuli, n_actions, hidden, learning_rate, torch.Generator().manual_seed(seed)
        )
        self.state: State | None = None
        self.inputs: list[int] = []
        self.targets: list[int] = []

    def _one_hot(self, stimuli: list[int]) -> torch.Tensor:
        return self._codes[stimuli]

    def begin_loop(self) -> None:
        """A new outer loop: reset the memory."""
        self.state = None
        self.inputs, self.targets = [], []

    def act(self, stimulus: int) -> int:
        """The greedy action for ``stimulus``, carrying the memory forward."""
        with torch.inference_mode():
            out, self.state = lstm_step(self.lstm, self._codes[stimulus : stimulus + 1], self.state)
            head = self.head
            return int(nn.functional.linear(out[-1, 0], head.weight, head.bias).argmax())

    def observe(self, stimulus: int, correct: int) -> None:
        """Remember the stimulus and its correct action for the end of the loop."""
        self.inputs.append(stimulus)
        self.targets.append(correct)

    def end_loop(self) -> list[int]:
        """One supervised step on the loop just seen; returns the greedy answers to its stimuli.

        The weights stay the same through a loop, so these are the answers :meth:`act` gives
        stimulus by stimulus, read from the one pass the step makes over the whole loop (its
        scores may differ from :meth:`act`'s in the last bits; the answers are the argmax).
        """
        if not self.inputs:
            return []
        out, _ = self.lstm(self._one_hot(self.inputs))
        scores = self.head(out[:, 0])
        answers = cast("list[int]", scores.argmax(dim=1).tolist())
        loss = nn.functional.cross_entropy(scores, torch.tensor(self.targets))
        self.optimizer.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        self.optimizer.step()
        return answers
