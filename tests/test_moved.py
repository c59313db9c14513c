"""Names that moved: the old path finds each for a release, warning with the new one."""

from __future__ import annotations

import importlib

import pytest

from triune._moved import MOVED, SPLIT

SPLIT_NAMES = [
    (old, name, sub)
    for old, subs in SPLIT.items()
    for sub in subs
    for name in importlib.import_module(sub).__all__
]


@pytest.mark.parametrize(
    ("old", "name", "new"),
    [(old, name, new) for old, names in MOVED.items() for name, new in names.items()] + SPLIT_NAMES,
)
def test_an_old_path_warns_and_gives_the_same_object(old: str, name: str, new: str) -> None:
    with pytest.warns(DeprecationWarning, match=rf"{old}\.{name} moved to {new}\.{name}"):
        found = getattr(importlib.import_module(old), name)
    assert found is getattr(importlib.import_module(new), name)
    assert name in importlib.import_module(new).__all__
    assert name not in importlib.import_module(old).__all__


def test_a_name_that_never_was_is_an_attribute_error() -> None:
    import triune.core

    with pytest.raises(AttributeError, match=r"module 'triune\.core' has no attribute 'Nothing'"):
        triune.core.Nothing  # noqa: B018
