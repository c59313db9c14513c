"""The loaders' bounds: what a valid-looking file may ask for is bounded, or refused clearly.

Each case is one a fuzzer found: a checkpoint of an environment that cannot be restored or
learned in, fields asking for unbounded work, learning whose memory grows with N times the
codes, renderings quadratic in the tree or the network, and errors that did not name the file.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.files.test_hostile_files import _checkpoint
from triune.assistive.world import load_building
from triune.bn import Behavior
from triune.bn._render import network_links
from triune.errors import FileFormatError, ValidationError
from triune.glas import PUBLISHED, SolutionTree, learn, load_events
from triune.glas._optimizers import (
    MAX_NEIGHBORHOOD,
    Problem,
    _moves,
    neighborhood,
    neighborhood_size,
    neighborhoods,
)
from triune.glas._render import DRAWN_DEPTH, tree_dot, tree_text

ROOT = Path(__file__).resolve().parents[2]
EVENTS = ROOT / "src" / "triune" / "data" / "table-5.3-events.csv"


def resumed(path: Path, data: dict[str, Any]) -> str | None:
    """Resume the checkpoint ``data`` written at ``path``: ``None``, or the one-line error."""
    from triune.glas import OnlineAgent

    path.write_text(json.dumps(data))
    try:
        OnlineAgent.resume(path)
    except FileFormatError as exc:
        message = str(exc)
        assert message.startswith(f"{path}: ") and "\n" not in message, message
        return message
    return None


@pytest.fixture(scope="module")
def checkpoint() -> dict[str, Any]:
    return dict(json.loads(_checkpoint()))


# -- D1 and D6: environments a checkpoint names --------------------------------------------


@pytest.mark.parametrize(
    ("env_id", "says"),
    [
        ("FrozenLake-v1", "env_id: FrozenLakeEnv cannot be restored to a saved state"),
        ("CliffWalking-v1", "env_id: CliffWalkingEnv cannot be restored to a saved state"),
        ("CartPole-v1", "on-line GLAS needs an environment with discrete"),
        ("NoSuchEnv-v0", "env_id, env_kwargs: cannot make the environment"),
    ],
)
def test_an_environment_the_checkpoint_cannot_go_back_to_is_named(
    checkpoint: dict[str, Any], tmp_path: Path, env_id: str, says: str
) -> None:
    message = resumed(tmp_path / "c.json", {**checkpoint, "env_id": env_id})
    assert message is not None and says in message


@settings(max_examples=20)
@given(generator=st.text(max_size=30).filter(lambda g: g not in ("thesis", "standard")))
def test_an_unknown_generator_is_named_with_the_file(
    checkpoint: dict[str, Any], tmp_path_factory: pytest.TempPathFactory, generator: str
) -> None:
    path = tmp_path_factory.mktemp("generator") / "c.json"
    message = resumed(path, {**checkpoint, "env_kwargs": {"generator": generator}})
    assert message is not None and "unknown generator" in message


# -- D3: every field that sets work has an upper bound ------------------------------------


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("evaluation_stimuli", 10**12),
        ("evaluation_stimuli", 1_000_001),
        ("every", 10**7),
        ("first_nodes", [200]),
        ("first_nodes", [65]),
        ("first_nodes", [2] * 65),
        ("seed", 2**64),
    ],
)
def test_a_config_field_beyond_its_bound_is_refused_at_load(
    checkpoint: dict[str, Any], tmp_path: Path, field: str, value: Any
) -> None:
    data = copy.deepcopy(checkpoint)
    data["config"][field] = value
    message = resumed(tmp_path / "c.json", data)
    assert message is not None and f"config.{field}" in message


def test_the_bounds_themselves_are_taken(checkpoint: dict[str, Any], tmp_path: Path) -> None:
    data = copy.deepcopy(checkpoint)
    data["config"].update(evaluation_stimuli=1_000_000, every=1_000_000, first_nodes=[64])
    assert resumed(tmp_path / "c.json", data) is None


# -- D4: learning refuses what would not fit, before any work ----------------------------


def problem(n_stimuli: int, exact: bool = True) -> Problem:
    return Problem(load_events(EVENTS), n_stimuli, 3, PUBLISHED, exact, None, None)


def by_definition(problem: Problem, n: int, genome: Any, pairs: bool) -> list[list[int]]:
    """The neighborhood written as its definition reads: itself, one change, two changes."""
    moves = _moves(problem, n, genome)
    out = [list(genome)]
    for j, v in moves:
        out.append([v if k == j else g for k, g in enumerate(genome)])
    if pairs:
        for a, (j1, v1) in enumerate(moves):
            for j2, v2 in moves[a + 1 :]:
                if j1 != j2:
                    changed = list(genome)
                    changed[j1], changed[j2] = v1, v2
                    out.append(changed)
    return [[int(g) for g in row] for row in out]


@settings(max_examples=40)
@given(
    n=st.integers(1, 5),
    n_stimuli=st.integers(7, 9),  # the events hold codes up to 6
    exact=st.booleans(),
    pairs=st.booleans(),
    batch=st.integers(1, 50),
    seed=st.integers(0, 2**16),
)
def test_the_neighborhood_is_counted_exactly_and_batched_in_order(
    n: int, n_stimuli: int, exact: bool, pairs: bool, batch: int, seed: int
) -> None:
    import numpy as np

    rng = np.random.default_rng(seed)
    genome = np.concatenate(
        [
            [0],
            [int(rng.integers(1, k + 1)) for k in range(1, n)],
            [0],
            rng.integers(0, n_stimuli, n - 1),
            [0],
            rng.integers(0, 3, n - 1),
        ]
    ).astype(np.intp)
    whole = neighborhood(problem(n_stimuli, exact), n, genome, pairs)
    assert whole.shape[0] == neighborhood_size(problem(n_stimuli, exact), n, pairs)
    assert (whole[0] == genome).all()  # itself first
    assert whole.tolist() == by_definition(problem(n_stimuli, exact), n, genome, pairs)
    parts = list(neighborhoods(problem(n_stimuli, exact), n, genome, pairs, batch))
    assert all(1 <= p.shape[0] <= batch for p in parts)
    assert (np.concatenate(parts) == whole).all()


def test_a_polish_too_large_is_refused_naming_the_limit() -> None:
    events = load_events(EVENTS)
    # N=3 with 4,096 codes: 1 + 8,191 single moves + 4,095 · 4,095 + 2 · 4,095 pairs
    assert neighborhood_size(problem(4096), 3) == 16_785_407 > MAX_NEIGHBORHOOD
    with pytest.raises(ValidationError, match=r"N=3 with 4,096 stimulus codes .* 16,785,407"):
        learn(events, 3, n_stimuli=4096)
    with pytest.raises(ValidationError, match="node counts must be integers from 1 to 64"):
        learn(events, 65)
    learn(events, 3, n_stimuli=4096, optimizer="sa")  # no polish: it runs
    # the largest N on the 1-2-AX alphabet is within the bound
    assert neighborhood_size(problem(7), 64) == 2_677_291 <= MAX_NEIGHBORHOOD


# -- D2: a tree renders in time and text linear in its size ----------------------------------


@st.composite
def trees(draw: st.DrawFn) -> SolutionTree:
    n = draw(st.integers(1, 400))
    chainy = draw(st.booleans())  # deep trees, whose lines the indentation would swell
    parents = [0] + [
        k if chainy and draw(st.integers(0, 9)) else draw(st.integers(1, k)) for k in range(1, n)
    ]
    return SolutionTree(parents, [0] * n, [0] * n)


@settings(max_examples=60)
@given(tree=trees())
def test_every_node_has_one_line_of_bounded_width(tree: SolutionTree) -> None:
    lines = tree_text(tree).splitlines()[1:]
    assert len(lines) == tree.n
    numbers = [int(line.split()[0]) for line in lines]
    assert sorted(numbers) == list(range(1, tree.n + 1))
    seen: set[int] = set()
    for node in numbers:  # depth first: each node after its parent
        assert node == 1 or tree.parents[node - 1] in seen
        seen.add(node)
    tree_column = 3 * DRAWN_DEPTH + len("└─ ") + 2 * len(str(tree.n)) + len(" (depth )")
    assert max(len(line) for line in lines) <= 4 + 2 + max(10, tree_column) + 40
    assert tree_dot(tree).count(" -> ") == tree.n - 1


def test_a_chain_of_twenty_thousand_nodes_renders_in_linear_text() -> None:
    n = 20_000
    chain = SolutionTree([0, *range(1, n)], [0] * n, [0] * n)
    text = tree_text(chain)
    assert len(text.splitlines()) == n + 1 and len(text) < 200 * n
    assert text.splitlines()[-1].split()[:2] == [str(n), "└─"]
    assert f"{n} (depth {n - 1})" in text
    assert len(tree_dot(chain)) < 300 * n


# -- D5: a network's links are found without looking at every pair ---------------------------


@st.composite
def behavior(draw: st.DrawFn, name: str) -> Behavior:
    """A behavior over propositions a to f: each needed hard, soft or not; added, deleted or not."""
    need = {p: draw(st.sampled_from(["", "hard", "soft"])) for p in "abcdef"}
    effect = {p: draw(st.sampled_from(["", "add", "delete"])) for p in "abcdef"}
    return Behavior(
        name,
        preconditions=[p for p, role in need.items() if role == "hard"],
        soft_preconditions=[p for p, role in need.items() if role == "soft"],
        add=[p for p, role in effect.items() if role == "add"],
        delete=[p for p, role in effect.items() if role == "delete"],
    )


@st.composite
def networks(draw: st.DrawFn) -> list[Behavior]:
    return [draw(behavior(f"b{i}")) for i in range(draw(st.integers(1, 8)))]


def every_pair(behaviors: list[Behavior], soft: bool) -> list[tuple[str, str, str, str, bool]]:
    """The links by their definition: every ordered pair of distinct behaviors."""
    out = []
    for x in behaviors:
        for y in behaviors:
            needs = [(p, False) for p in y.preconditions]
            needs += [(p, True) for p in y.soft_preconditions] if soft else []
            for p, is_soft in needs:
                if x is not y and p in x.add:
                    out.append(("successor", x.name, y.name, p, is_soft))
                if x is not y and p in x.delete:
                    out.append(("conflicter", x.name, y.name, p, is_soft))
    return out


@settings(max_examples=100)
@given(behaviors=networks(), soft=st.booleans())
def test_the_links_are_those_of_every_pair_in_the_same_order(
    behaviors: list[Behavior], soft: bool
) -> None:
    found = [
        (link.kind, link.source, link.target, link.proposition, link.soft)
        for link in network_links(behaviors, soft)
    ]
    assert found == every_pair(behaviors, soft)


# -- D6: a building whose behavior names would collide ---------------------------------------


@settings(max_examples=30)
@given(left=st.sampled_from(["Y", "ROOM", "A_B"]), right=st.sampled_from(["Z", "HALL", "C"]))
def test_a_room_name_holding_at_is_refused_naming_the_file(
    tmp_path_factory: pytest.TempPathFactory, left: str, right: str
) -> None:
    path = tmp_path_factory.mktemp("building") / "flat.json"
    rooms = [
        {"name": f"{left}_AT_{right}", "pois": ["X"]},  # DO_X_AT_<left>_AT_<right>
        {"name": right, "pois": [f"X_AT_{left}"]},  # DO_X_AT_<left>_AT_<right> too
    ]
    path.write_text(
        json.dumps({"rooms": rooms, "links": [{"between": [r["name"] for r in rooms]}]})
    )
    with pytest.raises(FileFormatError) as caught:
        load_building(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: rooms[0] ({left}_AT_{right}): field 'name'")
    assert "_AT_" in message and "\n" not in message
