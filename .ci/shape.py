"""The source's shape: import circles, long modules and long functions under ``src/``.

Counts, from the files themselves (``ast``, nothing imported):

- import circles between modules, counting every import, those made only for type checking
  (under ``if TYPE_CHECKING:``) and those inside functions too: each strongly connected group
  of modules is one circle;
- modules over 400 lines, and functions over 60 and over 80 lines (decorators and docstrings
  included);
- reads of another object's private attribute: ``x._name`` where ``x`` is not ``self`` or
  ``cls`` (a named tuple's own ``_make``, ``_replace``, ``_asdict`` and ``_fields`` aside).

Usage: ``python .ci/shape.py [--summary] [--check [KINDS]]``. It prints the counts and each
offender (``--summary``: the counts alone, as ``make lint`` prints them); with ``--check`` it
exits 1 when there is an offender of the kinds named (comma-separated, of ``circles``,
``private``, ``modules``, ``functions``; all four when none is named) that ``EXEMPT`` does not
list with its reason.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "src"
MODULE_LINES = 400
FUNCTION_LINES = (60, 80)
EXEMPT: dict[str, str] = {
    "triune.core._turn:take_turns": "a cycle's turns: the turn-taker's own fields of each "
    "taker, read without a call per taker",
    "triune.core._turn:take_timed_turns": "a summed-up cycle's turns, as take_turns takes them",
    "triune.baselines.lstm:._flat_weights": "torch's LSTM: its weights must be flattened "
    "again after they are loaded, and torch offers no public call for it",
    "triune.glas._fast:_walk_population": "the compiled walk: one loop, which numba compiles "
    "whole; split, each part would pay a call per tree",
}
"""Offenders allowed, each with why: ``module``, ``module:function`` or ``module:._attribute``."""
NAMED_TUPLE = {"_make", "_replace", "_asdict", "_fields"}
KINDS = ("circles", "private", "modules", "functions")


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports_of(tree: ast.AST, name: str, is_package: bool) -> set[str]:
    """Every module of ``triune`` that ``tree`` imports, wherever the import is."""
    found: set[str] = set()
    package = name if is_package else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("triune"))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            if module.startswith("triune"):
                found.add(module)
                found.update(f"{module}.{a.name}" for a in node.names)
    return found


def private_reads(tree: ast.AST, name: str) -> list[tuple[str, str]]:
    """Each ``x._attribute`` where ``x`` is not ``self`` or ``cls``: where (for ``EXEMPT``:
    ``module:function`` and ``module:._attribute``) and the line read."""
    found = []
    functions: dict[ast.AST, str] = {}  # each node's innermost function (walks go outside in)
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            for inner in ast.walk(node):
                if inner is not node:
                    functions[inner] = node.name
    for node in ast.walk(tree):
        if not isinstance(node, ast.Attribute) or not node.attr.startswith("_"):
            continue
        if node.attr.startswith("__") or node.attr in NAMED_TUPLE:
            continue
        if isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"):
            continue
        function = f"{name}:{functions.get(node, '')}"
        where = {function, f"{name}:.{node.attr}"}
        if not where & set(EXEMPT):
            found.append((function, f"{name}:{node.lineno}: {ast.unparse(node)}"))
    return found


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    counter = 0

    def visit(node: str) -> None:
        nonlocal counter
        index[node] = low[node] = counter
        counter += 1
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(graph[node]):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            group = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                group.append(member)
                if member == node:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    sys.setrecursionlimit(10_000)
    for node in sorted(graph):
        if node not in index:
            visit(node)
    return sorted(out)


def read_source() -> tuple[
    dict[str, set[str]], list[tuple[int, str]], list[tuple[int, str]], list[str]
]:
    """Every module's imports of other modules of ``src/`` (type-only ones included), the long
    modules and functions, and the private reads not exempt, from the files as they are."""
    graph: dict[str, set[str]] = {}
    long_modules: list[tuple[int, str]] = []
    long_functions: list[tuple[int, str]] = []
    private: list[str] = []
    for path in sorted(ROOT.rglob("*.py")):
        name = module_name(path)
        text = path.read_text(encoding="utf-8")
        tree = ast.parse(text)
        graph[name] = imports_of(tree, name, path.name == "__init__.py")
        private += [read for _, read in private_reads(tree, name)]
        lines = len(text.splitlines())
        if lines > MODULE_LINES:
            long_modules.append((lines, name))
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                start = min([node.lineno, *(d.lineno for d in node.decorator_list)])
                length = (node.end_lineno or node.lineno) - start + 1
                if length > FUNCTION_LINES[0]:
                    long_functions.append((length, f"{name}:{node.name}"))
    modules = set(graph)
    # a package depends on the modules it imports; ``from pkg import name`` names a module
    # only when ``pkg.name`` is one
    graph = {m: {t for t in targets if t in modules and t != m} for m, targets in graph.items()}
    return graph, long_modules, long_functions, private


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument(
        "--check",
        nargs="?",
        const=",".join(KINDS),
        default="",
        help="exit 1 on an offender of these kinds (comma-separated; all when none is named)",
    )
    parser.add_argument("--summary", action="store_true", help="the counts alone")
    args = parser.parse_args()
    checked = {kind for kind in args.check.split(",") if kind}
    if checked - set(KINDS):
        parser.error(f"--check: unknown kind(s) {', '.join(sorted(checked - set(KINDS)))}")
    graph, long_modules, long_functions, private = read_source()
    found = circles(graph)
    over = sum(1 for length, _ in long_functions if length > FUNCTION_LINES[1])
    if args.summary:
        print(
            f"shape: {len(found)} import circles, {len(long_modules)} modules over "
            f"{MODULE_LINES} lines, {len(long_functions)} functions over {FUNCTION_LINES[0]} "
            f"lines ({over} over {FUNCTION_LINES[1]}), {len(private)} reads of another "
            "object's private attribute; python .ci/shape.py lists them"
        )
    else:
        print(f"import circles: {len(found)} ({sum(map(len, found))} modules)")
        for group in found:
            print("  " + " <-> ".join(group))
        print(f"modules over {MODULE_LINES} lines: {len(long_modules)}")
        for lines, name in sorted(long_modules, reverse=True):
            print(f"  {lines:5d}  {name}")
        print(f"functions over {FUNCTION_LINES[0]} lines: {len(long_functions)}, over "
              f"{FUNCTION_LINES[1]}: {over}")  # fmt: skip
        for length, name in sorted(long_functions, reverse=True):
            print(f"  {length:5d}  {name}{'  (exempt)' if name in EXEMPT else ''}")
        print(f"reads of another object's private attribute: {len(private)}")
        for read in private:
            print(f"  {read}")
    offenders = {
        "circles": len(found),
        "private": len(private),
        "modules": sum(1 for _, name in long_modules if name not in EXEMPT),
        "functions": sum(
            1 for n, name in long_functions if n > FUNCTION_LINES[1] and name not in EXEMPT
        ),
    }
    failed = [kind for kind in KINDS if kind in checked and offenders[kind]]
    if failed:
        print(f"shape: offenders of {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
