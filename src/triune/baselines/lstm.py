"""An LSTM in PyTorch, supervised on the correct action, as the archibrain re-implementation does.

Each outer loop is one sequence: the memory is reset when a new one begins (as
archibrain does: it gives the network the loop boundaries for free) and, when
it ends, one Adam step is taken on the cross-entropy between the network's
outputs and the correct actions. Needs the ``baselines`` extra (torch).
"""

from __future__ import annotations

import torch
from torch import nn

Network = tuple[nn.LSTM, nn.Linear, torch.Tensor, torch.optim.Adam]
"""An LSTM, its linear head, the one-hot rows of the stimuli, and Adam on both."""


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
    optimizer = torch.optim.Adam([*lstm.parameters(), *head.parameters()], lr=learning_rate)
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
        self.state: tuple[torch.Tensor, torch.Tensor] | None = None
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
            out, self.state = self.lstm(self._codes[stimulus : stimulus + 1], self.state)
            return int(self.head(out[-1, 0]).argmax())

    def observe(self, stimulus: int, correct: int) -> None:
        """Remember the stimulus and its correct action for the end of the loop."""
        self.inputs.append(stimulus)
        self.targets.append(correct)

    def end_loop(self) -> None:
        """One supervised step on the loop just seen."""
        if not self.inputs:
            return
        out, _ = self.lstm(self._one_hot(self.inputs))
        loss = nn.functional.cross_entropy(self.head(out[:, 0]), torch.tensor(self.targets))
        self.optimizer.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        self.optimizer.step()
