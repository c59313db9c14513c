"""Learners, the exhaustive oracle, and the sweep over N."""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from triune.errors import ValidationError
from triune.glas import (
    METHODS,
    PUBLISHED,
    RESETTING,
    THESIS,
    GeneticAlgorithm,
    NodeResult,
    Problem,
    SimulatedAnnealing,
    SolutionTree,
    WalkProfile,
    exhaustive,
    fitness,
    learn,
    load_events,
    tree_count,
    walk_profile,
)
from triune.glas._genetic import _breed
from triune.glas._learn import parse_nodes
from triune.glas._optimizers import (
    draw_genes,
    mutable_genes,
    random_population,
    upper_bounds,
)

TABLE_5_3 = Path(__file__).resolve().parents[2] / "src" / "triune" / "data" / "table-5.3-events.csv"
EVENTS = load_events(TABLE_5_3)
THESIS_N7 = 43.25  # Figure 5.9b; the exhaustive search agrees (test_exhaustive_n7, marked slow)


@cache
def optimum(n: int, profile: WalkProfile = PUBLISHED) -> float:
    return exhaustive(EVENTS, n, n_stimuli=7, n_actions=3, profile=profile).fitness


def test_the_exhaustive_optima_of_figure_5_9() -> None:
    assert round(optimum(6), 4) == 40.2857
    result = exhaustive(EVENTS, 5, n_stimuli=7, n_actions=3)
    assert result.searched == tree_count(5, 7) == 24 * 7**4
    tree = SolutionTree(result.tree.parents, result.tree.stimuli, result.tree.actions)
    assert fitness(tree, EVENTS).fitness == pytest.approx(result.fitness)


def test_the_exhaustive_search_can_keep_to_trees_with_one_start_node() -> None:
    # One start node: node 2 is the root's only child, node k > 2 has its parent in 2..k−1:
    # 1 · 2 · 3 parent vectors for N = 5.
    assert tree_count(5, 7, start_nodes=1) == 6 * 7**4
    result = exhaustive(EVENTS, 5, n_stimuli=7, n_actions=3, start_nodes=1)
    assert result.searched == 6 * 7**4
    assert result.tree.kinds().count("start") == 1
    assert result.fitness <= optimum(5)
    with pytest.raises(ValidationError, match="no tree of 3 nodes has 5 start nodes"):
        exhaustive(EVENTS, 3, n_stimuli=7, n_actions=3, start_nodes=5)


@pytest.mark.slow
def test_exhaustive_n7_with_one_start_node() -> None:
    """Half a minute: Figure 5.9c's 43.125 is the best of the 14,117,880 one-start trees."""
    result = exhaustive(EVENTS, 7, n_stimuli=7, n_actions=3, start_nodes=1)
    assert round(result.fitness, 4) == 43.125


@pytest.mark.slow
def test_exhaustive_n7() -> None:
    """Minutes: every one of the 84,707,280 trees of 7 nodes."""
    assert optimum(7) == THESIS_N7


@pytest.mark.parametrize("n", [5, 6, 7])
def test_the_default_learner_reaches_the_optimum(n: int) -> None:
    target = THESIS_N7 if n == 7 else optimum(n)
    best = learn(EVENTS, n, seed=1, n_stimuli=7, n_actions=3).best
    assert round(best.fitness, 4) == round(target, 4)


@pytest.mark.parametrize("n", [5, 6])
def test_the_genetic_algorithm_reaches_the_optimum(n: int) -> None:
    """The GA is reliable to N = 6 only; the benchmark shows how often it reaches N = 7, 8."""
    best = learn(EVENTS, n, optimizer="ga", seed=1, n_stimuli=7, n_actions=3).best
    assert round(best.fitness, 4) == round(optimum(n), 4)


def test_the_genetic_algorithm_gets_close_at_n7() -> None:
    """At N = 7 the GA finds ρ = 51 but often with one start node: Figure 5.9c's 43.125."""
    best = learn(EVENTS, 7, optimizer="ga", seed=1, n_stimuli=7, n_actions=3).best
    assert best.fitness >= 43.125


def test_the_thesis_profile_optimum_is_reached_too() -> None:
    best = learn(EVENTS, 6, profile=THESIS, seed=0, n_stimuli=7, n_actions=3).best
    assert round(best.fitness, 6) == round(optimum(6, THESIS), 6)


def test_the_resetting_profile_optimum_is_reached_and_is_its_walk_s_fitness() -> None:
    result = exhaustive(EVENTS, 5, n_stimuli=7, n_actions=3, profile=RESETTING)
    assert fitness(result.tree, EVENTS, RESETTING).fitness == result.fitness
    best = learn(EVENTS, 5, profile=RESETTING, seed=0, n_stimuli=7, n_actions=3).best
    assert round(best.fitness, 6) == round(result.fitness, 6)


def test_the_same_seed_learns_the_same_tree() -> None:
    def once(seed: int) -> list[object]:
        result = learn(EVENTS, [3, 4], optimizer="ga-thesis", seed=seed, n_stimuli=7, n_actions=3)
        return [(r.fitness, r.tree) for r in result.results]

    assert once(5) == once(5)


def test_a_process_pool_gives_the_serial_result() -> None:
    serial = learn(EVENTS, [4, 5], seed=2, n_stimuli=7, n_actions=3)
    with ProcessPoolExecutor(max_workers=2) as pool:
        parallel = learn(EVENTS, [4, 5], seed=2, n_stimuli=7, n_actions=3, map=pool.map)
    assert [(r.fitness, r.tree) for r in serial.results] == [
        (r.fitness, r.tree) for r in parallel.results
    ]


def test_the_sweep_keeps_the_best_and_speaks_json() -> None:
    seen: list[NodeResult] = []
    result = learn(
        EVENTS,
        [5, 6, 7],
        seed=0,
        n_stimuli=7,
        n_actions=3,
        progress=seen.append,
        stimulus_names=["U", "1", "2", "A", "B", "X", "Y"],
        action_names=["I", "L", "R"],
    )
    assert [r.nodes for r in seen] == [5, 6, 7]
    data = result.to_json()
    assert [r["nodes"] for r in data["results"]] == [5, 6, 7]
    assert data["best"]["nodes"] == 7 and data["best"]["fitness"] == THESIS_N7
    assert data["best"]["tree"]["stimulus_names"][5] == "X"


def test_ties_between_n_go_to_the_smaller() -> None:
    # With one event answered by nothing, every N scores only its size penalty, so N = 1 wins.
    from triune.glas import Events

    events = Events.from_rows([(1, 0, 0.0)])
    assert learn(events, [1, 2, 3], n_stimuli=2, n_actions=1).best.nodes == 1


@pytest.mark.parametrize(
    ("text", "expected"),
    [("7", [7]), ("2-5", [2, 3, 4, 5]), ("3,5, 7", [3, 5, 7]), ("2-3,3", [2, 3])],
)
def test_parse_nodes(text: str, expected: list[int]) -> None:
    assert parse_nodes(text) == expected


@pytest.mark.parametrize("text", ["", "x", "0", "3-a"])
def test_parse_nodes_rejects(text: str) -> None:
    with pytest.raises(ValidationError, match="node counts"):
        parse_nodes(text)


def test_unknown_names_are_listed() -> None:
    with pytest.raises(
        ValidationError, match="unknown optimizer 'best'; optimizers: default, ga, ga-thesis, sa"
    ):
        learn(EVENTS, 3, optimizer="best")
    with pytest.raises(
        ValidationError, match="unknown profile 'paper'; profiles: published, thesis, resetting"
    ):
        walk_profile("paper")
    with pytest.raises(ValidationError, match=r"profile must be a WalkProfile.*'paper'"):
        learn(EVENTS, 3, profile="paper")  # type: ignore[arg-type]
    assert list(METHODS) == ["default", "ga", "ga-thesis", "sa"]


@settings(max_examples=60, deadline=None)
@given(n=st.integers(1, 9), seed=st.integers(0, 10_000), exact=st.booleans())
def test_no_operator_makes_an_invalid_tree(n: int, seed: int, exact: bool) -> None:
    rng = np.random.default_rng(seed)
    problem = Problem(EVENTS, 7, 3, exact_actions=exact)
    parents, stimuli, actions = random_population(problem, n, 20, rng)
    genomes = np.concatenate([parents, stimuli, actions], axis=1)
    genes, bounds = mutable_genes(problem, n), upper_bounds(problem, n)
    children = _breed(genomes, 20, 1.0, genes, 0.5, n, bounds, rng)
    if genes.size:
        positions = genes[rng.integers(0, genes.size, 50)]
        values = draw_genes(positions, n, bounds, rng)
        mutated = np.repeat(genomes[:1], 50, axis=0)
        mutated[np.arange(50), positions] = values
        children = np.concatenate([children, mutated])
    for g in np.concatenate([genomes, children]):
        SolutionTree(
            g[:n].tolist(), g[n : 2 * n].tolist(), g[2 * n :].tolist(), n_stimuli=7, n_actions=3
        )


def test_the_optimizers_validate_their_settings() -> None:
    with pytest.raises(ValidationError, match="population must be a whole number >= 1"):
        GeneticAlgorithm(population=0)
    with pytest.raises(ValidationError, match=r"crossover_rate must be a number in \[0, 1\]"):
        GeneticAlgorithm(crossover_rate=2)
    with pytest.raises(ValidationError, match="temperatures must satisfy"):
        SimulatedAnnealing(start_temperature=1, end_temperature=2)
    with pytest.raises(ValidationError, match="swap_rate"):
        SimulatedAnnealing(swap_rate=-1)
    with pytest.raises(ValidationError, match="number of nodes N must be a whole number >= 1"):
        SimulatedAnnealing().optimize(Problem(EVENTS, 7, 3), 0, np.random.default_rng(0))


def test_settings_are_frozen_and_varied_with_replace() -> None:
    import dataclasses

    with pytest.raises(dataclasses.FrozenInstanceError):
        METHODS["ga"].optimizer.generations = -5  # type: ignore[attr-defined]
    longer = dataclasses.replace(GeneticAlgorithm(), generations=20)
    assert longer.generations == 20 and longer.describe()["generations"] == 20
    with pytest.raises(ValidationError, match="generations must be a whole number >= 0, got -5"):
        dataclasses.replace(GeneticAlgorithm(), generations=-5)
    assert list(SimulatedAnnealing().describe()) == [
        "name", "kind", "iterations", "chains", "start_temperature", "end_temperature",
        "swap_rate", "polish",
    ]  # fmt: skip
