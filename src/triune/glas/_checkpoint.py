"""The on-line agent's checkpoint file: its shape, and a check of the whole before resuming.

A checkpoint is one JSON object (format ``triune-glas-checkpoint``). Version 2 holds the
environment link and the mind's own state; version 1, written before minds saved
themselves, listed each codelet's state by hand, and still loads. A checkpoint is checked
in two passes, both before anything is restored: its shape against a JSON Schema (every
key, type and lower bound), then its consistency with the environment it names (codes
below the environment's counts, the sequence builder never ahead of the memories it
reads, the walker's node inside the tree in use). An error names the checkpoint file and
the field, such as ``mind.memories.tree.version``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from triune._checks import is_number, is_whole
from triune._extras import require
from triune._files import parse_json, read_text
from triune._limits import brief, clip
from triune.errors import FileFormatError
from triune.glas._checkpoint_schema import (
    FORMAT,
    MEMORIES,
    SCHEMA_V1,
    SCHEMA_V2,
    TREE_TAG,
    VERSIONS,
)
from triune.glas._tree import SolutionTree

VERSION = VERSIONS[-1]
"""The version this triune writes."""
_CODELETS = {
    "selector": "action_selection",
    "builder": "sequence_builder",
    "learner": "learner",
}

RNG_LIMIT = 2**128
"""The largest integer a checkpoint may hold: a PCG64 generator's state is 128 bits."""


def read_checkpoint(path: str) -> dict[str, Any]:
    """The checkpoint's data, its shape checked against :data:`SCHEMA`.

    Raises:
        FileFormatError: unreadable, not JSON, or not of the shape; the message names
            the file and the field.
    """
    require(("gym",), f"{path}: checking a checkpoint")
    import jsonschema

    data = parse_json(read_text(path), path, int_limit=RNG_LIMIT)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise FileFormatError(f"{path}: not a checkpoint of triune's on-line GLAS")
    if data.get("version") not in VERSIONS:
        raise FileFormatError(
            f"{path}: checkpoint format version {brief(data.get('version'))} is not known "
            f"(this triune reads versions {', '.join(map(str, VERSIONS))})"
        )
    schema = SCHEMA_V1 if data["version"] == 1 else SCHEMA_V2
    validator = jsonschema.Draft202012Validator(schema)
    error = jsonschema.exceptions.best_match(validator.iter_errors(data))
    if error is not None:
        where = ".".join(str(p) for p in error.absolute_path) or "the checkpoint"
        raise FileFormatError(f"{path}: {where}: {_message(error)}")
    return data


def _message(error: Any) -> str:
    if error.validator == "additionalProperties":
        known = error.schema.get("properties", {})
        extra = ", ".join(brief(k) for k in error.instance if k not in known)
        return f"{clip(extra, 120)}: not a checkpoint field"
    if error.validator == "required":
        return str(error.message).replace("is a required property", "is missing")[:200]
    return f"{brief(error.instance)} {error.message.split(' ', 1)[-1]}"[:200]


def check_consistency(data: Mapping[str, Any], path: str, n_stimuli: int, n_actions: int) -> None:
    """Check what the schema cannot: codes against the environment, versions and indices.

    Raises:
        FileFormatError: naming the file and the field.
    """
    if data["version"] == 1:
        _check(data, path, n_stimuli, n_actions, lambda where: where)
    else:
        _check(_version_1_view(data), path, n_stimuli, n_actions, _version_2_field)


def _version_1_view(data: Mapping[str, Any]) -> dict[str, Any]:
    """A version-2 checkpoint laid out as version 1, for the consistency check."""
    mind = data["mind"]
    memories = {name: dict(saved) for name, saved in mind["memories"].items()}
    memories["sequence"]["info"] = [e["$tuple"] for e in memories["sequence"]["info"]]
    tree = memories["tree"]["info"]
    memories["tree"]["info"] = None if tree is None else {"tree": tree["json"]}
    view = {key: mind["codelets"][name]["state"] for key, name in _CODELETS.items()}
    return {**view, "memories": memories, "link": data["link"]}


def _version_2_field(where: str) -> str:
    """Where a field of :func:`_version_1_view` is in the version-2 file."""
    head, _, rest = where.partition(".")
    if head in _CODELETS:
        return f"mind.codelets.{_CODELETS[head]}.state.{rest}"
    if where.startswith("memories.sequence.info["):
        index, _, element = where[len("memories.sequence.info") :].partition("]")
        return f"mind.memories.sequence.info{index}].$tuple{element}"
    if where.startswith("memories.tree.info.tree"):
        return "mind.memories.tree.info.json" + where[len("memories.tree.info.tree") :]
    return "mind." + where if head == "memories" else where


def upgrade_version_1(data: Mapping[str, Any], state: dict[str, Any]) -> dict[str, Any]:
    """The mind state a version-1 checkpoint describes, laid over a fresh agent's ``state``.

    What version 1 did not save (activations, counts, the generators of codelets that never
    draw) stays as the fresh agent has it.
    """
    memories = state["memories"]
    for name in MEMORIES:
        saved = dict(data["memories"][name])
        info = saved["info"]
        if name == "sequence":
            info = [{"$tuple": list(event)} for event in info]
        elif name == "tree" and info is not None:
            info = {"$type": TREE_TAG, "json": info["tree"]}
        memories[name] = {"kind": "object", **saved, "info": info}
    codelets = state["codelets"]
    for key, name in _CODELETS.items():
        own = dict(data[key])
        rng = own.pop("rng", None)
        if rng is not None:
            codelets[name]["rng"] = rng
        codelets[name]["state"] = own
    codelets["actuator"]["state"] = {"sent": data["actuator_sent"]}
    state["step"] = data["mind_step"]
    return state


def _check(
    data: Mapping[str, Any],
    path: str,
    n_stimuli: int,
    n_actions: int,
    field: Any,
) -> None:
    def fail(where: str, problem: str) -> FileFormatError:
        return FileFormatError(f"{path}: {field(where)}: {problem}")

    def code(value: Any, where: str, limit: int, kind: str) -> None:
        if value is not None and (not is_whole(value)):
            raise fail(where, f"must be a {kind} code, got {brief(value)}")
        if value is not None and not 0 <= value < limit:
            raise fail(where, f"{kind} code {value} is out of range 0..{limit - 1}")

    memories = data["memories"]
    code(memories["stimulus"]["info"], "memories.stimulus.info", n_stimuli, "stimulus")
    code(memories["action"]["info"], "memories.action.info", n_actions, "action")
    reward = memories["reward"]["info"]
    if reward is not None and (not is_number(reward)):
        raise fail("memories.reward.info", f"must be a number, got {brief(reward)}")
    sequence = memories["sequence"]["info"]
    if not isinstance(sequence, list):
        raise fail("memories.sequence.info", f"must be a list of events, got {brief(sequence)}")
    for i, event in enumerate(sequence):
        where = f"memories.sequence.info[{i}]"
        if not isinstance(event, list) or len(event) != 3:
            raise fail(where, f"an event is [stimulus, action, reward], got {brief(event)}")
        code(event[0], where + "[0]", n_stimuli, "stimulus")
        code(event[1], where + "[1]", n_actions, "action")
        if not is_number(event[2]):
            raise fail(where + "[2]", f"a reward is a number, got {brief(event[2])}")
    limits = (n_stimuli, n_actions)
    held = memories["tree"]["info"]
    if held is not None and (not isinstance(held, dict) or set(held) != {"tree"}):
        raise fail("memories.tree.info", 'must be null or {"tree": {...}}')
    tree = _tree(
        None if held is None else held["tree"], path, field("memories.tree.info.tree"), limits
    )
    for name in ("stimulus", "action", "reward"):
        seen, version = data["builder"]["seen"][name], memories[name]["version"]
        if seen > version:
            raise fail(
                f"builder.seen.{name}",
                f"{seen} is ahead of memories.{name}.version ({version})",
            )
    code(data["builder"]["pending_stimulus"], "builder.pending_stimulus", n_stimuli, "stimulus")
    code(data["builder"]["pending_action"], "builder.pending_action", n_actions, "action")
    selector = data["selector"]
    for i, stimulus in enumerate(selector["history"]):
        code(stimulus, f"selector.history[{i}]", n_stimuli, "stimulus")
    code(selector["last_greedy"], "selector.last_greedy", n_actions, "action")
    nodes = 1 if tree is None else tree.n
    if selector["node"] >= nodes:
        raise fail(
            "selector.node", f"{selector['node']} is not a node of the tree in use (0..{nodes - 1})"
        )
    link = data["link"]
    code(link["observation"], "link.observation", n_stimuli, "stimulus")
    if link["pending"] is not None:
        code(link["pending"][0], "link.pending[0]", n_stimuli, "stimulus")
    for i, entry in enumerate(link["log"]):
        code(entry["stimulus"], f"link.log[{i}].stimulus", n_stimuli, "stimulus")
        code(entry["action"], f"link.log[{i}].action", n_actions, "action")
        code(entry["greedy"], f"link.log[{i}].greedy", n_actions, "action")
    learner = data["learner"]
    if learner["learned_at"] > len(sequence):
        raise fail(
            "learner.learned_at",
            f"{learner['learned_at']} is beyond the {len(sequence)} events of the sequence",
        )
    _tree(learner["previous"], path, field("learner.previous"), limits)
    for i, iteration in enumerate(learner["iterations"]):
        _tree(iteration["tree"], path, field(f"learner.iterations[{i}].tree"), limits)
        if iteration["events"] > len(sequence):
            raise fail(
                f"learner.iterations[{i}].events",
                f"{iteration['events']} is beyond the {len(sequence)} events of the sequence",
            )


def _tree(value: Any, path: str, where: str, limits: tuple[int, int]) -> SolutionTree | None:
    if value is None:
        return None
    tree = SolutionTree.from_json(value, f"{path}: {where}")
    for kind, codes, limit in (
        ("stimulus", tree.stimuli, limits[0]),
        ("action", tree.actions, limits[1]),
    ):
        if max(codes) >= limit:
            raise FileFormatError(
                f"{path}: {where}: {kind} code {max(codes)} is beyond the environment's "
                f"{limit} codes"
            )
    return tree
