"""Behavior network files (YAML or JSON) and the scenarios they describe.

A file holds a network, its initial world state and goals, and optionally a
timeline of changes::

    name: explorer                     # optional
    description: Table 4.2             # optional
    mode: spbn                         # optional: spbn (the default), maes, extended or cst
    parameters: {phi: 0.1, gamma: 0.01, delta: 0.02, pi: 0.5, theta: 1.0}
    behaviors:
      - {name: EAT, preconditions: [foundFood], soft_preconditions: [hungry],
         add: [not_hungry], delete: [hungry]}
    state: [foundFood]
    goals: {permanent: [exploring, not_hungry], once_only: [], protected: []}
    timeline:                          # applied before the step of that index (from 0)
      - {step: 20, set: [hungry], unset: [not_hungry]}
      - {step: 30, goals: {once_only: [rested]}, remove_goals: [exploring]}

Every field but ``behaviors`` is optional. A file is checked whole before
anything is built: an error names the file, the entry and the field, and
nothing is half-loaded.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from triune._checks import is_number, is_whole
from triune._files import parse_json, parse_yaml, read_text, write_whole
from triune._limits import brief, clip, value_kind
from triune.bn._behavior import Behavior, resource_amounts
from triune.bn._file_fields import FieldChecks, after_field, is_name
from triune.bn._goals import Goals
from triune.bn._modes import NetworkMode, modes, network_mode
from triune.bn._network import BehaviorNetwork
from triune.bn._parameters import Parameters
from triune.bn._scenario import (
    GOAL_KEYS,
    GOAL_WEIGHTS,
    MAX_DELAY,
    Effect,
    Scenario,
    TimelineEvent,
)
from triune.errors import FileFormatError, ValidationError

TOP_KEYS = (
    "version",
    "name",
    "description",
    "mode",
    "parameters",
    "resources",
    "behaviors",
    "state",
    "goals",
    "timeline",
)
BEHAVIOR_KEYS = (
    "name",
    "preconditions",
    "soft_preconditions",
    "add",
    "delete",
    "uses",
    "description",
    "world",
)
WORLD_KEYS = ("success", "delay")
FILE_VERSION = 1
"""The version of the network file format this triune writes and reads."""
EVENT_KEYS = ("step", "set", "unset", "goals", "remove_goals")


def load_network(path: str | Path) -> Scenario:
    """Load a network file (``.yaml``, ``.yml`` or ``.json``).

    Raises:
        FileFormatError: the file cannot be read or parsed, or does not follow
            the format; the message names the file, the entry and the field.
    """
    return parse_network(read_network_data(path), str(path))


def read_network_data(path: str | Path) -> Any:
    """A network file's contents, parsed but not yet checked (:func:`parse_network` checks).

    A recording keeps them, so that the file can be run again without the file.

    Raises:
        FileFormatError: the file cannot be read or parsed; the message names it.
    """
    source = str(path)
    suffix = Path(path).suffix.lower()
    if suffix not in (".json", ".yaml", ".yml"):
        raise FileFormatError(
            f"{source}: unknown kind of file {suffix or '(no suffix)'!r}; use .yaml, .yml or .json"
        )
    return _parse(read_text(path), suffix, source)


def _parse(text: str, suffix: str, source: str) -> Any:
    return parse_json(text, source) if suffix == ".json" else parse_yaml(text, source)


def parse_network(data: Any, source: str = "<network>") -> Scenario:
    """Build a scenario from already parsed file data (see the module's documentation).

    Raises:
        FileFormatError: the data does not follow the format.
    """
    fail = FieldChecks(source)
    top = fail.mapping(data, "the file", TOP_KEYS)
    _version(fail, top.get("version", FILE_VERSION))
    if "behaviors" not in top:
        raise fail.error("the file", "has no 'behaviors' list")
    name = fail.optional_text(top.get("name"), "name")
    description = fail.optional_text(top.get("description"), "description")
    fail.mode = _mode(fail, top.get("mode", "spbn"))
    parameters = _parameters(fail, top.get("parameters", {}))
    resources = _resources(fail, top.get("resources", {}))
    behaviors = _behaviors(fail, top["behaviors"], resources)
    effects = _effects(fail, top["behaviors"])
    state = fail.truth(top.get("state", []), "state")
    goals = _goals(fail, top.get("goals", {}), "goals")
    timeline = _timeline(fail, top.get("timeline", []))
    network = BehaviorNetwork(behaviors, parameters, state=state, goals=goals, resources=resources)
    return Scenario(
        network, timeline, name=name, description=description, source=source, effects=effects
    )


def _version(fail: FieldChecks, value: Any) -> None:
    if not is_whole(value) or value < 1:
        raise fail.error("field 'version'", f"must be a whole number >= 1, got {value_kind(value)}")
    if value > FILE_VERSION:
        raise fail.error(
            "field 'version'",
            f"network file version {value} is newer than this triune reads ({FILE_VERSION}); "
            "upgrade triune to read it",
        )


def _mode(fail: FieldChecks, value: Any) -> NetworkMode:
    known = modes()
    if not isinstance(value, str) or value not in known:
        raise fail.error(
            "field 'mode'", f"must be one of {', '.join(known)}, got {value_kind(value)}"
        )
    return network_mode(value)


def _resources(fail: FieldChecks, value: Any) -> dict[str, int]:
    if value and not fail.mode.syntax.resources:
        raise fail.error("field 'resources'", f"is {fail.only('resources')}")
    try:
        return resource_amounts(value, "the file", "resources")
    except ValidationError as exc:
        raise fail.error("field 'resources'", after_field(exc)) from None


def _effects(fail: FieldChecks, entries: list[Any]) -> dict[str, Effect]:
    """What the world does when each behavior runs, for those whose entry says (``world``)."""
    effects = {}
    for i, entry in enumerate(entries):
        if "world" not in entry:
            continue
        where = f"behaviors[{i}] ({clip(entry['name'])}): field 'world'"
        raw = fail.mapping(entry["world"], where, WORLD_KEYS)
        success = raw.get("success", 1.0)
        if not is_number(success) or not 0.0 <= success <= 1.0:
            problem = f"'success' must be a probability in [0, 1], got {value_kind(success)}"
            raise fail.error(where, problem)
        delay = raw.get("delay", 0)
        if not is_whole(delay) or not 0 <= delay <= MAX_DELAY:
            problem = f"'delay' must be whole steps from 0 to {MAX_DELAY}, got {value_kind(delay)}"
            raise fail.error(where, problem)
        effects[entry["name"]] = Effect(float(success), int(delay))
    return effects


SOFT_FALSE = (
    "parameters: field 'soft': false is Maes' network, now a mode of its own; write "
    "'mode: maes' instead (soft will not be read after the next release)"
)


def _parameters(fail: FieldChecks, value: Any) -> Parameters:
    raw = fail.mapping(value, "parameters", (*fail.mode.syntax.parameters, "soft"))
    for key, item in raw.items():
        if key == "soft":
            if not isinstance(item, bool):
                raise fail.error(
                    "parameters: field 'soft'", f"must be true or false, got {value_kind(item)}"
                )
        elif not is_number(item):
            raise fail.error(
                f"parameters: field {key!r}", f"must be a number, got {value_kind(item)}"
            )
    mode = fail.mode
    if raw.pop("soft", True) is False:
        if mode.soft_preconditions and mode is not network_mode("spbn"):
            raise fail.error(
                "parameters: field 'soft'", f"false is Maes' network, not one of mode {mode.name}"
            )
        warnings.warn(f"{fail.source}: {SOFT_FALSE}", FutureWarning, stacklevel=4)
        mode = network_mode("maes")
    try:
        return Parameters.for_mode(mode, **raw)
    except ValidationError as exc:
        raise fail.error("parameters", str(exc).removeprefix("parameters: ")) from None


def _behaviors(fail: FieldChecks, value: Any, resources: Mapping[str, int]) -> list[Behavior]:
    if not isinstance(value, list):
        raise fail.error("behaviors", f"must be a list, got {value_kind(value)}")
    out: list[Behavior] = []
    first_at: dict[str, int] = {}
    for i, entry in enumerate(value):
        where = f"behaviors[{i}]"
        if (
            isinstance(entry, Mapping)
            and isinstance(entry.get("name"), str)
            and entry["name"].strip()
        ):
            where = f"behaviors[{i}] ({clip(entry['name'])})"
        raw = fail.mapping(entry, where, BEHAVIOR_KEYS)
        name = raw.get("name")
        if not isinstance(name, str) or not name.strip():
            raise fail.error(
                where, f"field 'name' must be a non-empty text, got {value_kind(name)}"
            )
        if name in first_at:
            raise fail.error(
                where,
                f"duplicate behavior name {brief(name)} (first at behaviors[{first_at[name]}])",
            )
        first_at[name] = i
        lists: dict[str, Any] = {
            key: fail.names(raw.get(key, []), f"{where}: field {key!r}")
            for key in ("preconditions", "soft_preconditions")
        }
        for key in ("add", "delete"):
            field = f"{where}: field {key!r}"
            lists[key] = fail.weighted(raw.get(key, []), field, "expectations", "the expectation")
        uses = _uses(fail, raw.get("uses"), f"{where}: field 'uses'", resources)
        fail.optional_text(raw.get("description"), f"{where}: field 'description'")
        try:
            out.append(Behavior(name, **lists, uses=uses))
        except ValidationError as exc:
            raise fail.error(where, str(exc).removeprefix(f"behavior {name!r}: ")) from None
    return out


def _uses(
    fail: FieldChecks, value: Any, where: str, resources: Mapping[str, int]
) -> dict[str, int] | None:
    if value is None:
        return None
    if not fail.mode.syntax.resources:
        raise fail.error(where, f"is {fail.only('resources')}")
    try:
        uses = resource_amounts(value, "behavior", "uses")
    except ValidationError as exc:
        raise fail.error(where, after_field(exc)) from None
    for resource, amount in uses.items():
        if resource not in resources:
            known = ", ".join(resources) or "none"
            problem = f"names the resource {brief(resource)}, which 'resources' does not declare"
            raise fail.error(where, f"{problem} (declared: {known})")
        if amount > resources[resource]:
            problem = f"needs {amount} of {brief(resource)}; the network has {resources[resource]}"
            raise fail.error(where, f"{problem}, so it could never run")
    return uses


GOAL_WEIGHT_VALUES: dict[str, tuple[Callable[[Any], bool], str]] = {
    "importance": (lambda item: is_number(item) and item >= 0, "a number >= 0"),
    "relevance": (is_name, "a proposition name"),
}
"""What each of a goal's weights must be, and how a message says it."""


def _goals(fail: FieldChecks, value: Any, where: str, *, weighted: bool = True) -> Goals:
    raw = fail.mapping(value, where, (*GOAL_KEYS, *GOAL_WEIGHTS) if weighted else GOAL_KEYS)
    lists: dict[str, Any] = {
        key: fail.names(raw.get(key, []), f"{where}: field {key!r}") for key in GOAL_KEYS
    }
    named = {p for names in lists.values() for p in names}
    weights: dict[str, Any] = {}
    for key, (fits, wanted) in GOAL_WEIGHT_VALUES.items():
        if key not in raw:
            continue
        field = f"{where}: field {key!r}"
        if not fail.mode.syntax.goal_strengths:
            raise fail.error(field, f"is {fail.only('goal_strengths')}")
        entries = fail.mapping(raw[key], field, sorted(named))
        for goal, item in entries.items():
            if not fits(item):
                raise fail.error(field, f"{brief(goal)} must be {wanted}, got {value_kind(item)}")
        weights[key] = entries
    try:
        return Goals(**lists, **weights)
    except ValidationError as exc:
        raise fail.error(where, str(exc).removeprefix("goals: ")) from None


def _timeline(fail: FieldChecks, value: Any) -> list[TimelineEvent]:
    if not isinstance(value, list):
        raise fail.error("timeline", f"must be a list of events, got {value_kind(value)}")
    events = []
    for i, entry in enumerate(value):
        where = f"timeline[{i}]"
        raw = fail.mapping(entry, where, EVENT_KEYS)
        step = raw.get("step")
        if not is_whole(step) or step < 0:
            raise fail.error(where, f"field 'step' must be an integer >= 0, got {value_kind(step)}")
        goals = _goals(fail, raw.get("goals", {}), f"{where}: field 'goals'", weighted=False)
        changed = fail.truth(raw.get("set", []), f"{where}: field 'set'")
        events.append(
            TimelineEvent(
                step=step,
                set=tuple(changed),
                truth=dict(changed) if isinstance(changed, dict) else {},
                unset=tuple(fail.names(raw.get("unset", []), f"{where}: field 'unset'")),
                goals={k: tuple(sorted(getattr(goals, k))) for k in GOAL_KEYS if getattr(goals, k)},
                remove_goals=tuple(
                    fail.names(raw.get("remove_goals", []), f"{where}: field 'remove_goals'")
                ),
            )
        )
    return events


def save_network(scenario: Scenario, path: str | Path) -> None:
    """Write ``scenario`` to ``path`` (YAML or JSON by suffix), whole or not at all."""
    file = Path(path)
    suffix = file.suffix.lower()
    data = scenario.to_json()
    if suffix == ".json":
        text = json.dumps(data, indent=2) + "\n"
    elif suffix in (".yaml", ".yml"):
        import yaml

        text = yaml.safe_dump(data, sort_keys=False)
    else:
        raise FileFormatError(f"{path}: unknown kind of file {suffix!r}; use .yaml, .yml or .json")
    write_whole(file, text)
