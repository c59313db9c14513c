"""Objects that hold something open (a file, a connection, a thread) and close it on leaving."""

from __future__ import annotations

from types import TracebackType
from typing import TYPE_CHECKING, Self


class Closing:
    """A ``with`` block for an object with a ``close()`` method: it closes on leaving."""

    if TYPE_CHECKING:  # each subclass's own

        def close(self) -> None: ...

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        value: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()
