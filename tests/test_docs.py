"""The documentation is true: its Python blocks run, its claimed values hold, its names import.

Every ```python block of README.md and docs/*.md runs, page by page, in order, in one
namespace per page, from the repository's root (the paths the pages give are relative to
it). A line ``EXPRESSION  # → VALUE`` (or ``print(EXPRESSION)  # → VALUE``) also checks that
the expression equals the Python literal VALUE; prose may follow the value after " — ".

An HTML comment on the line before a block says how it runs:
``<!-- docs-test: redis -->`` runs it against the suite's own Redis server (its URL replaces
``redis://127.0.0.1:6379/0``); ``<!-- docs-test: skip — why -->`` is for a block that cannot
run in a test (a server that blocks), and is the only kind skipped.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import re
from dataclasses import dataclass
from pathlib import Path

import pytest

import triune

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
DOCS_REDIS_URL = "redis://127.0.0.1:6379/0"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)
MARK = re.compile(r"<!-- docs-test: (redis|skip)\b(.*?)-->\s*$")
CLAIM = re.compile(r"^(?P<indent>\s*)(?P<code>\S.*?)\s+# → (?P<value>.+?)(?: — .*)?$")


@dataclass(frozen=True)
class Block:
    page: Path
    line: int
    code: str
    mark: str | None


def blocks(page: Path) -> list[Block]:
    text = page.read_text(encoding="utf-8")
    out = []
    for match in BLOCK.finditer(text):
        before = text[: match.start()].rstrip("\n").rsplit("\n", 1)[-1]
        mark = MARK.search(before)
        line = text[: match.start()].count("\n") + 2
        out.append(Block(page, line, match.group(1), mark.group(1) if mark else None))
    return out


def with_claims_checked(code: str) -> str:
    """The block with each ``# → VALUE`` line turned into an assertion about that value."""
    lines = []
    for line in code.splitlines():
        claim = CLAIM.match(line)
        if claim is None:
            lines.append(line)
            continue
        expression = claim["code"]
        printed = re.fullmatch(r"print\((.*)\)", expression)
        if printed:
            expression = printed.group(1)
        expected = ast.literal_eval(claim["value"].strip())
        lines.append(
            f"{claim['indent']}assert ({expression}) == {expected!r}, "
            f"repr({expression}) + ' != ' + {repr(expected)!r}"
        )
    return "\n".join(lines) + "\n"


WITH_CODE = [p for p in PAGES if blocks(p)]


@pytest.mark.parametrize("page", WITH_CODE, ids=[p.name for p in WITH_CODE])
def test_every_python_block_runs_and_every_claimed_value_holds(
    page: Path, request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch
) -> None:
    found = blocks(page)
    monkeypatch.chdir(ROOT)
    namespace: dict[str, object] = {"__name__": f"docs:{page.name}"}
    for block in found:
        if block.mark == "skip":
            continue
        code = with_claims_checked(block.code)
        if block.mark == "redis":
            code = code.replace(DOCS_REDIS_URL, request.getfixturevalue("redis_url"))
        where = f"{page.relative_to(ROOT)}:{block.line}"
        exec(compile(code, where, "exec"), namespace)


def test_claims_become_assertions() -> None:
    code = with_claims_checked("x = 2\nprint(x + 1)  # → 3 — three\nx * 2  # → 4\n")
    assert "assert (x + 1) == 3" in code and "assert (x * 2) == 4" in code
    with pytest.raises(AssertionError, match="5 != 4"):
        exec(with_claims_checked("y = 5\ny  # → 4\n"), {})


def test_only_blocks_that_cannot_run_are_skipped() -> None:
    for page in PAGES:
        for block in blocks(page):
            if block.mark == "skip":
                text = page.read_text(encoding="utf-8").splitlines()[block.line - 2]
                assert MARK.search(text) and "—" in text, f"{page.name}:{block.line}: say why"


PUBLIC_MODULES = [
    "triune",
    "triune.core",
    "triune.trace",
    "triune.stores",
    "triune.bn",
    "triune.glas",
    "triune.envs",
    "triune.assistive",
    "triune.assistive.world",
    "triune.assistive.agent",
    "triune.assistive.screen",
    "triune.assistive.users",
    "triune.baselines",
    "triune.inspector",
    "triune.minigrid",
    "triune.experiments",
    "triune.errors",
]
NOT_NAMES = {"run", "record", "text", "done"}
"""Words the pages use for a command (``triune bn run``), a variable or a JSON field, not for an
import."""
NAME = re.compile(r"`([A-Za-z_][A-Za-z0-9_]*)(\(|`|\.|\[| )")


def _modules_named(text: str) -> list[str]:
    named = set(re.findall(r"`(triune(?:\.[a-z_]+)*)`", text))
    for dotted in re.findall(r"\b(triune(?:\.[a-z_]+)+)\.?[A-Za-z_]?", text):
        parts = dotted.split(".")
        named |= {".".join(parts[:i]) for i in range(2, len(parts) + 1)}
    return [m for m in PUBLIC_MODULES if m in named or m == "triune"]


def _defined_anywhere() -> set[str]:
    """Every class and function defined at the top of a module of the package."""
    import pkgutil

    names = set()
    for info in pkgutil.walk_packages(triune.__path__, "triune."):
        try:
            module = importlib.import_module(info.name)
        except ImportError:  # an optional extra is not installed
            continue
        for attribute, value in vars(module).items():
            if getattr(value, "__module__", None) == info.name and not attribute.startswith("_"):
                names.add(attribute)
    return names


def test_every_name_a_page_uses_comes_from_a_module_it_names() -> None:
    public: dict[str, set[str]] = {}
    for name in PUBLIC_MODULES:
        module = importlib.import_module(name)
        names = getattr(module, "__all__", dir(module))
        public[name] = {n for n in names if not inspect.ismodule(getattr(module, n, None))}
    exported = set().union(*public.values()) | _defined_anywhere()
    unplaced = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        modules = _modules_named(text)
        available = set().union(*(public[m] for m in modules))
        for match in NAME.finditer(text):
            name = match.group(1)
            if name in exported and name not in available and name not in NOT_NAMES:
                line = text[: match.start()].count("\n") + 1
                owners = [m for m in PUBLIC_MODULES if name in public[m]] or ["no public module"]
                unplaced.append(f"{page.name}:{line}: {name} (from {', '.join(owners)})")
    assert not unplaced, "names used without their module:\n" + "\n".join(unplaced)


def test_every_dotted_triune_name_imports() -> None:
    missing = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        for dotted in sorted(set(re.findall(r"`(triune(?:\.[A-Za-z_][A-Za-z0-9_]*)+)", text))):
            parts = dotted.split(".")
            for cut in range(len(parts), 0, -1):
                try:
                    target: object = importlib.import_module(".".join(parts[:cut]))
                except ImportError:
                    continue
                try:
                    for attribute in parts[cut:]:
                        target = getattr(target, attribute)
                except AttributeError:
                    missing.append(f"{page.name}: {dotted}")
                break
            else:
                missing.append(f"{page.name}: {dotted}")
    assert not missing, "\n".join(missing)


def test_the_docs_never_cite_what_users_do_not_have() -> None:
    pages = [
        *PAGES,
        ROOT / "benchmarks" / "README.md",
        *sorted((ROOT / "src").rglob("*.py")),
        *sorted((ROOT / "benchmarks").glob("*.py")),
        *sorted((ROOT / "examples").rglob("*.py")),
    ]
    for page in pages:
        text = page.read_text(encoding="utf-8")
        assert not re.search(r"\bSPEC\b", text), f"{page.name} cites the spec"
        assert not re.search(r"\b[Ii]ssue\s*\(?#?\d", text), f"{page.name} cites an issue"
