"""Every file format under hostile input: any bytes, and any mutation of a valid file.

Loading either succeeds or raises triune's FileFormatError, whose one line names the file,
in bounded time (Hypothesis' deadline, ten times the bound) and bounded memory (the
address space is capped while these tests run). Never another exception.
"""

from __future__ import annotations

import datetime as dt
import functools
import json
import resource
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.files.strategies import json_text, mutated_bytes, mutated_data
from triune.assistive.world import load_agenda, load_building
from triune.bn import check_network, load_network
from triune.errors import FileFormatError, ValidationError
from triune.glas import SolutionTree, load_events

ROOT = Path(__file__).resolve().parents[2]
BOUND = timedelta(milliseconds=500)
"""How long loading any file of these sizes may take; the deadline is ten times that."""
MEMORY_HEADROOM = 1 << 30
"""How much more address space the loaders may take than the test process holds."""

HOSTILE = settings(
    max_examples=150,
    deadline=10 * BOUND,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


@pytest.fixture(autouse=True, scope="module")
def bounded_memory() -> Iterator[None]:
    """Cap the address space: a loader that expands a small file into gigabytes fails here."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open("/proc/self/statm") as statm:
        size = int(statm.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (size + MEMORY_HEADROOM, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def _agenda(path: Path) -> object:
    agenda = load_agenda(path)
    problem = None
    try:  # every query either answers or fails clearly, naming the file
        agenda.actions_at(dt.datetime(2026, 12, 14, 12, 30))
    except ValidationError as exc:
        problem = str(exc)
    assert problem is None or problem.startswith(f"{path}: "), problem
    return agenda


@dataclass(frozen=True)
class Format:
    name: str
    suffix: str
    valid: Callable[[], bytes]
    load: Callable[[Path], object]
    structured: Callable[[Any], bytes] | None = None
    """How to write mutated data back as a file, for formats that hold JSON-like data."""


@functools.cache
def _checkpoint() -> bytes:
    """A checkpoint of the on-line agent after 120 events (two learning iterations)."""
    import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
    from triune.glas import AgentConfig, OnlineAgent

    agent = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=60, first_nodes=(2, 3)))
    agent.run(events=120)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "checkpoint.json"
        agent.checkpoint(path)
        return path.read_bytes()


def _resume(path: Path) -> object:
    from triune.glas import OnlineAgent

    return OnlineAgent.resume(path)


def _profile(path: Path) -> object:
    from triune.assistive.users import load_profile

    return load_profile(path, load_building())


def _mapping(path: Path) -> object:
    from triune.assistive.users import load_mapping

    return load_mapping(path, load_building())


def _activity_log(path: Path) -> object:
    from triune.assistive.users import load_activity_log

    return load_activity_log(path, {"Meal_Preparation": "COFFEE", "Relax": "TV"}, load_building())


def _checked(path: Path) -> None:
    """bn check never raises: every error it finds is one line that names the file."""
    for error in check_network(path).errors:
        assert error.startswith(f"{path}: ") and "\n" not in error, error


def _read(relative: str) -> Callable[[], bytes]:
    return lambda: (ROOT / relative).read_bytes()


TREE = {
    "parents": [0, 1, 1, 2, 3, 4, 5],
    "stimuli": [0, 1, 2, 3, 4, 5, 6],
    "actions": [0, 1, 1, 1, 1, 2, 2],
    "stimulus_names": ["U", "1", "2", "A", "B", "X", "Y"],
    "action_names": ["I", "L", "R"],
}

FORMATS = [
    Format(
        "network-yaml",
        ".yaml",
        _read("examples/networks/explorer.yaml"),
        load_network,
        lambda data: yaml.safe_dump(data).encode("utf-8"),
    ),
    Format(
        "network-json",
        ".json",
        lambda: json.dumps(yaml.safe_load(_read("examples/networks/explorer.yaml")())).encode(),
        load_network,
        lambda data: json_text(data).encode("utf-8"),
    ),
    Format(
        "network-simulated",
        ".yaml",
        _read("examples/networks/dock.yaml"),  # a version and world entries
        load_network,
        lambda data: yaml.safe_dump(data).encode("utf-8"),
    ),
    Format(
        "network-extended",
        ".yaml",
        _read("examples/networks/kitchen.yaml"),  # mode, resources, expectations, uses
        load_network,
        lambda data: yaml.safe_dump(data).encode("utf-8"),
    ),
    Format(
        "network-extended-check",
        ".yaml",
        _read("examples/networks/kitchen.yaml"),
        _checked,
        lambda data: yaml.safe_dump(data).encode("utf-8"),
    ),
    Format(
        "network-check",
        ".yaml",
        _read("examples/networks/typos.yaml"),  # warnings of every kind the file has
        _checked,
        lambda data: yaml.safe_dump(data).encode("utf-8"),
    ),
    Format(
        "building",
        ".json",
        _read("src/triune/data/building-figure-4.4.json"),
        load_building,
        lambda data: json_text(data).encode("utf-8"),
    ),
    Format(
        "user-profile",
        ".json",
        _read("examples/assistive/ana.json"),
        _profile,
        lambda data: json_text(data).encode("utf-8"),
    ),
    Format(
        "activity-mapping",
        ".json",
        _read("tests/assistive/data/casas_mapping.json"),
        _mapping,
        lambda data: json_text(data).encode("utf-8"),
    ),
    Format("activity-log", ".txt", _read("tests/assistive/data/casas_small.txt"), _activity_log),
    Format("events", ".csv", _read("src/triune/data/table-5.3-events.csv"), load_events),
    Format(
        "tree",
        ".json",
        lambda: json.dumps(TREE).encode(),
        SolutionTree.load,
        lambda data: json_text(data).encode("utf-8"),
    ),
    Format("agenda", ".ics", _read("tests/assistive/calendars/exported.ics"), _agenda),
]
CHECKPOINT = Format(
    "checkpoint", ".json", _checkpoint, _resume, lambda data: json_text(data).encode("utf-8")
)
"""Resuming builds a whole agent, so its tests draw fewer examples."""
FEWER = settings(HOSTILE, max_examples=30)


def loads_or_fails_cleanly(form: Format, path: Path, content: bytes) -> None:
    path.write_bytes(content)
    try:
        form.load(path)
    except FileFormatError as exc:
        message = str(exc)
        assert message.startswith(f"{path}: "), message
        assert "\n" not in message and len(message) < 1000, message


@pytest.mark.parametrize("form", FORMATS, ids=lambda f: f.name)
def test_the_valid_file_loads(form: Format, tmp_path: Path) -> None:
    path = tmp_path / f"valid{form.suffix}"
    path.write_bytes(form.valid())
    form.load(path)


@pytest.mark.parametrize("form", FORMATS, ids=lambda f: f.name)
@HOSTILE
@given(content=st.binary(max_size=3000))
def test_any_bytes(form: Format, tmp_path: Path, content: bytes) -> None:
    loads_or_fails_cleanly(form, tmp_path / f"any{form.suffix}", content)


@pytest.mark.parametrize("form", FORMATS, ids=lambda f: f.name)
@HOSTILE
@given(data=st.data())
def test_any_mutation_of_the_valid_file(form: Format, tmp_path: Path, data: st.DataObject) -> None:
    mutation(form, tmp_path, data)


def mutation(form: Format, tmp_path: Path, data: st.DataObject) -> None:
    content = data.draw(mutated_bytes(form.valid()))
    loads_or_fails_cleanly(form, tmp_path / f"mutated{form.suffix}", content)


@pytest.mark.parametrize("form", [f for f in FORMATS if f.structured], ids=lambda f: f.name)
@HOSTILE
@given(data=st.data())
def test_any_type_swap_key_removal_or_extreme_number(
    form: Format, tmp_path: Path, data: st.DataObject
) -> None:
    swap(form, tmp_path, data)


def swap(form: Format, tmp_path: Path, data: st.DataObject) -> None:
    assert form.structured is not None
    valid = yaml.safe_load(form.valid())  # JSON is YAML
    content = form.structured(data.draw(mutated_data(valid)))
    loads_or_fails_cleanly(form, tmp_path / f"swapped{form.suffix}", content)


def test_the_valid_checkpoint_resumes(tmp_path: Path) -> None:
    path = tmp_path / "valid.json"
    path.write_bytes(CHECKPOINT.valid())
    CHECKPOINT.load(path)


@FEWER
@given(content=st.binary(max_size=3000))
def test_a_checkpoint_of_any_bytes(tmp_path: Path, content: bytes) -> None:
    loads_or_fails_cleanly(CHECKPOINT, tmp_path / "any.json", content)


@FEWER
@given(data=st.data())
def test_any_mutation_of_a_checkpoint(tmp_path: Path, data: st.DataObject) -> None:
    mutation(CHECKPOINT, tmp_path, data)


@FEWER
@given(data=st.data())
def test_any_swap_in_a_checkpoint(tmp_path: Path, data: st.DataObject) -> None:
    swap(CHECKPOINT, tmp_path, data)
