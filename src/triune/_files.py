"""Reading input files safely, with errors that name the file (shared by every file format).

Every loader reads through here, so every format holds the same limits:

- a file is at most :data:`MAX_FILE_BYTES` long and must be UTF-8 text (an error
  names the byte offset of the first bad byte);
- JSON and YAML data nest at most :data:`MAX_DEPTH` levels deep;
- YAML anchors and aliases are refused (no network needs them, and they let a
  few hundred bytes expand into gigabytes);
- integers fit in 64 bits and floats are finite (no NaN, no infinities), wherever
  they are; each field then checks its own range;
- values quoted in an error message are cut to :data:`QUOTE_LENGTH` characters.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from triune._extras import require
from triune._limits import (
    INT_LIMIT,
    MAX_DEPTH,
    LongInteger,
    brief,
)
from triune.errors import FileFormatError, ValidationError

MAX_FILE_BYTES = 64 * 2**20
"""The largest input file triune reads: 64 MiB."""


def read_bytes(path: str | Path, limit: int = MAX_FILE_BYTES) -> bytes:
    """The file's bytes, at most ``limit`` of them.

    Raises:
        FileFormatError: it cannot be read, or is longer than ``limit``.
    """
    try:
        with Path(path).open("rb") as file:
            data = file.read(limit + 1)
    except OSError as exc:
        raise FileFormatError(f"{path}: cannot read the file: {exc.strerror or exc}") from exc
    if len(data) > limit:
        raise FileFormatError(f"{path}: the file is longer than {limit:,} bytes")
    return data


def decode(data: bytes, source: str) -> str:
    """``data`` as UTF-8 text.

    Raises:
        FileFormatError: not UTF-8; the message names the offset of the first bad byte.
    """
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise FileFormatError(
            f"{source}: not UTF-8 text: byte 0x{data[exc.start]:02x} at offset {exc.start} "
            f"(line {line})"
        ) from None


def read_text(path: str | Path, limit: int = MAX_FILE_BYTES) -> str:
    """The file's text (UTF-8, at most ``limit`` bytes).

    Raises:
        FileFormatError: it cannot be read, is too long, or is not UTF-8; the message
            names the file and why.
    """
    return decode(read_bytes(path, limit), str(path))


def _json_int(limit: int) -> Callable[[str], int | LongInteger]:
    most = len(str(limit))

    def parse(text: str) -> int | LongInteger:
        digits = len(text.lstrip("-"))
        return LongInteger(digits) if digits > most else int(text)

    return parse


def parse_json(text: str, source: str, int_limit: int = INT_LIMIT) -> Any:
    """JSON data from ``text``, checked by :func:`check_data` (integers up to ``int_limit``).

    Raises:
        FileFormatError: not JSON, nested too deeply, or a number out of range; the
            message names ``source`` and the line and column or the field.
    """
    try:
        data = json.loads(text, parse_int=_json_int(int_limit), parse_constant=float)
    except json.JSONDecodeError as exc:
        raise FileFormatError(
            f"{source}: not valid JSON (line {exc.lineno}, column {exc.colno}): {exc.msg}"
        ) from exc
    except RecursionError:
        raise FileFormatError(f"{source}: nested more than {MAX_DEPTH} levels deep") from None
    check_data(data, source, int_limit)
    return data


def parse_yaml(text: str, source: str) -> Any:
    """YAML data from ``text``: safe types only, no anchors or aliases.

    The data is then checked by :func:`check_data`.

    Raises:
        MissingExtraError: PyYAML is missing (the extra ``yaml``).
        FileFormatError: the text is not YAML, uses an anchor or an alias, nests too
            deeply, or holds a number out of range.
    """
    require(("yaml",), f"{source}: reading YAML")
    from triune._yaml import load

    data = load(text, source, MAX_DEPTH)
    check_data(data, source)
    return data


def check_data(data: Any, source: str, int_limit: int = INT_LIMIT) -> None:
    """Check parsed data: nesting depth, integers up to ``int_limit``, finite floats.

    Raises:
        FileFormatError: naming ``source`` and the place, such as ``behaviors[2].add[0]``.
    """
    stack: list[tuple[Any, str, int]] = [(data, "", 0)]
    while stack:
        value, where, depth = stack.pop()
        if isinstance(value, Mapping | list | tuple):
            if depth >= MAX_DEPTH:
                raise FileFormatError(
                    f"{source}: {where or 'the file'}: nested more than {MAX_DEPTH} levels deep"
                )
            items = value.items() if isinstance(value, Mapping) else enumerate(value)
            for key, item in items:
                if isinstance(value, Mapping):
                    _check_number(key, f"{where}: key" if where else "a key", source, int_limit)
                    place = f"{where}.{key}" if where else str(key)
                    if not isinstance(key, str):
                        place = f"{where}[{brief(key)}]"
                else:
                    place = f"{where}[{key}]"
                stack.append((item, place, depth + 1))
        else:
            _check_number(value, where or "the file", source, int_limit)


def _check_number(value: Any, where: str, source: str, limit: int) -> None:
    if isinstance(value, LongInteger):
        raise FileFormatError(
            f"{source}: {where}: an integer of {value.digits} digits is out of range "
            f"(at most ±{limit:,})"
        )
    if isinstance(value, bool):
        return
    if isinstance(value, int) and abs(value) > limit:
        raise FileFormatError(
            f"{source}: {where}: {brief(value)} is out of range (at most ±{limit:,})"
        )
    if isinstance(value, float) and not math.isfinite(value):
        raise FileFormatError(f"{source}: {where}: {value} is not a finite number")


ASCII_INTEGER = re.compile(r"[0-9]+")
"""Digits 0–9 only: what a code in a text file may be (``int()`` would also take
``1_0`` and digits of other scripts)."""

ASCII_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
"""A decimal number written with ASCII digits, a sign, a point and an exponent."""


def check_output(path: str | Path, suffixes: tuple[str, ...] | None = None) -> Path:
    """Check, before any work is done, that a file can be written at ``path``.

    The folder must exist and take a new file, ``path`` must not be a folder, and its
    suffix must be one of ``suffixes`` (when given). Nothing is left behind.

    Raises:
        ValidationError: naming the path and what is wrong with it.
    """
    target = Path(path)
    if target.is_dir():
        raise ValidationError(f"{target}: is a folder, not a file")
    suffix = target.suffix.lower()
    if suffixes is not None and suffix not in suffixes:
        raise ValidationError(
            f"{target}: cannot write a {suffix or 'suffix-less'} file; use {', '.join(suffixes)}"
        )
    folder = target.parent
    if not folder.exists():
        raise ValidationError(f"{target}: there is no folder {folder}")
    if not folder.is_dir():
        raise ValidationError(f"{target}: {folder} is not a folder")
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=f".{target.name}.", delete=True):
            pass
    except OSError as exc:
        raise ValidationError(
            f"{target}: cannot write in {folder}: {exc.strerror or exc}"
        ) from None
    return target


def write_whole(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` whole or not at all (through a partial file renamed over it)."""
    target = Path(path)
    partial = target.with_name(f".{target.name}.partial")
    try:
        partial.write_text(text, encoding="utf-8")
        os.replace(partial, target)
    finally:
        partial.unlink(missing_ok=True)
