"""The on-line agent's checkpoint file: its shape, and a check of the whole before resuming.

A checkpoint is one JSON object (format ``triune-glas-checkpoint``, version 1). It is
checked in two passes, both before anything is restored: its shape against a JSON
Schema (every key, type and lower bound), then its consistency with the environment it
names (codes below the environment's counts, the sequence builder never ahead of the
memories it reads, the walker's node inside the tree in use). An error names the
checkpoint file and the field, such as ``memories.tree.version``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from triune._checks import is_number, is_whole
from triune._extras import require
from triune._files import parse_json, read_text
from triune._limits import brief, clip
from triune.errors import FileFormatError
from triune.glas._tree import SolutionTree

FORMAT = "triune-glas-checkpoint"
VERSION = 1
MEMORIES = ("stimulus", "reward", "action", "sequence", "tree")
RNG_LIMIT = 2**128
"""The largest integer a checkpoint may hold: a PCG64 generator's state is 128 bits."""

_INT = {"type": "integer"}
_COUNT = {"type": "integer", "minimum": 0}
_NUMBER = {"type": "number"}
_CODE_OR_NONE = {"type": ["integer", "null"], "minimum": 0}


def _object(properties: Mapping[str, Any], optional: Sequence[str] = ()) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": dict(properties),
        "required": [k for k in properties if k not in optional],
        "additionalProperties": False,
    }


_RNG = _object(
    {
        "bit_generator": {"const": "PCG64"},
        "state": _object({"state": _COUNT, "inc": _COUNT}),
        "has_uint32": {"enum": [0, 1]},
        "uinteger": _COUNT,
    }
)
_TREE = {"type": "object"}  # checked by SolutionTree.from_json
_ITERATION = _object(
    {
        "iteration": {"type": "integer", "minimum": 1},
        "events": _COUNT,
        "normalized_fitness": _NUMBER,
        "fitness": _NUMBER,
        "nodes": {"type": "integer", "minimum": 1},
        "exploration": {"type": "number", "minimum": 0, "maximum": 1},
        "accuracy": {"type": ["number", "null"], "minimum": 0, "maximum": 1},
        "target_accuracy": {"type": ["number", "null"], "minimum": 0, "maximum": 1},
        "seconds": {"type": "number", "minimum": 0},
        "tree": _TREE,
    }
)
_LOG_ENTRY = _object(
    {
        "stimulus": _COUNT,
        "action": _COUNT,
        "greedy": _CODE_OR_NONE,
        "reward": _NUMBER,
        "info": {"type": "object"},
    }
)
_MEMORY = _object({"info": {}, "evaluation": _NUMBER, "version": _COUNT, "timestamp": _NUMBER})
_UNIT = {"type": "number", "minimum": 0, "maximum": 1}
SCHEMA: dict[str, Any] = _object(
    {
        "format": {"const": FORMAT},
        "version": {"const": VERSION},
        "env_id": {"type": ["string", "null"]},
        "env_kwargs": {"type": "object"},
        "config": _object(
            {
                "seed": _COUNT,
                "every": {"type": "integer", "minimum": 1},
                "exploration": _object({"start": _UNIT, "decay": _UNIT, "floor": _UNIT}),
                "evaluation_stimuli": {"type": "integer", "minimum": 1},
                "first_nodes": {
                    "type": "array",
                    "items": {"type": "integer", "minimum": 1},
                    "minItems": 1,
                },
            }
        ),
        "mind_step": _COUNT,
        "link": _object(
            {
                "env": {},
                "np_random": _RNG,
                "started": {"type": "boolean"},
                "pending": {
                    "oneOf": [
                        {"type": "null"},
                        {
                            "type": "array",
                            "prefixItems": [_COUNT, _NUMBER],
                            "items": False,
                            "minItems": 2,
                        },
                    ]
                },
                "observation": _CODE_OR_NONE,
                "steps": _COUNT,
                "log": {"type": "array", "items": _LOG_ENTRY},
            }
        ),
        "memories": _object({name: _MEMORY for name in MEMORIES}),
        "selector": _object(
            {
                "rng": _RNG,
                "history": {"type": "array", "items": _COUNT},
                "trees_seen": _COUNT,
                "stimuli_seen": _COUNT,
                "last_greedy": _CODE_OR_NONE,
                "node": _COUNT,
            }
        ),
        "builder": _object(
            {
                "seen": _object({"stimulus": _COUNT, "action": _COUNT, "reward": _COUNT}),
                "pending_stimulus": _CODE_OR_NONE,
                "pending_action": _CODE_OR_NONE,
            }
        ),
        "learner": _object(
            {
                "rng": _RNG,
                "learned_at": _COUNT,
                "previous": {"oneOf": [{"type": "null"}, _TREE]},
                "iterations": {"type": "array", "items": _ITERATION},
            }
        ),
        "actuator_sent": _COUNT,
    }
)
"""The JSON Schema (draft 2020-12) of a checkpoint."""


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
    if data.get("version") != VERSION:
        raise FileFormatError(
            f"{path}: checkpoint format version {brief(data.get('version'))} is not known "
            f"(this triune reads version {VERSION})"
        )
    validator = jsonschema.Draft202012Validator(SCHEMA)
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

    def fail(where: str, problem: str) -> FileFormatError:
        return FileFormatError(f"{path}: {where}: {problem}")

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
    tree = _tree(None if held is None else held["tree"], path, "memories.tree.info.tree", limits)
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
    _tree(learner["previous"], path, "learner.previous", limits)
    for i, iteration in enumerate(learner["iterations"]):
        _tree(iteration["tree"], path, f"learner.iterations[{i}].tree", limits)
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
