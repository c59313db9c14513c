"""Learners on the standard 1-2-AX task, in one harness: outer loops to criterion."""

from __future__ import annotations

import importlib.util
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

from triune.baselines._criterion import Criterion, StreakCriterion
from triune.core import Event
from triune.envs import ONE, TWO
from triune.envs.onetwoax import OneTwoAXEnv
from triune.errors import ValidationError

if TYPE_CHECKING:
    from triune.glas import WalkProfile

LOOPS_PER_EPOCH = 25
STREAK = 1000
"""Consecutive correct answers of the strong criterion."""

CriterionKind = Literal["standard", "strong"]
"""``standard``: no error in two consecutive epochs; ``strong``: :data:`STREAK` in a row."""


def new_criterion(kind: CriterionKind) -> Criterion:
    """A fresh criterion of ``kind``."""
    if kind == "standard":
        return Criterion(LOOPS_PER_EPOCH)
    if kind == "strong":
        return StreakCriterion(LOOPS_PER_EPOCH, streak=STREAK)
    raise ValidationError(f"criterion must be 'standard' or 'strong', got {kind!r}")


@dataclass(frozen=True)
class RunResult:
    """One learner, one seed, run until the criterion or the budget.

    Attributes:
        learner: Its name.
        seed: The seed of the environment and the learner.
        reached: Whether the criterion was met within the budget.
        loops_to_criterion: Outer loops presented when it was met (``None`` if not).
        loops_run: Outer loops presented in all.
        curve: Share of greedy errors in each complete epoch.
        seconds: Wall time.
        nodes: The nodes of GLAS' tree at the end (``None`` for the other learners).
    """

    learner: str
    seed: int
    reached: bool
    loops_to_criterion: int | None
    loops_run: int
    curve: list[float] = field(default_factory=list)
    seconds: float = 0.0
    nodes: int | None = None

    def to_json(self) -> dict[str, Any]:
        """As JSON data."""
        return dict(vars(self))


def standard_env() -> OneTwoAXEnv:
    """The standard generator with episodes that do not end (epochs are counted in ``info``)."""
    return OneTwoAXEnv("standard", outer_loops=LOOPS_PER_EPOCH, epochs=10**9)


Environment = Callable[[], OneTwoAXEnv]
"""Makes the task's environment (picklable: a function or a partial of a class)."""


def run_glas(
    seed: int,
    budget: int,
    criterion_kind: CriterionKind = "standard",
    env: Environment = standard_env,
    profile: WalkProfile | None = None,
) -> RunResult:
    """The on-line GLAS agent until the criterion or ``budget`` outer loops.

    ``env`` makes the task (the standard 1-2-AX task by default); the agent has the default
    settings but for ``profile``, the walk it learns and acts with (the published one by
    default).
    """
    from triune.glas import PUBLISHED, AgentConfig, EnvironmentStepped, OnlineAgent

    criterion = new_criterion(criterion_kind)
    start = time.perf_counter()
    agent = OnlineAgent(env(), AgentConfig(seed=seed, profile=profile or PUBLISHED))
    loop = 0

    def stepped(event: Event) -> None:
        nonlocal loop
        assert isinstance(event, EnvironmentStepped)
        loop = int(event.info["outer_loop"])
        criterion.record(loop, event.greedy == event.info["correct_action"])

    agent.mind.events.subscribe(stepped, kinds=[EnvironmentStepped])
    while not criterion.reached and loop < budget:
        agent.step()
    tree = agent.tree
    return _result("GLAS", seed, criterion, loop, start, None if tree is None else tree.n)


Choose = Callable[[int], tuple[int, int]]
"""A learner's answer to a stimulus: the action it takes and the one it thinks best."""
Learn = Callable[[int, int, float, int, dict[str, Any]], None]
"""What a learner takes from a step: stimulus, action, reward, next stimulus, ``info``."""


def _run_tabular(
    name: str,
    seed: int,
    budget: int,
    make: Callable[[OneTwoAXEnv], tuple[Choose, Learn]],
    criterion_kind: CriterionKind,
    environment: Environment,
) -> RunResult:
    """Run a learner that answers one stimulus at a time until the criterion or the budget."""
    criterion = new_criterion(criterion_kind)
    start = time.perf_counter()
    env = environment()
    choose, learn = make(env)
    observation, _ = env.reset(seed=seed)
    loop = 0
    while not criterion.reached and loop < budget:
        s = int(observation)
        action, greedy = choose(s)
        observation, reward, _, _, info = env.step(action)
        learn(s, action, float(reward), int(observation), info)
        loop = int(info["outer_loop"])
        criterion.record(loop, greedy == info["correct_action"])
    return _result(name, seed, criterion, loop, start)


def run_qlearning(
    seed: int,
    budget: int,
    criterion_kind: CriterionKind = "standard",
    env: Environment = standard_env,
) -> RunResult:
    """Tabular Q-learning on the current stimulus (ε = 0.1, α = 0.1)."""
    from triune.baselines.qlearning import TabularQ

    def make(env: OneTwoAXEnv) -> tuple[Choose, Learn]:
        learner = TabularQ(env.n_stimuli, 3, seed)

        def choose(s: int) -> tuple[int, int]:
            greedy = learner.greedy(s)  # before act(), which may draw
            return learner.act(s), greedy

        def learn(s: int, action: int, reward: float, following: int, _: dict[str, Any]) -> None:
            learner.learn(s, action, reward, following)

        return choose, learn

    return _run_tabular("Q-learning", seed, budget, make, criterion_kind, env)


def run_lstm(
    seed: int,
    budget: int,
    criterion_kind: CriterionKind = "standard",
    env: Environment = standard_env,
) -> RunResult:
    """The supervised LSTM (needs torch): memory reset at each digit, one step per outer loop.

    In a task without digits (AX-CPT) an outer loop, a trial, begins with its cue. The LSTM
    learns from the correct actions, never from rewards, and a task's stimuli do not depend on
    the answers given; so each outer loop is answered in the one pass over it that its training
    step makes when it ends (the weights are those of the whole loop), and each answer is then
    judged in the order its stimulus was presented, as for the other learners.
    """
    from triune.baselines.lstm import SupervisedLSTM

    criterion = new_criterion(criterion_kind)
    start = time.perf_counter()
    environment = env()
    learner = SupervisedLSTM(environment.n_stimuli, 3, seed)
    task = getattr(environment, "task", None)
    starts = (ONE, TWO) if task is None else (task.digits or task.cues)
    observation, _ = environment.reset(seed=seed)
    loops: list[int] = []  # the outer loop of each stimulus of the loop in progress
    corrects: list[int] = []
    loop = 0
    while True:
        s = int(observation)
        if s in starts and loops:  # a loop begins: judge the last one, then learn from it
            loop = _judge(criterion, loops, corrects, learner.end_loop(), budget)
            if criterion.reached or loop >= budget:
                break
            learner.begin_loop()
            loops, corrects = [], []
        # its answers are known when the loop ends, and it learns from the correct ones
        observation, _, _, _, info = environment.step(0)
        correct = int(info["correct_action"])
        learner.observe(s, correct)
        loops.append(int(info["outer_loop"]))
        corrects.append(correct)
        if loops[-1] >= budget:  # the budget ends in this loop: judge what it presented
            loop = _judge(criterion, loops, corrects, learner.end_loop(), budget)
            break
    return _result("LSTM (supervised)", seed, criterion, loop, start)


def _judge(
    criterion: Criterion, loops: list[int], corrects: list[int], answers: list[int], budget: int
) -> int:
    """Record a loop's answers in order until the criterion or the budget; the last one's loop."""
    loop = 0
    for loop, correct, answer in zip(loops, corrects, answers, strict=True):
        criterion.record(loop, answer == correct)
        if criterion.reached or loop >= budget:
            break
    return loop


def _result(
    name: str,
    seed: int,
    criterion: Criterion,
    loop: int,
    start: float,
    nodes: int | None = None,
) -> RunResult:
    return RunResult(
        learner=name,
        seed=seed,
        reached=criterion.reached,
        loops_to_criterion=criterion.reached_at,
        loops_run=loop + 1,
        curve=criterion.curve(),
        seconds=time.perf_counter() - start,
        nodes=nodes,
    )


def learners(with_torch: bool | None = None) -> dict[str, Callable[[int, int], RunResult]]:
    """The learners of the comparison; the LSTM only when torch is installed (or asked for)."""
    out: dict[str, Callable[[int, int], RunResult]] = {
        "GLAS": run_glas,
        "Q-learning": run_qlearning,
    }
    if with_torch is None:  # found, not imported: the runs import it where they are made
        with_torch = importlib.util.find_spec("torch") is not None
    if with_torch:
        out["LSTM (supervised)"] = run_lstm
    return out
