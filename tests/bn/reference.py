"""A straightforward implementation of the network's step, written from docs/bn.md, for checking.

Sets and loops over every pair of behaviors: O(n²) per step. The engine must
agree with it; the benchmark measures how much faster the engine is.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from triune.bn import THETA_DECAY, Behavior, Parameters


@dataclass
class ReferenceStep:
    activation: dict[str, float]
    selected: str | None
    selected_activation: float | None
    theta: float
    raw: dict[str, float]


class ReferenceNetwork:
    def __init__(self, behaviors: Sequence[Behavior], parameters: Parameters) -> None:
        self.behaviors = list(behaviors)
        self.p = parameters
        self.alpha = {b.name: 0.0 for b in self.behaviors}
        self.theta_now = parameters.theta
        self.once_only_left: set[str] | None = None

    def pre(self, b: Behavior) -> set[str]:
        soft = set(b.soft_preconditions) if self.p.mode.soft_preconditions else set()
        return set(b.preconditions) | soft

    def n_pre(self, b: Behavior) -> int:
        return len(b.preconditions) + (
            len(b.soft_preconditions) if self.p.mode.soft_preconditions else 0
        )

    def step(
        self,
        state: set[str],
        permanent: set[str],
        once_only: set[str],
        protected: set[str],
    ) -> ReferenceStep:
        p, bs, alpha = self.p, self.behaviors, self.alpha
        if self.once_only_left is None:
            self.once_only_left = set(once_only)
        self.once_only_left -= state
        goals = permanent | self.once_only_left
        r = protected & state

        m_count: dict[str, int] = {}
        a_count: dict[str, int] = {}
        u_count: dict[str, int] = {}
        for x in bs:
            for j in self.pre(x):
                m_count[j] = m_count.get(j, 0) + 1
            for j in x.add:
                a_count[j] = a_count.get(j, 0) + 1
            for j in x.delete:
                u_count[j] = u_count.get(j, 0) + 1

        def m(j: str) -> int:  # |M(j)|
            return m_count[j]

        def a(j: str) -> int:  # |A(j)|
            return a_count[j]

        def u(j: str) -> int:  # |U(j)|
            return u_count[j]

        def executable(x: Behavior) -> bool:
            return set(x.preconditions) <= state

        def weaker(x: Behavior, y: Behavior) -> bool:  # α_x < α_y beyond rounding
            return alpha[x.name] < alpha[y.name] - 1e-12 * max(1.0, abs(alpha[y.name]))

        def take(x: Behavior, y: Behavior) -> float:
            if weaker(x, y) and state & self.pre(y) & set(x.delete):
                return 0.0
            amount = sum(
                alpha[x.name] * (p.delta / p.gamma) / u(j) / len(y.delete)
                for j in self.pre(x) & set(y.delete) & state
            )
            return min(amount, alpha[y.name])

        raw: dict[str, float] = {}
        for y in bs:
            state_in = sum(p.phi / m(j) / self.n_pre(y) for j in state & self.pre(y))
            goals_in = sum(p.gamma / a(j) / len(y.add) for j in goals & set(y.add))
            protect = sum(p.delta / u(j) / len(y.delete) for j in r & set(y.delete))
            backward = sum(
                alpha[x.name] / a(j) / len(y.add)
                for x in bs
                if x is not y and not executable(x)
                for j in (set(x.preconditions) & set(y.add)) - state
            )
            forward = sum(
                alpha[x.name] * (p.phi / p.gamma) / m(j) / self.n_pre(y)
                for x in bs
                if x is not y and executable(x)
                for j in (set(x.add) & self.pre(y)) - state
            )
            taken = sum(take(z, y) for z in bs if z is not y)
            raw[y.name] = alpha[y.name] + state_in + goals_in - protect + backward + forward - taken
        new = {name: max(value, 0.0) for name, value in raw.items()}
        total = sum(new.values())
        if total > len(bs) * p.pi:
            new = {name: value * len(bs) * p.pi / total for name, value in new.items()}
        eligible = [x for x in bs if executable(x) and new[x.name] >= self.theta_now]
        selected = None
        won = None
        if eligible:
            best = max(new[x.name] for x in eligible)
            winner = next(x for x in eligible if new[x.name] == best)
            selected, won = winner.name, new[winner.name]
            new[winner.name] = 0.0
            self.theta_now = p.theta
        else:
            self.theta_now *= THETA_DECAY
        self.alpha = new
        return ReferenceStep(dict(new), selected, won, self.theta_now, raw)
