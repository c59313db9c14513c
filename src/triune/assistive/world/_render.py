"""Pictures: the building graph, and the assembled network in the style of Figure 4.6."""

from __future__ import annotations

from triune.assistive.world._assembly import assemble
from triune.assistive.world._building import Building
from triune.bn import network_links


def _quote(text: str) -> str:
    r"""A DOT string: backslashes and quotes escaped, line breaks as DOT's \n."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def building_dot(building: Building) -> str:
    """The rooms (grouped by floor, with their points of interest) and their links."""
    lines = [
        "graph building {",
        f"  graph [fontname=Helvetica, labelloc=t, label={_quote(building.name)}];",
        '  node [shape=box, style="rounded,filled", fillcolor="#eef3e8", fontname=Helvetica];',
        "  edge [fontname=Helvetica, fontsize=9];",
    ]
    floors: dict[object, list[str]] = {}
    for r in building.rooms:
        floors.setdefault(r.floor, []).append(r.name)
    for i, (floor, names) in enumerate(floors.items()):
        lines.append(f"  subgraph cluster_{i} {{")
        lines.append(
            f"    label={_quote('floor ' + str(floor) if floor is not None else 'rooms')};"
        )
        for name in names:
            pois = building.room(name).pois
            label = name + ("\n" + ", ".join(pois) if pois else "")
            lines.append(f"    {_quote(name)} [label={_quote(label)}];")
        lines.append("  }")
    for a, b, cost in building.links:
        extra = f" [label={_quote(f'{cost:g}')}]" if cost != 1 else ""
        lines.append(f"  {_quote(a)} -- {_quote(b)}{extra};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _two_lines(behavior: str) -> str:
    """DO_<action>_AT_<room> on two lines, to keep the nodes small."""
    return behavior.replace("_AT_", "\nAT_")


def network_dot(building: Building) -> str:
    """The assembled network as in Figure 4.6.

    DO behaviors in a solid frame, GO behaviors in a dashed one; successor links without arrows,
    conflicter links with arrows (red).
    """
    network = assemble(building)
    go = [b.name for b in network.behaviors if b.name.startswith("GO_")]
    do = [b.name for b in network.behaviors if b.name.startswith("DO_")]
    lines = [
        "digraph suggestion_network {",
        "  graph [fontname=Helvetica, labelloc=t, label=\"The suggestion agent's behavior network "
        '(Figure 4.6)", rankdir=LR, nodesep=0.15, ranksep=1.2];',
        '  node [shape=ellipse, style=filled, fillcolor="#e8eef7", fontname=Helvetica,',
        "        fontsize=9];",
        "  edge [fontsize=7];",
        '  subgraph cluster_do { label="DO behaviors"; style=solid;',
        *[f"    {_quote(n)} [label={_quote(_two_lines(n))}];" for n in do],
        "  }",
        '  subgraph cluster_go { label="GO behaviors"; style=dashed;',
        *[f"    {_quote(n)};" for n in go],
        "  }",
    ]
    for link in network_links(network.behaviors):
        if link.kind == "successor":
            style = "arrowhead=none" + (", style=dashed" if link.soft else "")
        else:
            style = 'color="#b22222"' + (", style=dashed" if link.soft else "")
        lines.append(f"  {_quote(link.source)} -> {_quote(link.target)} [{style}];")
    lines.append("}")
    return "\n".join(lines) + "\n"
