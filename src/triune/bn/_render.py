"""Drawing a behavior network with Graphviz (in the style of the thesis' Figures 4.1 and 4.6)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from triune._graphviz import FORMATS, Rendered, quote, render
from triune.bn._behavior import Behavior

__all__ = ["FORMATS", "Link", "Rendered", "network_links", "render", "to_dot"]


@dataclass(frozen=True)
class Link:
    """One drawn link.

    Attributes:
        kind: ``"successor"`` (``source`` adds a precondition of ``target``) or
            ``"conflicter"`` (``source`` deletes a precondition of ``target``).
        source: The behavior the link starts from.
        target: The behavior it points at.
        proposition: The proposition that makes the link.
        soft: Whether the proposition is a soft precondition of ``target``.
    """

    kind: str
    source: str
    target: str
    proposition: str
    soft: bool


def network_links(behaviors: Sequence[Behavior], soft: bool = True) -> list[Link]:
    """The successor and conflicter links of ``behaviors`` (Maes 1989, thesis 4.2).

    A successor link goes from x to y for each proposition x adds that y has as a
    precondition; a conflicter link from x to y for each proposition x deletes
    that y has as a precondition; x and y are always two distinct behaviors.
    Predecessor links (a successor link read backwards) are not listed. With
    ``soft=False`` soft preconditions make no links. The time is linear in the behaviors
    and the links found (each proposition's behaviors are looked up, not every pair).
    """
    needing: dict[str, list[tuple[int, int, bool]]] = {}  # who needs each proposition, where
    for j, y in enumerate(behaviors):
        needs = [(p, False) for p in y.preconditions]
        if soft:
            needs += [(p, True) for p in y.soft_preconditions]
        for place, (p, is_soft) in enumerate(needs):
            needing.setdefault(p, []).append((j, place, is_soft))
    out: list[Link] = []
    for x in behaviors:  # by x, then y, then y's needs in order: as a pass over every pair
        found: list[tuple[int, int, int, Link]] = []
        for p in dict.fromkeys([*x.add, *x.delete]):
            for j, place, is_soft in needing.get(p, ()):
                y = behaviors[j]
                if y is x:
                    continue
                if p in x.add:
                    found.append((j, place, 0, Link("successor", x.name, y.name, p, is_soft)))
                if p in x.delete:
                    found.append((j, place, 1, Link("conflicter", x.name, y.name, p, is_soft)))
        found.sort(key=lambda f: f[:3])
        out.extend(f[3] for f in found)
    return out


def to_dot(behaviors: Sequence[Behavior], *, soft: bool = True, title: str | None = None) -> str:
    """The network as Graphviz DOT text.

    Behaviors are nodes; successor links are black arrows; conflicter links are
    red and end in a box (as in the thesis' Figure 4.1); links through a soft
    precondition are dashed. Each link is labelled with its proposition.
    """
    lines = [
        "digraph behavior_network {",
        "  graph [rankdir=LR, fontname=Helvetica, labelloc=t"
        + (f", label={quote(title)}" if title else "")
        + "];",
        '  node [shape=ellipse, style=filled, fillcolor="#e8eef7", fontname=Helvetica];',
        "  edge [fontname=Helvetica, fontsize=10];",
    ]
    for b in behaviors:
        lines.append(f"  {quote(b.name)};")
    for link in network_links(behaviors, soft):
        attributes = [f"label={quote(link.proposition)}"]
        if link.kind == "conflicter":
            attributes += ['color="#b22222"', 'fontcolor="#b22222"', "arrowhead=box"]
        if link.soft:
            attributes.append("style=dashed")
        lines.append(f"  {quote(link.source)} -> {quote(link.target)} [{', '.join(attributes)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"
