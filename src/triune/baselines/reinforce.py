"""An LSTM policy in PyTorch trained from reward alone (REINFORCE), for tasks without labels.

Each episode is one sequence: the memory starts empty, each observation's code goes in
one-hot, and the policy samples an action from the softmax of its scores (seeded). When the
episode ends, one Adam step follows the policy gradient of the discounted returns, each
standardized over the episode (less their mean, over their spread: the baseline), with an
entropy bonus that keeps it exploring. Needs the ``baselines`` extra (torch).
"""

from __future__ import annotations

import torch

from triune.baselines.lstm import State, lstm_step, seeded_network


class ReinforceLSTM:
    """One-hot stimuli in, a distribution over actions out; trained once per episode.

    Args:
        n_stimuli: Observation codes.
        n_actions: Action codes.
        seed: Seeds the weights and the sampling.
        hidden: LSTM units.
        learning_rate: Adam's step size.
        discount: γ of the returns.
        entropy: Weight of the entropy bonus.
    """

    def __init__(
        self,
        n_stimuli: int,
        n_actions: int,
        seed: int,
        hidden: int = 32,
        learning_rate: float = 0.01,
        discount: float = 0.9,
        entropy: float = 0.01,
    ) -> None:
        self.generator = torch.Generator().manual_seed(seed)  # the weights, then each draw
        self.n_stimuli = n_stimuli
        self.lstm, self.head, self._codes, self.optimizer = seeded_network(
            n_stimuli, n_actions, hidden, learning_rate, self.generator
        )
        self.discount = discount
        self.entropy = entropy
        self.state: State | None = None
        self.log_probabilities: list[torch.Tensor] = []
        self.entropies: list[torch.Tensor] = []
        self.rewards: list[float] = []

    def begin_episode(self) -> None:
        """A new episode: the memory starts empty."""
        self.state = None
        self.log_probabilities, self.entropies, self.rewards = [], [], []

    def act(self, stimulus: int) -> tuple[int, int]:
        """The action sampled for ``stimulus``, and the most probable one."""
        out, self.state = lstm_step(self.lstm, self._codes[stimulus : stimulus + 1], self.state)
        log_probabilities = torch.log_softmax(self.head(out[-1, 0]), dim=-1)
        probabilities = log_probabilities.exp()
        action = int(torch.multinomial(probabilities.detach(), 1, generator=self.generator))
        self.log_probabilities.append(log_probabilities[action])
        self.entropies.append(-(probabilities * log_probabilities).sum())
        return action, int(probabilities.argmax())

    def observe(self, reward: float) -> None:
        """The reward of the last action."""
        self.rewards.append(reward)

    def end_episode(self) -> None:
        """One policy-gradient step on the episode just played."""
        if not self.rewards:
            return
        returns, running = [], 0.0
        for reward in reversed(self.rewards):
            running = reward + self.discount * running
            returns.append(running)
        returns.reverse()
        values = torch.tensor(returns)
        spread = float(values.std()) if len(returns) > 1 else 0.0
        advantage = (values - values.mean()) / (spread + 1e-8)
        loss = -(advantage * torch.stack(self.log_probabilities)).sum()
        loss = loss - self.entropy * torch.stack(self.entropies).sum()
        self.optimizer.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        self.optimizer.step()
