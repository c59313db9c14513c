"""The optional extras: which modules each one brings, and a clear error when one is missing."""

from __future__ import annotations

import importlib.util
from collections.abc import Iterable

from triune.errors import MissingExtraError

EXTRAS: dict[str, tuple[str, ...]] = {
    "plot": ("matplotlib",),
    "yaml": ("yaml",),
    "gym": ("gymnasium", "jsonschema"),
    "stats": ("scipy",),
    "redis": ("redis",),
    "agenda": ("icalendar", "recurring_ical_events"),
    "web": ("starlette", "uvicorn"),
    "baselines": ("torch", "gymnasium"),
    "fast": ("numba",),
    "dask": ("distributed",),
    "popgym": ("popgym", "gymnasium"),
    "pomdp": ("pomdp_py",),
    "minigrid": ("minigrid", "gymnasium"),
}
"""Each extra of ``pip install 'triune[...]'`` and the modules it installs."""


def missing(extras: Iterable[str]) -> list[str]:
    """The extras among ``extras`` with a module that cannot be imported (none is imported)."""
    out = []
    for extra in dict.fromkeys(extras):
        for module in EXTRAS[extra]:
            try:
                found = importlib.util.find_spec(module) is not None
            except (ImportError, ValueError):  # a module set to None in sys.modules
                found = False
            if not found:
                out.append(extra)
                break
    return out


def require(extras: Iterable[str], what: str) -> None:
    """Check that ``extras`` are installed.

    Raises:
        MissingExtraError: some are not; the message names ``what`` needs them and how
            to install them, in one line.
    """
    absent = missing(extras)
    if absent:
        names = ", ".join(f"'{e}'" for e in absent)
        plural = "s" if len(absent) > 1 else ""
        raise MissingExtraError(
            f"{what} needs the extra{plural} {names}: pip install 'triune[{','.join(absent)}]'"
        )
