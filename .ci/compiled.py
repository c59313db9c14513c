"""Check that the runtime imported is the compiled one (the compiled wheel first on the path).

Exits 1, naming the module, if any module the build compiles was imported from its source.
"""

from __future__ import annotations

import importlib
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def compiled_modules() -> list[str]:
    """The modules the build hook compiles, as ``pyproject.toml`` lists them."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    files = config["tool"]["hatch"]["build"]["targets"]["wheel"]["hooks"]["mypyc"]["include"]
    return [f.removeprefix("src/").removesuffix(".py").replace("/", ".") for f in files]


def main() -> int:
    interpreted = [
        name
        for name in compiled_modules()
        if str(importlib.import_module(name).__file__).endswith(".py")
    ]
    if interpreted:
        print(f"compiled runtime: imported from source: {', '.join(interpreted)}")
        return 1
    print(f"compiled runtime: {len(compiled_modules())} modules compiled")
    return 0


if __name__ == "__main__":
    sys.exit(main())
