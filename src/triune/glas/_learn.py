"""Learning solution trees from events: one N, or a sweep over N keeping the best (Figure 5.8)."""

from __future__ import annotations

import builtins
import dataclasses
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from triune._checks import is_whole
from triune._limits import clip
from triune._parallel import Mapper
from triune._seeding import derive_rng
from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._methods import method
from triune.glas._optimizers import MAX_NEIGHBORHOOD, Problem, neighborhood_size
from triune.glas._profile import PUBLISHED, WalkProfile
from triune.glas._tree import SolutionTree

MAX_NODES = 64
"""The largest tree, in nodes, the learners search."""


@dataclass(frozen=True)
class NodeResult:
    """The best tree found for one N.

    Attributes:
        nodes: N.
        fitness: The tree's fitness.
        tree: The tree.
        evaluations: Trees evaluated to find it.
        seconds: Wall time of the search.
    """

    nodes: int
    fitness: float
    tree: SolutionTree
    evaluations: int
    seconds: float

    def to_json(self) -> dict[str, Any]:
        """As printed by ``triune glas learn --json``."""
        return {"nodes": self.nodes, "fitness": self.fitness, "tree": self.tree.to_json()}


@dataclass(frozen=True)
class LearnResult:
    """The results for every N searched, and the best of them.

    The best is the highest fitness; between equal fitnesses, the smaller N.
    """

    results: tuple[NodeResult, ...]
    method: str
    profile: WalkProfile
    seed: int

    @property
    def best(self) -> NodeResult:
        """The result with the highest fitness (the smaller N on ties)."""
        return max(self.results, key=lambda r: (r.fitness, -r.nodes))

    def to_json(self) -> dict[str, Any]:
        """As printed by ``triune glas learn --json``."""
        return {
            "results": [r.to_json() for r in self.results],
            "best": self.best.to_json(),
        }


@dataclass(frozen=True)
class Job:
    """One N to search (picklable, for process pools)."""

    problem: Problem
    nodes: int
    method: str
    seed: int


def run_job(job: Job) -> NodeResult:
    """Search one N.

    Its generator derives from the seed, the method and N only, so results do not depend on
    the order or the process the jobs run in.
    """
    chosen = method(job.method)
    problem = job.problem
    if problem.exact_actions != chosen.exact_actions:
        problem = Problem(
            problem.events,
            problem.n_stimuli,
            problem.n_actions,
            problem.profile,
            chosen.exact_actions,
            problem.stimulus_names,
            problem.action_names,
        )
    rng = derive_rng(job.seed, "glas", job.method, str(job.nodes))
    result = chosen.optimizer.optimize(problem, job.nodes, rng)
    return NodeResult(job.nodes, result.fitness, result.tree, result.evaluations, result.seconds)


MAX_SEEDS = 10_000
"""The most seeds one sweep takes."""


def parse_nodes(text: str) -> list[int]:
    """``"2-9"``, ``"7"`` or ``"3,5,7"`` as a list of node counts.

    Each count is from 1 to :data:`MAX_NODES`.

    Raises:
        ValidationError: not that shape, a reversed range, or a count out of range.
    """
    return _ranges(text, "node counts", "7, 2-9 or 3,5,7", 1, MAX_NODES)


def parse_seeds(text: str) -> list[int]:
    """``"0-19"``, ``"3"`` or ``"0,5,7"`` as a list of seeds, at most :data:`MAX_SEEDS`.

    Raises:
        ValidationError: not that shape, a reversed range, or too many seeds.
    """
    seeds = _ranges(text, "seeds", "3, 0-19 or 0,5,7", 0, 2**32 - 1)
    if len(seeds) > MAX_SEEDS:
        raise ValidationError(f"GLAS: at most {MAX_SEEDS:,} seeds, got {len(seeds):,}")
    return seeds


def _ranges(text: str, what: str, shapes: str, lowest: int, highest: int) -> list[int]:
    out: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not re.fullmatch(r"[0-9]{1,10}(-[0-9]{1,10})?", part):
            raise ValidationError(f"GLAS: {what} look like {shapes}; got {clip(repr(text))}")
        low, _, high = part.partition("-")
        first, last = int(low), int(high or low)
        if last < first:
            raise ValidationError(f"GLAS: the range {part} is reversed; write {last}-{first}")
        if first < lowest or last > highest:
            raise ValidationError(
                f"GLAS: {what} must be from {lowest} to {highest}, got {clip(repr(text))}"
            )
        if last - first >= MAX_SEEDS:
            raise ValidationError(f"GLAS: the range {part} holds more than {MAX_SEEDS:,} {what}")
        out.extend(range(first, last + 1))
    return list(dict.fromkeys(out))


def learn(
    events: Events,
    nodes: int | Sequence[int] = tuple(range(2, 10)),
    *,
    optimizer: str = "default",
    profile: WalkProfile = PUBLISHED,
    seed: int = 0,
    n_stimuli: int | None = None,
    n_actions: int | None = None,
    stimulus_names: Sequence[str] | None = None,
    action_names: Sequence[str] | None = None,
    map: Mapper = builtins.map,
    progress: Callable[[NodeResult], None] | None = None,
) -> LearnResult:
    """Learn the best tree of each N in ``nodes`` from ``events``.

    Args:
        events: The sequence to learn from.
        nodes: One N, or several (a sweep, as in the thesis' Figure 5.8).
        optimizer: A name of :data:`~triune.glas.METHODS`.
        profile: The walk's rules and fitness (:class:`~triune.glas.WalkProfile`).
        seed: Seeds every search (each N gets its own generator from it).
        n_stimuli: Stimulus codes; default the names' count, else the largest code seen + 1.
        n_actions: Action codes; likewise.
        stimulus_names: Names for the trees.
        action_names: Names for the trees.
        map: How to run the searches: the builtin ``map`` (serial) or a pool's.
        progress: Called with each N's result as it arrives.

    Raises:
        ValidationError: an unknown optimizer or profile, bad node counts, or codes
            beyond the alphabets.
    """
    (result,) = sweep(
        events,
        nodes,
        optimizers=(optimizer,),
        profile=profile,
        seeds=(seed,),
        n_stimuli=n_stimuli,
        n_actions=n_actions,
        stimulus_names=stimulus_names,
        action_names=action_names,
        map=map,
        progress=progress,
    )
    return result


def check_polish(problem: Problem, name: str, counts: Sequence[int]) -> None:
    """Refuse, before any work, an N whose two-gene polish would be too large.

    Raises:
        ValidationError: the polish of optimizer ``name`` would evaluate more than
            :data:`~triune.glas._optimizers.MAX_NEIGHBORHOOD` trees in a round.
    """
    chosen = method(name)
    if not getattr(chosen.optimizer, "polish", False):
        return
    exact = dataclasses.replace(problem, exact_actions=chosen.exact_actions)
    for n in counts:
        size = neighborhood_size(exact, n)
        if size > MAX_NEIGHBORHOOD:
            raise ValidationError(
                f"GLAS: the two-gene polish of optimizer {name!r} at N={n} with "
                f"{problem.n_stimuli:,} stimulus codes would evaluate {size:,} trees a round, "
                f"more than the {MAX_NEIGHBORHOOD:,} allowed; learn fewer nodes, fewer codes, "
                "or with an optimizer that does not polish (ga-thesis, sa)"
            )


def sweep(
    events: Events,
    nodes: int | Sequence[int] = tuple(range(2, 10)),
    *,
    optimizers: Sequence[str] = ("default",),
    profile: WalkProfile = PUBLISHED,
    seeds: Sequence[int] = (0,),
    n_stimuli: int | None = None,
    n_actions: int | None = None,
    stimulus_names: Sequence[str] | None = None,
    action_names: Sequence[str] | None = None,
    map: Mapper = builtins.map,
    progress: Callable[[NodeResult], None] | None = None,
) -> tuple[LearnResult, ...]:
    """:func:`learn` for every optimizer and seed: one result each, optimizer by optimizer.

    Every search (optimizer × seed × N) is one run of ``map``, so a pool or a cluster
    spreads them all at once; each result is the one :func:`learn` gives alone.

    Raises:
        ValidationError: as :func:`learn`; also no optimizer, no seed, or a seed that is
            not a whole number >= 0.
    """
    if not optimizers:
        raise ValidationError("GLAS: name at least one optimizer")
    for name in optimizers:
        method(name)
    if not seeds or any(not is_whole(s) or s < 0 for s in seeds):
        raise ValidationError(f"GLAS: seeds must be whole numbers >= 0, got {clip(repr(seeds))}")
    counts = [nodes] if isinstance(nodes, int) else list(nodes)
    if not counts or any(not is_whole(n) or not 1 <= n <= MAX_NODES for n in counts):
        raise ValidationError(
            f"GLAS: node counts must be integers from 1 to {MAX_NODES}, got {clip(repr(nodes))}"
        )
    s_count = n_stimuli or (
        len(stimulus_names) if stimulus_names else int(events.stimuli.max(initial=0)) + 1
    )
    a_count = n_actions or (
        len(action_names) if action_names else int(events.actions.max(initial=0)) + 1
    )
    problem = Problem(
        events,
        s_count,
        a_count,
        profile,
        False,
        tuple(stimulus_names) if stimulus_names else None,
        tuple(action_names) if action_names else None,
    )
    for name in optimizers:
        check_polish(problem, name, counts)
    runs = [(name, seed) for name in optimizers for seed in seeds]
    jobs = [Job(problem, n, name, seed) for name, seed in runs for n in counts]
    results = []
    for result in map(run_job, jobs):
        results.append(result)
        if progress is not None:
            progress(result)
    return tuple(
        LearnResult(tuple(results[i * len(counts) : (i + 1) * len(counts)]), name, profile, seed)
        for i, (name, seed) in enumerate(runs)
    )
