"""Solution trees as readable text and as Graphviz DOT, in the style of the thesis' Figure 5.9."""

from __future__ import annotations

from triune.glas._tree import SolutionTree

DRAWN_DEPTH = 24
"""How deep :func:`tree_text` draws the tree's lines; deeper nodes are drawn at that depth with
their depth written out, so the text stays linear in the tree's size."""


def tree_text(tree: SolutionTree, title: str | None = None) -> str:
    """One line per node: its number, its place in the tree, its kind, stimulus and action.

    The lines of the tree are drawn down to :data:`DRAWN_DEPTH` levels; a node deeper than
    that is drawn at that indentation with its depth beside it.

    Examples:
        >>> t = SolutionTree([0, 1, 2], [0, 1, 3], [0, 1, 2], stimulus_names="U 1 2 A".split(),
        ...                  action_names=["I", "L", "R"])
        >>> print(tree_text(t))
        node  tree        kind          stimulus  action
           1  root        root          U         I
           2  └─ 2        start         1         L
           3     └─ 3     end           A         R
    """
    kinds = tree.kinds()
    children = tree.all_children()
    rows: list[tuple[int, str]] = []
    pending: list[tuple[int, str, bool, int]] = [(1, "", True, 0)]  # depth first, no recursion
    while pending:
        node, prefix, last, depth = pending.pop()
        if node == 1:
            shape, child_prefix = "root", ""
        elif depth > DRAWN_DEPTH:  # the prefix stops growing: the depth is written instead
            shape = f"{prefix}{'└─' if last else '├─'} {node} (depth {depth})"
            child_prefix = prefix
        else:
            shape = f"{prefix}{'└─' if last else '├─'} {node}"
            child_prefix = prefix + ("   " if last else "│  ")
        rows.append((node, shape))
        below = children[node - 1]
        for i in range(len(below) - 1, -1, -1):
            pending.append((below[i], child_prefix, i == len(below) - 1, depth + 1))
    width = max(10, *(len(shape) for _, shape in rows))
    lines = [] if title is None else [title]
    lines.append(f"{'node':>4}  {'tree':<{width}}  {'kind':<12}  {'stimulus':<8}  action")
    for node, shape in rows:
        k = node - 1
        lines.append(
            f"{node:>4}  {shape:<{width}}  {kinds[k]:<12}  "
            f"{tree.stimulus_name(tree.stimuli[k]):<8}  {tree.action_name(tree.actions[k])}"
        )
    return "\n".join(lines)


def tree_dot(tree: SolutionTree, title: str | None = None) -> str:
    """The tree as Graphviz DOT.

    Grey circles with the stimulus to the left, the action to the right and the node's number
    below, as in the thesis' Figure 5.9.
    """
    lines = [
        "digraph solution_tree {",
        "  graph [rankdir=TB, fontname=Helvetica, labelloc=t"
        + (f', label="{_escape(title)}"' if title else "")
        + "];",
        '  node [shape=circle, style=filled, fillcolor="#d9d9d9", fontname=Helvetica, '
        "width=0.9, fixedsize=true];",
        "  edge [arrowhead=none];",
    ]
    for k in range(tree.n):
        stimulus = _escape(tree.stimulus_name(tree.stimuli[k]))
        action = _escape(tree.action_name(tree.actions[k]))
        label = (
            f'<<TABLE BORDER="0" CELLSPACING="0"><TR><TD>{stimulus}</TD><TD>  </TD>'
            f'<TD><B>{action}</B></TD></TR><TR><TD COLSPAN="3"><FONT POINT-SIZE="9">{k + 1}'
            "</FONT></TD></TR></TABLE>>"
        )
        lines.append(f"  n{k + 1} [label={label}];")
    for k in range(1, tree.n):
        lines.append(f"  n{tree.parents[k]} -> n{k + 1};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _escape(text: str) -> str:
    return (
        text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")
    )
