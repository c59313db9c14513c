"""Stand-ins for the environments' names when Gymnasium is not installed.

``triune.envs`` exports the same names with or without the extra ``gym``; without it, each
name that needs Gymnasium is one of these, which raises :class:`~triune.errors.MissingExtraError`
when it is used (made or called), naming the extra.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any, NoReturn

from triune._extras import require


def _refuse(name: str) -> NoReturn:
    require(("gym",), f"triune.envs.{name}")
    raise AssertionError(f"{name} is a stand-in, but the extra 'gym' is installed")


def needs_gym_class(name: str) -> type:
    """A class that cannot be made without Gymnasium."""

    def __new__(cls: type, *args: Any, **kwargs: Any) -> NoReturn:  # noqa: N807
        _refuse(name)

    return type(name, (), {"__new__": __new__, "__doc__": f"{name}: needs the extra 'gym'."})


def needs_gym_function(name: str) -> Callable[..., NoReturn]:
    """A function that cannot run without Gymnasium."""

    def refuse(*args: Any, **kwargs: Any) -> NoReturn:
        _refuse(name)

    refuse.__name__ = refuse.__qualname__ = name
    refuse.__doc__ = f"{name}: needs the extra 'gym'."
    return refuse


def stand_ins(classes: Iterable[str], functions: Iterable[str]) -> dict[str, Any]:
    """A stand-in for each of ``classes`` and ``functions``, by name."""
    out: dict[str, Any] = {name: needs_gym_class(name) for name in classes}
    out.update({name: needs_gym_function(name) for name in functions})
    return out
