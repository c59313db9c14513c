"""The walk and the fitness, in every profile, against hand-derived values."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.glas.rules import ANY_PROFILE
from triune.glas import (
    PROFILES,
    PUBLISHED,
    RESETTING,
    THESIS,
    Events,
    SolutionTree,
    WalkProfile,
    evaluate,
    fitness,
    load_events,
    walk,
)

TABLE_5_3 = Path(__file__).resolve().parents[2] / "src" / "triune" / "data" / "table-5.3-events.csv"
ONE_TWO_AX = SolutionTree([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])
U, ONE, TWO, A, B, X, Y = range(7)
IGNORE, L, R = range(3)


@pytest.mark.parametrize("profile", PROFILES)
def test_table_5_1_gets_l_l_l_r_l_l_l_r(profile: WalkProfile) -> None:
    stimuli = [ONE, B, A, X, TWO, Y, B, Y]  # Table 5.1
    assert walk(ONE_TWO_AX, stimuli, profile).actions == [L, L, L, R, L, L, L, R]


def test_fitness_on_table_5_3_published() -> None:
    """ρ − (N + 1) + n_start / (N + 1) = 51 − 8 + 2/8 = 43.25 (Figure 5.9b)."""
    result = fitness(ONE_TWO_AX, load_events(TABLE_5_3), PUBLISHED)
    assert (result.reward, result.n_start) == (51.0, 2)
    assert result.fitness == 43.25


def test_fitness_on_table_5_3_thesis() -> None:
    """Expressions 5.1 and 5.2: φ = ρ + ι − N, ι = 1 − n_i / n_e.

    The tree answers the 28 events with nodes
    2 2 4 6 3 3 5 7 2 2 4 6 3 3 5 7 3 5 5 5 2 2 2 2 3 3 3 3
    (at event 18, A seen at node 5, no start node and no child of 5 holds A, so the
    walk stays; likewise X at event 19). Nodes 4 and 5 are intermediate: events 2,
    6, 10, 14, 17, 18, 19, so n_i = 7 and ι = 1 − 7/28 = 0.75. The logged actions
    equal the tree's at every event but 8 (R against L), 11 (L against R), 13 (I
    against L) and 27 (R against L): ρ = 21 events of reward 1 + events 3, 7, 15
    of reward 10 = 51. φ = 51 + 0.75 − 7 = 44.75.
    """
    result = fitness(ONE_TWO_AX, load_events(TABLE_5_3), THESIS)
    assert result.nodes == [
        2,
        2,
        4,
        6,
        3,
        3,
        5,
        7,
        2,
        2,
        4,
        6,
        3,
        3,
        5,
        7,
        3,
        5,
        5,
        5,
        2,
        2,
        2,
        2,
        3,
        3,
        3,
        3,
    ]
    assert (result.reward, result.n_intermediate_events) == (51.0, 7)
    assert result.fitness == 44.75


def test_fitness_on_table_5_3_resetting() -> None:
    """The published walk but for events 19 and 20, where the resetting rule applies.

    At event 19, A reaches node 5 (B under '2', an intermediate node: its child is Y). No
    child holds A, so the walk climbs to node 5's start node 3 ('2'), which holds no child
    A either: node 3 answers, with L as node 5 would. Event 20, X at start node 3, stays.
    The actions are the published ones, so f = 51 − 8 + 2/8 = 43.25 again.
    """
    published = fitness(ONE_TWO_AX, load_events(TABLE_5_3), PUBLISHED)
    result = fitness(ONE_TWO_AX, load_events(TABLE_5_3), RESETTING)
    assert result.nodes[18:20] == [3, 3]
    assert published.nodes[18:20] == [5, 5]
    assert result.nodes[:18] + result.nodes[20:] == published.nodes[:18] + published.nodes[20:]
    assert (result.reward, result.n_start, result.fitness) == (51.0, 2, 43.25)


# Hand-made trees, one per branch of the walk; expected answering nodes derived from docs/glas.md
# (published, thesis, resetting).
BRANCHES = [
    # Unknown stimulus: '1' → node 2; B is held by no node: published stays at 2 and the root
    # answers (action I); thesis stays at 2, which answers; then A → child 3.
    ("unknown stimulus", [0, 1, 2], [0, ONE, A], [ONE, B, A], [2, 1, 3], [2, 2, 3], [2, 1, 3]),
    # Start-node priority: after '1', '2' jumps to the start node 4, not to node 2's child 3.
    ("start priority", [0, 1, 2, 1], [0, ONE, TWO, TWO], [ONE, TWO], [2, 4], [2, 4], [2, 4]),
    # The proviso: at node 3 (A), another A with a child holding A: published stays (same
    # stimulus as the node's own), thesis moves to the child.
    ("proviso", [0, 1, 2, 3], [0, ONE, A, A], [ONE, A, A], [2, 3, 3], [2, 3, 4], [2, 3, 3]),
    # Climbing back from an end node: at end node 3 (A), B: published climbs to start 2 and
    # moves to its child 4 (B); thesis goes back to the start node 2.
    ("end node climbs", [0, 1, 2, 2], [0, ONE, A, B], [ONE, A, B], [2, 3, 4], [2, 3, 2], [2, 3, 4]),
    # From an end node, a stimulus held deeper elsewhere (X under 4): both end at the start node.
    (
        "end node, no child",
        [0, 1, 2, 2, 4],
        [0, ONE, A, B, X],
        [ONE, A, X],
        [2, 3, 2],
        [2, 3, 2],
        [2, 3, 2],
    ),
    # The root, seeing a stimulus held by no start node, stays at the root.
    ("root stays", [0, 1, 2], [0, ONE, A], [A, ONE], [1, 2], [1, 2], [1, 2]),
    # An intermediate node seeing a stimulus no child holds: at node 3 (A, child X), B.
    # Published and thesis stay at 3, so X then moves to 4. Resetting climbs to start 2 and
    # moves to its child 5 (B), an end node; X then climbs to 2, which holds no child X.
    (
        "intermediate node resets",
        [0, 1, 2, 3, 2],
        [0, ONE, A, X, B],
        [ONE, A, B, X],
        [2, 3, 3, 4],
        [2, 3, 3, 4],
        [2, 3, 5, 2],
    ),
    # The same, B held only under the other start node 5: resetting stops at start 2, where X
    # has no child to move to either.
    (
        "intermediate node resets to its start",
        [0, 1, 2, 3, 1, 5],
        [0, ONE, A, X, TWO, B],
        [ONE, A, B, X],
        [2, 3, 3, 4],
        [2, 3, 3, 4],
        [2, 3, 2, 2],
    ),
]


@pytest.mark.parametrize(
    ("name", "parents", "stimuli", "seq", "published", "thesis", "resetting"), BRANCHES
)
def test_every_branch_of_the_walk(
    name: str,
    parents: list[int],
    stimuli: list[int],
    seq: list[int],
    published: list[int],
    thesis: list[int],
    resetting: list[int],
) -> None:
    tree = SolutionTree(parents, stimuli, [0] + [1] * (len(parents) - 1))
    events = Events.from_rows([(s, 1, 1.0) for s in seq])
    cases: list[tuple[WalkProfile, list[int]]] = [
        (PUBLISHED, published),
        (THESIS, thesis),
        (RESETTING, resetting),
    ]
    for profile, expected in cases:
        assert walk(tree, seq, profile).nodes == expected, (name, profile)
        batch = evaluate(
            np.array([parents]),
            np.array([stimuli]),
            np.array([tree.actions]),
            events,
            n_stimuli=7,
            n_actions=3,
            profile=profile,
        )
        assert (batch.nodes[0] + 1).tolist() == expected, (name, profile)


def test_the_root_answers_unknown_stimuli_with_ignore() -> None:
    tree = SolutionTree([0, 1, 2], [0, ONE, A], [0, 1, 2])
    assert walk(tree, [ONE, B, A], PUBLISHED).actions == [L, IGNORE, R]


@st.composite
def trees_and_events(draw: st.DrawFn) -> tuple[list[SolutionTree], Events, int]:
    n = draw(st.integers(1, 8))
    s_count = draw(st.integers(1, 9))
    trees = []
    for _ in range(draw(st.integers(1, 5))):
        parents = [0] + [draw(st.integers(1, k)) for k in range(1, n)]
        stimuli = [0] + [draw(st.integers(0, s_count - 1)) for _ in range(n - 1)]
        actions = [0] + [draw(st.integers(0, 2)) for _ in range(n - 1)]
        trees.append(SolutionTree(parents, stimuli, actions))
    length = draw(st.integers(0, 30))
    rows = [
        (
            draw(st.integers(0, s_count - 1)),
            draw(st.integers(0, 2)),
            draw(st.sampled_from([-10.0, -1.0, 1.0, 10.0])),
        )
        for _ in range(length)
    ]
    return trees, Events.from_rows(rows), s_count


@settings(max_examples=300, deadline=None)
@given(case=trees_and_events(), profile=ANY_PROFILE)
def test_the_population_evaluator_equals_the_one_tree_walk(
    case: tuple[list[SolutionTree], Events, int], profile: WalkProfile
) -> None:
    trees, events, s_count = case
    batch = evaluate(
        np.array([t.parents for t in trees]),
        np.array([t.stimuli for t in trees]),
        np.array([t.actions for t in trees]),
        events,
        n_stimuli=s_count,
        n_actions=3,
        profile=profile,
    )
    for i, tree in enumerate(trees):
        one = fitness(tree, events, profile)
        assert (batch.nodes[i] + 1).tolist() == one.nodes
        assert batch.reward[i] == pytest.approx(one.reward)
        assert batch.fitness[i] == pytest.approx(one.fitness)


@settings(max_examples=100, deadline=None)
@given(case=trees_and_events(), profile=ANY_PROFILE)
def test_exact_actions_are_optimal_for_the_walk(
    case: tuple[list[SolutionTree], Events, int], profile: WalkProfile
) -> None:
    """No choice of actions beats the assigned ones (tried: every action at each node)."""
    trees, events, s_count = case
    tree = trees[0]
    exact = evaluate(
        np.array([tree.parents]),
        np.array([tree.stimuli]),
        None,
        events,
        n_stimuli=s_count,
        n_actions=3,
        profile=profile,
    )
    best = exact.fitness[0]
    for node in range(1, tree.n):
        for action in range(3):
            actions = list(exact.actions[0])
            actions[node] = action
            trial = fitness(tree.with_actions(actions), events, profile)
            assert trial.fitness <= best + 1e-9


def test_a_problem_refuses_events_beyond_its_alphabets_when_made() -> None:
    from triune.errors import ValidationError
    from triune.glas import Problem

    events = Events.from_rows([(1, 2, 1.0), (5, 0, -1.0)])
    with pytest.raises(ValidationError, match="an event has stimulus 5, beyond the 5 stimulus"):
        Problem(events, 5, 3)
    with pytest.raises(ValidationError, match="an event has action 2, beyond the 2 action"):
        Problem(events, 6, 2)
    assert Problem(events, 6, 3).evaluate(*[np.zeros((1, 1), dtype=np.intp)] * 3).fitness.size == 1
