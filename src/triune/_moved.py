"""Names that moved to another package, and the old paths that still find them for a release.

Each package that lost names ends with ``def __getattr__(name): return moved_name(__name__,
name)``; the old path then imports the name from its new package and warns with a
:class:`DeprecationWarning` naming it. This table is the one place the moves are listed.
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


def moved_name(package: str, name: str) -> object:
    """``name`` from its new package, with a warning; else the ``AttributeError`` Python gives.

    Raises:
        AttributeError: ``package`` never had ``name``.
    """
    new = MOVED.get(package, {}).get(name)
    if new is None:
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    warnings.warn(
        f"{package}.{name} moved to {new}.{name}; the old path goes in the next release",
        DeprecationWarning,
        stacklevel=3,
    )
    return getattr(importlib.import_module(new), name)
