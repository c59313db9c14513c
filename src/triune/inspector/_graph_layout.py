"""The mind's graph laid out for the page: by Graphviz's ``dot`` when it is installed.

A layout is a JSON object in the page's pixels (y grows down): ``groups`` (each codelet
group's box and its header's place; a folded group is one node), ``nodes`` (each codelet,
folded group and memory with its ``box`` ``[x, y, width, height]``), and ``edges`` (a read or
a write, drawn by its SVG path ``d``, with the ``box`` it lies in, so that the page draws only
what is in view). ``by`` says which layout made it: ``"dot"``, or ``"columns"`` (the codelets
in a column under their groups' headers, the memories in a second, a row each) when ``dot`` is
not installed or failed, which ``why`` then says. Every label lies inside its node's box, and
no two boxes overlap.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from enum import Enum
from functools import cached_property
from typing import Any

from triune._graphviz import lay_out, quote
from triune.errors import TriuneError

NO_GROUP = ""
"""The key of the codelets that are in no group (shown as "no group")."""
DOT_SECONDS = 20.0
"""How long ``dot`` may take before the columns are used instead."""
CHARACTER = 6.2  # px: a character of the page's 10 px labels, at most
ROW = 20  # px between two rows of the columns


@dataclass(frozen=True)
class Structure:
    """What the graph shows: each codelet's group, reads and writes, and the memories."""

    codelets: tuple[tuple[str, str, tuple[str, ...], tuple[str, ...]], ...]
    memories: tuple[str, ...]

    @classmethod
    def of(cls, mind_view: Mapping[str, Any]) -> Structure:
        """The structure of a ``/mind`` answer (CST's ``MindJson``)."""
        return cls(
            tuple(
                (
                    c["name"],
                    c.get("group") or NO_GROUP,
                    tuple(m["name"] for m in c["inputs"]),
                    tuple(m["name"] for m in c["outputs"]),
                )
                for c in mind_view["codelets"]
            ),
            tuple(m["name"] for m in mind_view["memories"]),
        )

    @cached_property
    def groups(self) -> dict[str, list[int]]:
        """Each group's key and its codelets' indexes, in the mind's order."""
        out: dict[str, list[int]] = {}
        for i, (_, group, _, _) in enumerate(self.codelets):
            out.setdefault(group, []).append(i)
        return out


def _label(group: str, count: int, folded: bool) -> str:
    return f"{'▸' if folded else '▾'} {group or 'no group'} ({count})"


class Access(Enum):
    """How a codelet touches a memory: the edge's kind, its direction and its DOT line."""

    READ = "read"
    WRITE = "write"

    def dot(self, node: str, memory: str) -> str:
        """The edge in DOT: a read dashed from the memory, a write from the codelet."""
        if self is Access.READ:
            return f"  {memory} -> {node} [style=dashed];"
        return f"  {node} -> {memory};"

    @staticmethod
    def of(tail: str, head: str) -> tuple[Access, str, str]:
        """A laid-out edge's access, codelet node and memory node (memories are ``m…``)."""
        if tail.startswith("m"):
            return Access.READ, head, tail
        return Access.WRITE, tail, head


def _edges(structure: Structure, folded: frozenset[str]) -> list[tuple[Access, str, str]]:
    """``(access, node, memory index)`` of every read and write; a folded group's once each."""
    memory = {name: i for i, name in enumerate(structure.memories)}
    out: list[tuple[Access, str, str]] = []
    seen: set[tuple[Access, str, str]] = set()
    groups = list(structure.groups)
    for i, (_, group, reads, writes) in enumerate(structure.codelets):
        node = f"g{groups.index(group)}" if group in folded else f"c{i}"
        for kind, names in ((Access.READ, reads), (Access.WRITE, writes)):
            for name in names:
                edge = (kind, node, f"m{memory.get(name)}")
                if name in memory and edge not in seen:
                    seen.add(edge)
                    out.append(edge)
    return out


def _dot_text(structure: Structure, folded: frozenset[str]) -> str:
    lines = [
        "digraph mind {",
        '  rankdir=LR; ranksep=1.2; nodesep=0.12; fontname="Helvetica"; fontsize=10;',
        '  node [shape=box, fontname="Helvetica", fontsize=10, height=0.22, width=0,'
        ' margin="0.08,0.02"];',
    ]
    for g, (group, members) in enumerate(structure.groups.items()):
        label = _label(group, len(members), group in folded)
        lines.append(f"  subgraph cluster_{g} {{ label={quote(label)};")
        if group in folded:
            lines.append(f"    g{g} [label={quote(f'{len(members)} codelets')}];")
        else:
            lines.extend(f"    c{i} [label={quote(structure.codelets[i][0])}];" for i in members)
        lines.append("  }")
    lines.extend(f"  m{i} [label={quote(name)}];" for i, name in enumerate(structure.memories))
    lines.extend(kind.dot(node, memory) for kind, node, memory in _edges(structure, folded))
    lines.append("}")
    return "\n".join(lines)


def _spline(pos: str, height: float) -> list[tuple[float, float]]:
    """An edge's ``pos`` (``e,x,y`` the arrow's tip, then the spline's points), y down."""
    points, tip = [], None
    for token in pos.split():
        parts = token.split(",")
        point = (float(parts[-2]), height - float(parts[-1]))
        if parts[0] == "e":
            tip = point
        elif parts[0] != "s":
            points.append(point)
    return [*points, tip] if tip else points


def _from_dot(
    structure: Structure, folded: frozenset[str], laid: Mapping[str, Any]
) -> dict[str, Any]:
    _, _, width, height = (float(v) for v in laid["bb"].split(","))

    def box(drawn: Iterable[Mapping[str, Any]]) -> list[float]:
        points = [p for op in drawn if op["op"] in "pP" for p in op["points"]]
        xs, ys = [p[0] for p in points], [height - p[1] for p in points]
        return [min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys)]

    def label(drawn: Iterable[Mapping[str, Any]]) -> dict[str, Any]:
        text = next(op for op in drawn if op["op"] == "T")
        x, y = text["pt"]
        return {
            "text": text["text"],
            "x": x,
            "y": height - y,
            "width": text["width"],
            "anchor": "middle",
        }

    keys = list(structure.groups)
    groups, nodes, ids = [], [], {}
    for o in laid.get("objects", []):
        name = o["name"]
        if name.startswith("cluster_"):
            key = keys[int(name.removeprefix("cluster_"))]
            groups.append(
                _group(structure, key, key in folded, box(o["_draw_"]), label(o["_ldraw_"]))
            )
            continue
        ids[o["_gvid"]] = name
        nodes.append(_node(structure, keys, name, box(o["_draw_"]), label(o["_ldraw_"])))
    edges = []
    for e in laid.get("edges", []):
        tail, head = ids[e["tail"]], ids[e["head"]]
        kind, node, memory = Access.of(tail, head)
        points = _spline(e["pos"], height)
        curved = 1 + 3 * ((len(points) - 1) // 3)
        d = f"M{_xy(points[0])} C" + " ".join(_xy(p) for p in points[1:curved])
        d += "".join(f" L{_xy(p)}" for p in points[curved:])
        edges.append(_edge(structure, keys, kind, node, memory, d, points))
    return {
        "by": "dot",
        "why": None,
        "width": width,
        "height": height,
        "groups": groups,
        "nodes": nodes,
        "edges": edges,
    }


def _xy(point: tuple[float, float]) -> str:
    return f"{point[0]:.1f},{point[1]:.1f}"


def _group(
    structure: Structure, key: str, folded: bool, box: list[float], label: dict[str, Any]
) -> dict[str, Any]:
    return {
        "key": key,
        "folded": folded,
        "count": len(structure.groups[key]),
        "box": box,
        "label": label,
    }


def _node(
    structure: Structure, keys: list[str], node: str, box: list[float], label: dict[str, Any]
) -> dict[str, Any]:
    index = int(node[1:])
    if node[0] == "m":
        return {
            "kind": "memory",
            "name": structure.memories[index],
            "group": None,
            "box": box,
            "label": label,
        }
    if node[0] == "g":
        return {
            "kind": "group",
            "name": keys[index],
            "group": keys[index],
            "box": box,
            "label": label,
        }
    name, group, _, _ = structure.codelets[index]
    return {"kind": "codelet", "name": name, "group": group, "box": box, "label": label}


def _left(text: str, box: list[float]) -> dict[str, Any]:
    """A label at the left of ``box``, as wide as it comes (the columns' labels)."""
    return {
        "text": text,
        "x": box[0] + 6,
        "y": box[1] + box[3] - 4,
        "width": None,
        "anchor": "start",
    }


def _edge(
    structure: Structure,
    keys: list[str],
    kind: Access,
    node: str,
    memory: str,
    d: str,
    points: list[tuple[float, float]],
) -> dict[str, Any]:
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    index = int(node[1:])
    return {
        "kind": kind.value,
        "codelet": structure.codelets[index][0] if node[0] == "c" else None,
        "group": keys[index] if node[0] == "g" else None,
        "memory": structure.memories[int(memory[1:])],
        "d": d,
        "box": [min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys)],
    }


def _columns(structure: Structure, folded: frozenset[str], why: str) -> dict[str, Any]:
    def width(label: str) -> float:
        return CHARACTER * len(label) + 12

    rows: list[tuple[str, str]] = []  # (group key, node id) a row each; "" node: a header
    for g, (key, members) in enumerate(structure.groups.items()):
        rows.append((key, ""))
        rows.extend([(key, f"g{g}")] if key in folded else [(key, f"c{i}") for i in members])
    keys = list(structure.groups)
    codelet_width = max([width(c[0]) for c in structure.codelets] + [width("999 codelets"), 60])
    header_width = max([width(_label(k, 999, True)) for k in keys] + [0])
    left = 24.0
    right = left + max(codelet_width, header_width) + 220

    def y(row: int) -> float:
        return 10.0 + row * ROW

    groups, nodes, edges = [], [], []
    placed: dict[str, float] = {}
    for i, (key, node) in enumerate(rows):
        if not node:
            shown = 2 if key in folded else 1 + len(structure.groups[key])  # the header's too
            box = [left - 14, y(i) - 4, max(codelet_width, header_width) + 28, ROW * shown]
            header = _left(
                _label(key, len(structure.groups[key]), key in folded),
                [box[0], y(i), box[2], ROW - 4],
            )
            groups.append(_group(structure, key, key in folded, box, header))
            continue
        placed[node] = y(i)
        at = [left, y(i), codelet_width, ROW - 4]
        text = (
            structure.codelets[int(node[1:])][0]
            if node[0] == "c"
            else f"{len(structure.groups[key])} codelets"
        )
        nodes.append(_node(structure, keys, node, at, _left(text, at)))
    memory_width = max([width(m) for m in structure.memories] + [40])
    for i, name in enumerate(structure.memories):
        at = [right, y(i), memory_width, ROW - 4]
        nodes.append(_node(structure, keys, f"m{i}", at, _left(name, at)))
    for kind, node, memory in _edges(structure, folded):
        start = (left + codelet_width, placed[node] + (ROW - 4) / 2)
        end = (right, y(int(memory[1:])) + (ROW - 4) / 2)
        edges.append(
            _edge(structure, keys, kind, node, memory, f"M{_xy(start)} L{_xy(end)}", [start, end])
        )
    height = 20 + ROW * max(len(rows), len(structure.memories), 1)
    return {
        "by": "columns",
        "why": why,
        "width": right + memory_width + 10,
        "height": height,
        "groups": groups,
        "nodes": nodes,
        "edges": edges,
    }


def layout(
    structure: Structure, folded: frozenset[str], *, dot_command: str | None = None
) -> dict[str, Any]:
    """The graph of ``structure``, the groups in ``folded`` each one node (see the module)."""
    folded = folded & set(structure.groups)
    try:
        laid = lay_out(_dot_text(structure, folded), timeout=DOT_SECONDS, dot_command=dot_command)
    except TriuneError as exc:
        return _columns(structure, folded, str(exc))
    return _from_dot(structure, folded, laid)


class Layouts:
    """The layouts a server gave lately, so that each is worked out once (thread-safe)."""

    KEPT = 16

    def __init__(self) -> None:
        self._kept: OrderedDict[tuple[Structure, frozenset[str]], dict[str, Any]] = OrderedDict()
        self._lock = threading.Lock()

    def __call__(self, mind_view: Mapping[str, Any], folded: frozenset[str]) -> dict[str, Any]:
        """The layout of ``mind_view``'s graph with ``folded`` groups folded."""
        key = (Structure.of(mind_view), folded)
        with self._lock:
            if key in self._kept:
                self._kept.move_to_end(key)
                return self._kept[key]
        answer = layout(*key)
        with self._lock:
            self._kept[key] = answer
            while len(self._kept) > self.KEPT:
                self._kept.popitem(last=False)
        return answer
