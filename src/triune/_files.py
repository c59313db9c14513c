"""Reading input files with errors that name the file (shared by every file format)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from triune.errors import FileFormatError


def read_text(path: str | Path) -> str:
    """The file's text (UTF-8).

    Raises:
        FileFormatError: it cannot be read; the message names the file and why.
    """
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise FileFormatError(f"{path}: cannot read the file: {exc.strerror or exc}") from exc


def parse_json(text: str, source: str) -> Any:
    """JSON data from ``text``.

    Raises:
        FileFormatError: not JSON; the message names ``source``, the line and the column.
    """
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise FileFormatError(
            f"{source}: not valid JSON (line {exc.lineno}, column {exc.colno}): {exc.msg}"
        ) from exc
