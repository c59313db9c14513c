"""Checking a network file: every error at once, then what is likely a mistake.

Loading a file stops at its first error; :func:`check_network` reads it part by part with
the same rules, so that every error shows, and when the file loads it warns of what is
legal but probably wrong: a goal or precondition that nothing can make true, a behavior that
can never become executable, a proposition named only once (a typo?), a behavior with no
effects, a protected goal nothing threatens.
"""

from __future__ import annotations

import difflib
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from triune.bn._behavior import Behavior
from triune.bn._files import TOP_KEYS, parse_network, read_network_data
from triune.bn._scenario import GOAL_KEYS, Scenario
from triune.bn._truth import NEGATION, literal, truth_of
from triune.errors import FileFormatError

CONTEXT_KEYS = ("mode", "resources")
"""Top-level fields the other parts are read with (in this order)."""

MOST_NAMES_COMPARED = 2_000
"""Above this many propositions, a name used once is not compared with all the others."""


@dataclass(frozen=True)
class NetworkWarning:
    """Something legal in a network that is likely a mistake.

    Attributes:
        kind: ``unreachable`` (a goal or precondition nothing makes true), ``never_executable``
            (a behavior whose preconditions can never all hold), ``named_once`` (a
            proposition that appears once in the whole file), ``no_effects`` (a behavior
            that adds and deletes nothing) or ``unthreatened`` (a protected goal no
            behavior deletes).
        subject: The proposition or behavior it is about.
        message: One line, for people.
    """

    kind: str
    subject: str
    message: str

    def to_json(self) -> dict[str, str]:
        """The warning as JSON data."""
        return {"kind": self.kind, "subject": self.subject, "message": self.message}


@dataclass(frozen=True)
class NetworkCheck:
    """What :func:`check_network` found.

    Attributes:
        source: The file checked.
        errors: Every error, one line each (a file with errors does not load).
        warnings: What is likely a mistake (only when the file has no errors).
    """

    source: str
    errors: tuple[str, ...]
    warnings: tuple[NetworkWarning, ...]

    def to_json(self) -> dict[str, Any]:
        """The report as JSON data (what ``triune bn check --json`` prints)."""
        return {
            "file": self.source,
            "errors": list(self.errors),
            "warnings": [w.to_json() for w in self.warnings],
        }


def check_network(path: str | Path) -> NetworkCheck:
    """Check the network file at ``path``: every error, or (if it loads) every warning.

    A file that cannot be read or parsed as YAML or JSON gives that one error.
    """
    source = str(path)
    try:
        data = read_network_data(path)
    except FileFormatError as exc:
        return NetworkCheck(source, (str(exc),), ())
    errors = _errors(data, source)
    if errors:
        return NetworkCheck(source, tuple(errors), ())
    return NetworkCheck(source, (), tuple(network_warnings(parse_network(data, source), data)))


def _errors(data: Any, source: str) -> list[str]:
    """Every error in ``data``: each part parsed alone by the loader's own rules."""
    if not isinstance(data, Mapping):
        return [str(_message(data, source))]
    found: list[str | None] = [
        _message({key: data[key], "behaviors": []}, source) for key in data if key not in TOP_KEYS
    ]
    context: dict[str, Any] = {}  # what every part is read with: the mode, the resources
    for key in CONTEXT_KEYS:
        if key in data:
            problem = _message({**context, key: data[key], "behaviors": []}, source)
            found.append(problem)
            if problem is None:
                context[key] = data[key]
    behaviors = data.get("behaviors")
    if not isinstance(behaviors, list):
        found.append(_message({k: v for k, v in data.items() if k == "behaviors"}, source))
    else:
        first: dict[str, int] = {}
        for i, entry in enumerate(behaviors):
            found.extend(_entry_errors(context, entry, i, source))
            name = entry.get("name") if isinstance(entry, Mapping) else None
            if isinstance(name, str) and first.setdefault(name, i) != i:
                found.append(
                    f"{source}: behaviors[{i}] ({name}): duplicate behavior name "
                    f"{name!r} (first at behaviors[{first[name]}])"
                )
    for key in ("version", "name", "description", "parameters", "state", "goals"):
        if key in data:
            found.extend(_section_errors(context, key, data[key], source))
    timeline = data.get("timeline", [])
    if not isinstance(timeline, list):
        found.append(_message({**context, "timeline": timeline, "behaviors": []}, source))
    else:
        for i, event in enumerate(timeline):
            part = {**context, "timeline": [event], "behaviors": []}
            found.append(_message(part, source, i, "timeline"))
    errors = [e for e in found if e is not None]
    if not errors:  # every part loads alone: whatever ties them together is checked whole
        whole = _message(data, source)
        errors = [whole] if whole is not None else []
    return errors


FIELD_BY_FIELD = frozenset({"parameters"})
"""The sections whose every field is checked alone, so that each field's error is listed."""


def _alone_then_whole(
    parts: list[Any], whole: Any, source: str, index: int, listed: str
) -> list[str | None]:
    """The errors of each of ``parts`` parsed alone; if there are none, those of ``whole``."""
    alone = [_message(part, source, index, listed) for part in parts]
    return alone if any(alone) else [_message(whole, source, index, listed)]


def _section_errors(context: dict[str, Any], key: str, value: Any, source: str) -> list[str | None]:
    """A top-level section's errors (field by field for :data:`FIELD_BY_FIELD`)."""
    whole = {**context, key: value, "behaviors": []}
    if key not in FIELD_BY_FIELD or not isinstance(value, Mapping):
        return [_message(whole, source)]
    parts = [{**context, key: {field: item}, "behaviors": []} for field, item in value.items()]
    return _alone_then_whole(parts, whole, source, 0, "")


def _entry_errors(context: dict[str, Any], entry: Any, index: int, source: str) -> list[str | None]:
    """A behavior's errors: each field alone (beside its name), then, if none, the whole entry."""
    whole = {**context, "behaviors": [entry]}
    if not isinstance(entry, Mapping) or not isinstance(entry.get("name"), str):
        return [_message(whole, source, index, "behaviors")]
    name = entry["name"]
    parts = [
        {**context, "behaviors": [{"name": name, field: item}]}
        for field, item in entry.items()
        if field != "name"
    ]
    return _alone_then_whole(parts, whole, source, index, "behaviors")


def _message(part: Any, source: str, index: int = 0, listed: str = "") -> str | None:
    """The loader's error for ``part`` alone (``None`` when it loads), its index put back."""
    try:
        parse_network(part, source)
    except FileFormatError as exc:
        text = str(exc)
        return text.replace(f"{listed}[0]", f"{listed}[{index}]", 1) if listed else text
    return None


def network_warnings(scenario: Scenario, data: Any = None) -> list[NetworkWarning]:
    """What is likely a mistake in a network that loads (``data``: the file's contents)."""
    network = scenario.network
    behaviors = network.behaviors
    goals = network.goals
    negations = network.mode.syntax.negations
    initial = set(network.state)
    for event in scenario.timeline:
        initial |= set(event.set)
    makes = [_made_true(b, negations) for b in behaviors]
    if negations:  # "not p" holds at the start unless p is wholly true
        named = _mentions(scenario, None)
        initial |= {n for n in named if literal(n)[1] and truth_of(n, network.truth) > 0}
    added = {p for made in makes for p in made}
    deleted = {p for b in behaviors for p in b.delete}
    goal_names = goals.permanent | goals.once_only | goals.protected
    for event in scenario.timeline:
        for names in event.goals.values():
            goal_names |= set(names)
    found: list[NetworkWarning] = []
    needed = {p for b in behaviors for p in b.preconditions} | goal_names
    for p in sorted(needed - added - initial):
        what = "a goal" if p in goal_names else "a precondition"
        found.append(
            NetworkWarning(
                "unreachable",
                p,
                f"{p}: {what} that no behavior adds and that is not true at the start",
            )
        )
    reachable = _reachable(behaviors, makes, initial)
    for b in behaviors:
        missing = sorted(set(b.preconditions) - reachable)
        if missing:
            found.append(
                NetworkWarning(
                    "never_executable",
                    b.name,
                    f"{b.name}: can never become executable: nothing makes {', '.join(missing)} "
                    "true",
                )
            )
    for b in behaviors:
        if not b.add and not b.delete:
            found.append(
                NetworkWarning("no_effects", b.name, f"{b.name}: adds nothing and deletes nothing")
            )
    for p in sorted(goals.protected - deleted):
        found.append(
            NetworkWarning(
                "unthreatened",
                p,
                f"{p}: a protected goal that no behavior deletes (protecting it does nothing)",
            )
        )
    used = {r for b in behaviors for r, _ in b.uses}
    for r in network.resources:
        if r not in used:
            found.append(
                NetworkWarning("unused_resource", r, f"{r}: a resource that no behavior uses")
            )
    counts = _mentions(scenario, data)
    if negations:  # "not p" names p
        merged: Counter[str] = Counter()
        for name, times in counts.items():
            merged[literal(name)[0]] += times
        counts = merged
    for p in sorted(name for name, n in counts.items() if n == 1):
        hint = ""
        if len(counts) <= MOST_NAMES_COMPARED:  # each against all: a bound keeps it quick
            others = {name.lower(): name for name in counts if name != p}  # case aside
            close = difflib.get_close_matches(p.lower(), list(others), n=1, cutoff=0.5)
            hint = f": did you mean {others[close[0]]}?" if close else ""
        found.append(
            NetworkWarning(
                "named_once", p, f"{p}: named only once in the whole file (a typo?){hint}"
            )
        )
    return found


def _made_true(b: Behavior, negations: bool) -> list[str]:
    """What a behavior makes true: its adds, and with negations ``"not p"`` for each delete p."""
    if not negations:
        return list(b.add)
    return [*b.add, *(NEGATION + p if not literal(p)[1] else literal(p)[0] for p in b.delete)]


def _reachable(
    behaviors: Sequence[Behavior], makes: Sequence[Sequence[str]], initial: set[str]
) -> set[str]:
    """Every proposition that could ever be true, deletes aside, from ``initial``.

    A behavior whose preconditions are all reachable makes ``makes`` true; each proposition is
    taken up once, and each behavior counts down its missing preconditions (linear in the
    links, for networks of any size).
    """
    waiting: dict[str, list[int]] = {}
    missing = []
    for i, b in enumerate(behaviors):
        needs = set(b.preconditions)
        missing.append(len(needs))
        for p in needs:
            waiting.setdefault(p, []).append(i)
    reachable: set[str] = set()
    todo = list(initial)
    todo.extend(p for made, n in zip(makes, missing, strict=True) if n == 0 for p in made)
    while todo:
        p = todo.pop()
        if p in reachable:
            continue
        reachable.add(p)
        for i in waiting.get(p, ()):
            missing[i] -= 1
            if missing[i] == 0:
                todo.extend(makes[i])
    return reachable


def _mentions(scenario: Scenario, data: Any) -> Counter[str]:
    """How often each proposition is named in the file (or, without it, in the network)."""
    counts: Counter[str] = Counter()
    network = scenario.network
    for b in network.behaviors:
        for field in ("preconditions", "soft_preconditions", "add", "delete"):
            counts.update(getattr(b, field))
    counts.update(network.state)
    counts.update(network.goals.relevance.values())
    if isinstance(data, Mapping):  # the goals as the file names them (a goal may repeat)
        goals = data.get("goals") or {}
        for key in GOAL_KEYS:
            counts.update(goals.get(key, []))
    else:
        counts.update(network.goals.permanent | network.goals.once_only | network.goals.protected)
    for event in scenario.timeline:
        counts.update(event.set)
        counts.update(event.unset)
        counts.update(event.remove_goals)
        for names in event.goals.values():
            counts.update(names)
    return counts
