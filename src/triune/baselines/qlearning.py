"""Tabular Q-learning on the current stimulus: a learner with no memory at all.

It cannot solve 1-2-AX — whether X calls for R depends on what came before —
which is the point of running it: the task needs working memory.
"""

from __future__ import annotations

import numpy as np

from triune.errors import ValidationError


class TabularQ:
    """Q[s, a] for the current stimulus s, ε-greedy, one-step updates (γ = 0 by default).

    Args:
        n_stimuli: Observation codes.
        n_actions: Action codes.
        seed: Seeds exploration and tie-breaking.
        alpha: Learning rate.
        epsilon: Exploration rate.
        gamma: Discount of the next stimulus' value.
    """

    def __init__(
        self,
        n_stimuli: int,
        n_actions: int,
        seed: int,
        alpha: float = 0.1,
        epsilon: float = 0.1,
        gamma: float = 0.0,
    ) -> None:
        for name, value in (("alpha", alpha), ("epsilon", epsilon), ("gamma", gamma)):
            if not 0.0 <= value <= 1.0:
                raise ValidationError(f"Q-learning: {name} must be in [0, 1], got {value}")
        self.q = np.zeros((n_stimuli, n_actions))
        self.rng = np.random.default_rng(seed)
        self.alpha, self.epsilon, self.gamma = alpha, epsilon, gamma

    def greedy(self, stimulus: int) -> int:
        """The best action for ``stimulus`` (ties: the lowest code)."""
        return int(self.q[stimulus].argmax())

    def act(self, stimulus: int) -> int:
        """An ε-greedy action."""
        if self.rng.random() < self.epsilon:
            return int(self.rng.integers(0, self.q.shape[1]))
        return self.greedy(stimulus)

    def learn(self, stimulus: int, action: int, reward: float, following: int) -> None:
        """Q[s, a] += α (r + γ max Q[s'] − Q[s, a])."""
        target = reward + self.gamma * self.q[following].max()
        self.q[stimulus, action] += self.alpha * (target - self.q[stimulus, action])
