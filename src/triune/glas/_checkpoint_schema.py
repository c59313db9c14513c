"""The JSON Schemas of the on-line agent's checkpoints: version 1, and version 2 (the mind's state).

Version 1 listed each codelet's state by hand; version 2 holds the environment link and the
mind's own state (``Mind.state()``), in which each codelet keeps what it declares.

Every number has an upper bound: the generators' states :data:`RNG_LIMIT`, counts
:data:`MAX_COUNT`, and what sets the work of learning its own (``every`` :data:`MAX_EVERY`,
``evaluation_stimuli`` :data:`MAX_EVALUATION_STIMULI`, ``first_nodes`` at most
:data:`~triune.glas._learn.MAX_NODES` of them, each at most that); lists are bounded by the
file's size (at most 64 MiB).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from triune.glas._learn import MAX_NODES
from triune.glas._profile import PROFILE_NAMES, RULES

FORMAT = "triune-glas-checkpoint"
VERSIONS = (1, 2)
MEMORIES = ("stimulus", "reward", "action", "sequence", "tree")
TREE_TAG = "triune.glas.solution_tree"
RNG_LIMIT = 2**128
"""The largest integer a checkpoint may hold: a PCG64 generator's state is 128 bits."""
MAX_COUNT = 2**63 - 1
"""The largest count (steps, events, versions, seeds) a checkpoint may hold."""
MAX_EVERY = 1_000_000
"""The most new events a learning iteration may wait for (``every``)."""
MAX_EVALUATION_STIMULI = 1_000_000
"""The longest stream the greedy accuracy may be measured on (``evaluation_stimuli``)."""

_INT = {"type": "integer", "minimum": -MAX_COUNT, "maximum": MAX_COUNT}
_COUNT = {"type": "integer", "minimum": 0, "maximum": MAX_COUNT}
_STATE = {"type": "integer", "minimum": 0, "maximum": RNG_LIMIT}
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
        "state": _object({"state": _STATE, "inc": _STATE}),
        "has_uint32": {"enum": [0, 1]},
        "uinteger": _COUNT,
    }
)
_TREE = {"type": "object"}  # checked by SolutionTree.from_json
_PROFILE = {
    "type": ["string", "object"],
    "if": {"type": "string"},
    "then": {"enum": list(PROFILE_NAMES)},  # checkpoints that name a shipped profile
    "else": _object(
        {
            "name": {"type": "string", "minLength": 1},
            **{key: {"enum": [m.value for m in kind]} for key, kind in RULES.items()},
        }
    ),
}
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
SCHEMA_V1: dict[str, Any] = _object(
    {
        "format": {"const": FORMAT},
        "version": {"const": 1},
        "env_id": {"type": ["string", "null"]},
        "env_kwargs": {"type": "object"},
        "config": _object(
            {
                "seed": _COUNT,
                "every": {"type": "integer", "minimum": 1, "maximum": MAX_EVERY},
                "exploration": _object({"start": _UNIT, "decay": _UNIT, "floor": _UNIT}),
                "evaluation_stimuli": {
                    "type": "integer",
                    "minimum": 1,
                    "maximum": MAX_EVALUATION_STIMULI,
                },
                "first_nodes": {
                    "type": "array",
                    "items": {"type": "integer", "minimum": 1, "maximum": MAX_NODES},
                    "minItems": 1,
                    "maxItems": MAX_NODES,
                },
                "profile": _PROFILE,
            },
            optional=("profile",),  # checkpoints from before the resetting walk: published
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
"""The JSON Schema (draft 2020-12) of a checkpoint of version 1 (before minds saved themselves)."""

_SELECTOR = _object(
    {
        "history": {"type": "array", "items": _COUNT},
        "trees_seen": _COUNT,
        "stimuli_seen": _COUNT,
        "last_greedy": _CODE_OR_NONE,
        "node": _COUNT,
    }
)
_BUILDER = SCHEMA_V1["properties"]["builder"]
_LEARNER = _object(
    {
        "learned_at": _COUNT,
        "previous": {"oneOf": [{"type": "null"}, _TREE]},
        "iterations": {"type": "array", "items": _ITERATION},
    }
)
_INFOS: dict[str, Any] = {
    "stimulus": _CODE_OR_NONE,
    "action": _CODE_OR_NONE,
    "reward": {"type": ["number", "null"]},
    "sequence": {
        "type": "array",
        "items": _object({"$tuple": {"type": "array", "minItems": 3, "maxItems": 3}}),
    },
    "tree": {"oneOf": [{"type": "null"}, _object({"$type": {"const": TREE_TAG}, "json": _TREE})]},
}


def _codelet(own: dict[str, Any]) -> dict[str, Any]:
    return _object(
        {
            "activation": _UNIT,
            "threshold": _UNIT,
            "proc_count": _COUNT,
            "error_count": _COUNT,
            "rng": _RNG,
            "state": own,
        }
    )


SCHEMA_V2: dict[str, Any] = _object(
    {
        **{
            k: v
            for k, v in SCHEMA_V1["properties"].items()
            if k in ("format", "env_id", "env_kwargs", "config", "link")
        },
        "version": {"const": 2},
        "mind": _object(
            {
                "format": {"const": "triune-mind-state"},
                "version": {"const": 1},
                "seed": {"type": ["integer", "null"], "minimum": 0, "maximum": MAX_COUNT},
                "step": _COUNT,
                "memories": _object(
                    {
                        name: _object(
                            {
                                "kind": {"const": "object"},
                                "info": _INFOS[name],
                                "evaluation": _NUMBER,
                                "version": _COUNT,
                                "timestamp": _NUMBER,
                            }
                        )
                        for name in MEMORIES
                    }
                ),
                "codelets": _object(
                    {
                        "sensor": _codelet(_object({})),
                        "action_selection": _codelet(_SELECTOR),
                        "actuator": _codelet(_object({"sent": _COUNT})),
                        "sequence_builder": _codelet(_BUILDER),
                        "learner": _codelet(_LEARNER),
                    }
                ),
            }
        ),
    }
)
"""The JSON Schema (draft 2020-12) of a checkpoint of version 2."""
