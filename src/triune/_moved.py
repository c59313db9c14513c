"""Names that moved to another package, and the old paths that still find them for a release.

Each package that lost names ends with ``def __getattr__(name): return moved_name(__name__,
name)``; the old path then imports the name from its new package and warns with a
:class:`DeprecationWarning` naming it. Two tables are the one place the moves are listed:
``MOVED``, name by name, and ``SPLIT``, the packages split into subpackages (every name a
subpackage exports is found at the old path).
"""

from __future__ import annotations

import importlib
import warnings

MOVED: dict[str, dict[str, str]] = {
    "triune.core": dict.fromkeys(
        (
            "CycleRecord",
            "RecordedEvent",
            "TraceReader",
            "TraceRecorder",
            "Tracer",
            "Write",
            "format_cycle",
        ),
        "triune.trace",
    )
    | dict.fromkeys(
        ("PersistentMemoryObject", "RedisStore", "SharedMemoryObject", "SqliteStore"),
        "triune.stores",
    ),
}
"""Per old package, each moved name and the package that now holds it."""


SPLIT: dict[str, tuple[str, ...]] = {
    "triune.assistive": (
        "triune.assistive.world",
        "triune.assistive.agent",
        "triune.assistive.screen",
        "triune.assistive.users",
    ),
}
"""Packages split into subpackages: the old path finds every name they export."""


def _new_home(package: str, name: str) -> str | None:
    new = MOVED.get(package, {}).get(name)
    if new is not None:
        return new
    for sub in SPLIT.get(package, ()):
        if name in getattr(importlib.import_module(sub), "__all__", ()):
            return sub
    return None


def moved_name(package: str, name: str) -> object:
    """``name`` from its new package, with a warning; else the ``AttributeError`` Python gives.

    Raises:
        AttributeError: ``package`` never had ``name``.
    """
    new = _new_home(package, name)
    if new is None:
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    warnings.warn(
        f"{package}.{name} moved to {new}.{name}; the old path goes in the next release",
        DeprecationWarning,
        stacklevel=3,
    )
    return getattr(importlib.import_module(new), name)
