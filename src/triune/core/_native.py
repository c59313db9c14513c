"""What the runtime's optional compiled build asks of its source.

The same modules run interpreted or compiled by mypyc (see CONTRIBUTING.md). Compiled, the
classes users subclass are native classes that allow interpreted subclasses, and their
getters are native. Interpreted, the hottest getters are C functions of the standard library
(:func:`operator.attrgetter`) instead, which the compiler cannot take: :func:`read_in_c`
puts them in place when the module is not compiled.
"""

from __future__ import annotations

from operator import attrgetter
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from mypy_extensions import mypyc_attr
else:
    try:
        from mypy_extensions import mypyc_attr
    except ImportError:  # an install without mypy: the decorator only speaks to the compiler

        def mypyc_attr(*attributes: str, **settings: object) -> Any:
            return lambda cls: cls


__all__ = ["mypyc_attr", "read_in_c"]


def read_in_c(cls: type, name: str, field: str, module_file: str) -> None:
    """Read property ``name`` of ``cls`` by a C getter of ``field``, unless the module is compiled.

    The property keeps its setter and its doc; ``module_file`` is the module's ``__file__``.
    """
    if not module_file.endswith(".py"):
        return
    declared = cls.__dict__[name]
    setattr(cls, name, property(attrgetter(field), declared.fset, doc=declared.__doc__))
