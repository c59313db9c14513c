"""Whether an experiment's summary is finished prose whose numbers come from its results.

An experiment writes its summary from its numbers; a number typed into the prose by hand goes
stale when the results change. :func:`unsourced_numbers` finds each number of the prose that
is none of the experiment's numbers (``results.json``), as printed at its precision; the
figures, tables, sections and years the prose cites are not results and are left alone.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from typing import Any

_CODE = re.compile(r"```.*?```|`[^`\n]*`", re.DOTALL)
_PLACEHOLDER = re.compile(r"\{[A-Za-z_][\w.\[\]'\"]*(?:![rsa])?(?::[^{}\n]*)?\}")
_DOUBLED = re.compile(r"\b([A-Za-z]{2,})\s+\1\b", re.IGNORECASE)
_NUMBER = re.compile(
    r"(?<![\w.\-–/^])(?P<whole>\d{1,3}(?:,\d{3})+|\d+)(?:\.(?P<decimals>\d+))?"
    r"(?P<percent>\s?%)?(?![\w⁰¹²³⁴⁵⁶⁷⁸⁹⁻\-–]|\.\d)"
)
_CITED = re.compile(
    r"(?:figures?|tables?|sections?|expressions?|algorithms?|chapters?|footnotes?|equations?|§)"
    r"\s*(?:\d+(?:\.\d+)*\s*(?:,|and|or|–|to)\s*)*$",
    re.IGNORECASE,
)


def prose_problems(markdown: str) -> list[str]:
    """What is unfinished in ``markdown``'s prose (code spans and blocks aside).

    A placeholder left unformatted (an f-string without its ``f``) and a word twice in a row.
    """
    prose = _CODE.sub(" ", markdown)
    found = [f"an unformatted placeholder {m.group(0)}" for m in _PLACEHOLDER.finditer(prose)]
    found += [f"a doubled word {m.group(0)!r}" for m in _DOUBLED.finditer(prose)]
    return found


def _leaves(value: Any) -> Iterator[float]:
    """Every number in a JSON value, and the length of every list in it."""
    if isinstance(value, bool):
        return
    if isinstance(value, int | float):
        yield float(value)
    elif isinstance(value, str):
        for m in _NUMBER.finditer(value):
            yield _value(m)
    elif isinstance(value, dict):
        for item in value.values():
            yield from _leaves(item)
    elif isinstance(value, list | tuple):
        yield float(len(value))
        for item in value:
            yield from _leaves(item)


def _value(match: re.Match[str]) -> float:
    whole = match.group("whole").replace(",", "")
    decimals = match.group("decimals")
    return float(f"{whole}.{decimals}" if decimals else whole)


def _printed(value: float, decimals: int, target: float) -> bool:
    """Whether ``value`` printed with ``decimals`` decimals reads ``target``."""
    return abs(round(value, decimals) - target) < 0.5 * 10.0**-decimals * 1e-6 + 1e-12


def unsourced_numbers(markdown: str, sources: Iterable[Any]) -> list[str]:
    """The numbers of ``markdown``'s prose that none of ``sources`` prints as.

    ``sources`` are JSON values (the experiment's numbers, its checks' references and values);
    a prose number matches a source number whose magnitude rounds to it at the prose's
    precision (a percentage, a source fraction times 100; the prose's words give the sign).
    Numbers in code spans, years, and numbers that name a figure, table, section, expression,
    algorithm or chapter are not checked.
    """
    known = sorted({abs(v) for source in sources for v in _leaves(source)})  # words give signs
    prose = _CODE.sub(" ", markdown)
    found = []
    for m in _NUMBER.finditer(prose):
        target = _value(m)
        decimals = len(m.group("decimals") or "")
        if _CITED.search(prose[max(0, m.start() - 40) : m.start()]):
            continue
        if decimals == 0 and 1900 <= target <= 2099:
            continue  # a year
        candidates = [v * 100 for v in known] if m.group("percent") else known
        if not any(_printed(v, decimals, target) for v in candidates + known):
            found.append(m.group(0).strip())
    return found
