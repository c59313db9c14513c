"""The import contracts (run by lint-imports in the test command) cover every module."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "triune"
SUBPACKAGES = sorted(p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists())


def contracts() -> list[dict[str, Any]]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return list(config["tool"]["importlinter"]["contracts"])


def test_every_module_of_the_package_has_a_layer() -> None:
    (layers,) = [c for c in contracts() if c["type"] == "layers"]
    placed = {name.strip() for layer in layers["layers"] for name in layer.split("|")}
    modules = {f"triune.{p.stem}" for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
    modules |= {f"triune.{name}" for name in SUBPACKAGES if name != "data"}
    assert modules - placed == set(), "modules in no layer"
    assert placed - modules == set(), "layers naming no module"


def test_every_private_module_is_kept_within_its_parent_package() -> None:
    (private,) = [c for c in contracts() if c["type"] == "private_modules"]
    assert private["packages_with_private_modules"] == ["triune"]  # every module of triune
    assert not private.get("ignored_imports")  # moved names are found at run time instead


def _shape() -> Any:
    import importlib.util

    spec = importlib.util.spec_from_file_location("shape", ROOT / ".ci" / "shape.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_no_module_of_src_is_in_an_import_circle_counting_type_only_imports() -> None:
    shape = _shape()
    graph, _, _, _ = shape.read_source()
    assert shape.circles(graph) == []
    assert (ROOT / "pyproject.toml").read_text().count('type = "acyclic_siblings"') == 1


def test_the_walk_sees_a_circle_made_only_for_type_checking() -> None:
    import ast

    shape = _shape()
    first = ast.parse("from triune.b import B\n")
    second = ast.parse(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from triune.a import A\n"
    )
    graph = {
        "triune.a": shape.imports_of(first, "triune.a", False) & {"triune.b"},
        "triune.b": shape.imports_of(second, "triune.b", False) & {"triune.a"},
    }
    assert shape.circles(graph) == [["triune.a", "triune.b"]]


def test_no_module_reads_another_objects_private_attribute() -> None:
    import ast

    shape = _shape()
    _, _, _, reads = shape.read_source()
    assert reads == []
    sample = ast.parse("def f(store):\n    return store._local, self._own, row._asdict()\n")
    assert [r for _, r in shape.private_reads(sample, "m")] == ["m:2: store._local"]
