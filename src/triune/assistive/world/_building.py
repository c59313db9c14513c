"""Buildings: rooms, their points of interest, and the links between them (thesis section 4.4)."""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from triune._checks import is_number, is_whole
from triune._files import parse_json, read_text
from triune._limits import brief, clip
from triune.errors import FileFormatError, ValidationError

ROOM_KEYS = ("name", "floor", "pois", "description")
LINK_KEYS = ("between", "cost")
TOP_KEYS = ("name", "description", "rooms", "links")
MAX_COST = 1e9
"""The largest cost a link may have (so that the sum along any path stays exact enough)."""


@dataclass(frozen=True)
class Room:
    """A place: its name, its floor, and the actions its points of interest offer."""

    name: str
    floor: int | None = None
    pois: tuple[str, ...] = ()


@dataclass(frozen=True)
class Building:
    """A connected set of rooms with undirected, weighted links.

    Attributes:
        name: What the building is.
        rooms: The rooms, in file order.
        links: ``(room, room, cost)`` triples, in file order.
    """

    name: str
    rooms: tuple[Room, ...]
    links: tuple[tuple[str, str, float], ...]

    def __post_init__(self) -> None:
        known = {r.name for r in self.rooms}
        for a, b, cost in self.links:
            if a not in known or b not in known:
                raise ValidationError(f"building: link {a}–{b} names a room that does not exist")
            if cost < 0:
                raise ValidationError(f"building: link {a}–{b} has a negative cost {cost}")

    def room(self, name: str) -> Room:
        """The room called ``name``.

        Raises:
            ValidationError: there is none; the message lists the rooms.
        """
        for r in self.rooms:
            if r.name == name:
                return r
        raise ValidationError(
            f"there is no room {name!r}; rooms: {', '.join(r.name for r in self.rooms)}"
        )

    @property
    def room_names(self) -> tuple[str, ...]:
        """The rooms' names, in file order."""
        return tuple(r.name for r in self.rooms)

    def neighbors(self, name: str) -> list[str]:
        """The rooms linked to ``name``, in link order."""
        self.room(name)
        out = []
        for a, b, _ in self.links:
            if a == name:
                out.append(b)
            elif b == name:
                out.append(a)
        return out

    def actions(self) -> list[str]:
        """Every action some room offers, in order of first appearance."""
        return list(dict.fromkeys(p for r in self.rooms for p in r.pois))

    def rooms_offering(self, action: str) -> list[str]:
        """The rooms with a point of interest for ``action``."""
        return [r.name for r in self.rooms if action in r.pois]

    def distances(self, start: str) -> tuple[dict[str, float], dict[str, str]]:
        """Uniform-cost search from ``start``: the cost to every room and each room's predecessor.

        Ties are broken by the rooms' order in the file, so paths are deterministic.
        """
        self.room(start)
        order = {name: i for i, name in enumerate(self.room_names)}
        cost = {start: 0.0}
        came: dict[str, str] = {}
        frontier = [(0.0, order[start], start)]
        done: set[str] = set()
        while frontier:
            here_cost, _, here = heapq.heappop(frontier)
            if here in done:
                continue
            done.add(here)
            for a, b, step in self.links:
                if here not in (a, b):
                    continue
                there = b if a == here else a
                new = here_cost + step
                if there not in cost or new < cost[there]:
                    cost[there] = new
                    came[there] = here
                    heapq.heappush(frontier, (new, order[there], there))
        return cost, came

    def path(self, start: str, goal: str) -> list[str]:
        """The cheapest path from ``start`` to ``goal``, both included."""
        self.room(goal)
        _, came = self.distances(start)
        path = [goal]
        while path[-1] != start:
            path.append(came[path[-1]])
        return path[::-1]

    def nearest_offering(self, start: str, actions: Iterable[str]) -> str | None:
        """The cheapest room from ``start`` offering one of ``actions``; ``None`` if none does."""
        wanted = set(actions)
        cost, _ = self.distances(start)
        order = {name: i for i, name in enumerate(self.room_names)}
        offering = [r.name for r in self.rooms if wanted & set(r.pois)]
        if not offering:
            return None
        return min(offering, key=lambda name: (cost[name], order[name]))

    def to_json(self) -> dict[str, Any]:
        """The building in its file format."""
        return {
            "name": self.name,
            "rooms": [{"name": r.name, "floor": r.floor, "pois": list(r.pois)} for r in self.rooms],
            "links": [{"between": [a, b], "cost": c} for a, b, c in self.links],
        }


def load_building(path: str | Path | None = None) -> Building:
    """Read a building file; without a path, the default building (Figure 4.4, reconstructed).

    Raises:
        FileFormatError: unreadable, not JSON, or not a valid building; the message
            names the file and the entry.
    """
    if path is None:
        text = (
            resources.files("triune.data").joinpath("building-figure-4.4.json").read_text("utf-8")
        )
        return parse_building(
            parse_json(text, "building-figure-4.4.json"), "building-figure-4.4.json"
        )
    text = read_text(path)
    data = parse_json(text, str(path))
    return parse_building(data, str(path))


def _keys(data: Any, where: str, allowed: Sequence[str], source: str) -> Mapping[str, Any]:
    if not isinstance(data, Mapping):
        raise FileFormatError(
            f"{source}: {where}: must be a JSON object, got {type(data).__name__}"
        )
    for key in data:
        if key not in allowed:
            raise FileFormatError(
                f"{source}: {where}: unknown key {brief(key)}; allowed: {', '.join(allowed)}"
            )
    return data


def _name(value: Any, where: str, source: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise FileFormatError(
            f"{source}: {where}: a name must be a non-empty text, got {brief(value)}"
        )
    return value


def parse_building(data: Any, source: str = "<building>") -> Building:
    """A building from parsed JSON data (see :func:`load_building`)."""
    top = _keys(data, "the file", TOP_KEYS, source)
    name = top.get("name", "building")
    if not isinstance(name, str):
        raise FileFormatError(f"{source}: name: must be text, got {brief(name)}")
    rooms_data = top.get("rooms")
    if not isinstance(rooms_data, list) or not rooms_data:
        raise FileFormatError(f"{source}: rooms: must be a non-empty list of rooms")
    first: dict[str, int] = {}
    rooms = [_room(entry, i, first, source) for i, entry in enumerate(rooms_data)]
    links_data = top.get("links", [])
    if not isinstance(links_data, list):
        raise FileFormatError(f"{source}: links: must be a list of links")
    pairs: dict[frozenset[str], int] = {}
    links = [_link(entry, i, first, pairs, source) for i, entry in enumerate(links_data)]
    building = Building(name, tuple(rooms), tuple(links))
    reached, _ = building.distances(rooms[0].name)
    cut_off = [r.name for r in rooms if r.name not in reached]
    if cut_off:
        raise FileFormatError(
            f"{source}: the building is not connected: no path from {rooms[0].name} to "
            f"{', '.join(cut_off)}"
        )
    return building


def _room(entry: Any, i: int, first: dict[str, int], source: str) -> Room:
    """``rooms[i]``, checked; ``first`` gains its name (the first index of each room)."""
    where = f"rooms[{i}]"
    fields = _keys(entry, where, ROOM_KEYS, source)
    room = _name(fields.get("name"), f"{where}: field 'name'", source)
    where = f"rooms[{i}] ({clip(room)})"
    if "_AT_" in room:  # DO_<action>_AT_<room> is read back at its last _AT_
        raise FileFormatError(
            f"{source}: {where}: field 'name': a room's name may not hold '_AT_' (the "
            "agent names its behaviors DO_<action>_AT_<room>, and two could be the same)"
        )
    if room in first:
        raise FileFormatError(f"{source}: {where}: duplicate room (first at rooms[{first[room]}])")
    first[room] = i
    floor = fields.get("floor")
    if floor is not None and (not is_whole(floor)):
        raise FileFormatError(
            f"{source}: {where}: field 'floor' must be an integer, got {brief(floor)}"
        )
    pois = fields.get("pois", [])
    if not isinstance(pois, list):
        raise FileFormatError(
            f"{source}: {where}: field 'pois' must be a list of actions, got {brief(pois)}"
        )
    seen = set()
    for poi in pois:
        _name(poi, f"{where}: field 'pois'", source)
        if poi in seen:
            raise FileFormatError(f"{source}: {where}: field 'pois' lists {brief(poi)} twice")
        seen.add(poi)
    return Room(room, floor, tuple(pois))


def _link(
    entry: Any, i: int, rooms: dict[str, int], pairs: dict[frozenset[str], int], source: str
) -> tuple[str, str, float]:
    """``links[i]``, checked against the ``rooms``; ``pairs`` gains it (each link's index)."""
    where = f"links[{i}]"
    fields = _keys(entry, where, LINK_KEYS, source)
    between = fields.get("between")
    if not isinstance(between, list) or len(between) != 2:
        raise FileFormatError(
            f"{source}: {where}: field 'between' must list two rooms, got {brief(between)}"
        )
    a = _name(between[0], f"{where}: field 'between'", source)
    b = _name(between[1], f"{where}: field 'between'", source)
    where = f"links[{i}] ({clip(a)}–{clip(b)})"
    for room in (a, b):
        if room not in rooms:
            raise FileFormatError(f"{source}: {where}: there is no room {brief(room)}")
    if a == b:
        raise FileFormatError(f"{source}: {where}: a link joins two different rooms")
    key = frozenset((a, b))
    if key in pairs:
        raise FileFormatError(f"{source}: {where}: duplicate link (first at links[{pairs[key]}])")
    pairs[key] = i
    cost = fields.get("cost", 1)
    if not is_number(cost) or not 0 <= cost <= MAX_COST:
        raise FileFormatError(
            f"{source}: {where}: field 'cost' must be a number from 0 to {MAX_COST:g}, "
            f"got {brief(cost)}"
        )
    return a, b, float(cost)
