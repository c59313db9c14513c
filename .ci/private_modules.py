"""Rewrite each "Only triune.X imports its private modules" contract from the modules on disk.

Run after adding or renaming a private module: ``python .ci/private_modules.py``. The layer
test fails until the contracts list every private module of every subpackage.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = ROOT / "pyproject.toml"
CONTRACT = re.compile(
    r'(name = "Only triune\.(\w+) imports its private modules"\n(?:.*\n)*?forbidden_modules = \[\n)'
    r"((?:    \".*\",\n)*)(\])"
)


def listing(subpackage: str) -> str:
    modules = sorted(p.stem for p in (ROOT / "src" / "triune" / subpackage).glob("_*.py"))
    return "".join(f'    "triune.{subpackage}.{m}",\n' for m in modules if m != "__init__")


def main() -> None:
    text = PYPROJECT.read_text()
    new = CONTRACT.sub(lambda m: m.group(1) + listing(m.group(2)) + m.group(4), text)
    PYPROJECT.write_text(new)
    print("pyproject.toml: contracts", "rewritten" if new != text else "already up to date")


if __name__ == "__main__":
    main()
