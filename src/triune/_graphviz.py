"""Drawing DOT text with Graphviz's ``dot``, or writing the text when Graphviz is missing."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from triune._files import write_whole
from triune.errors import TriuneError

FORMATS = (".dot", ".svg", ".png", ".pdf")


def quote(text: str) -> str:
    """``text`` as a DOT string: in double quotes, its backslashes and quotes escaped."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def lay_out(dot_text: str, *, timeout: float, dot_command: str | None = None) -> dict[str, Any]:
    """Graphviz's layout of ``dot_text``: what ``dot -Tjson`` says of it, parsed.

    Raises:
        TriuneError: ``dot`` is not installed, failed, or took more than ``timeout`` seconds.
    """
    command = dot_command or shutil.which("dot")
    if command is None:
        raise TriuneError("Graphviz's 'dot' is not installed")
    try:
        result = subprocess.run(
            [command, "-Tjson"], input=dot_text, text=True, capture_output=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        raise TriuneError(f"dot took more than {timeout:g} s") from None
    except OSError as exc:
        raise TriuneError(f"{command} could not be run: {exc.strerror}") from None
    if result.returncode != 0:
        raise TriuneError(f"dot failed: {result.stderr.strip()[:200]}")
    laid_out: dict[str, Any] = json.loads(result.stdout)
    return laid_out


@dataclass(frozen=True)
class Rendered:
    """Where a drawing went: the file written, and whether Graphviz drew it."""

    path: Path
    drawn: bool
    message: str


def render(dot_text: str, output: str | Path, *, dot_command: str | None = None) -> Rendered:
    """Write ``dot_text`` to ``output`` (``.dot``) or draw it with Graphviz (``.svg``, ...).

    Without Graphviz's ``dot`` on the PATH the DOT text is written next to the
    requested file (same name, ``.dot``), and the message says so.

    Raises:
        TriuneError: an unknown suffix, or ``dot`` failed.
    """
    path = Path(output)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise TriuneError(
            f"{path}: cannot draw a {suffix or 'suffix-less'} file; use {', '.join(FORMATS)}"
        )
    if suffix == ".dot":
        write_whole(path, dot_text)
        return Rendered(path, False, f"wrote {path}")
    command = dot_command or shutil.which("dot")
    if command is None:
        fallback = path.with_suffix(".dot")
        write_whole(fallback, dot_text)
        return Rendered(
            fallback,
            False,
            f"Graphviz's 'dot' is not installed, so {path} was not drawn; wrote the DOT text "
            f"to {fallback} instead (install the Debian package graphviz to draw it)",
        )
    partial = path.with_name(f".{path.name}.partial")
    try:
        result = subprocess.run(
            [command, f"-T{suffix[1:]}", "-o", str(partial)],
            input=dot_text,
            text=True,
            capture_output=True,
            check=False,
        )
        if result.returncode != 0:
            raise TriuneError(f"dot failed drawing {path}: {result.stderr.strip()}")
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)
    return Rendered(path, True, f"drew {path}")
