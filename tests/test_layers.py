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
