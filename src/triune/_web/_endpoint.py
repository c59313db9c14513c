"""Where a page is served and to whom: its address, its port, and the token that signs in."""

from __future__ import annotations

import argparse
import dataclasses
import warnings
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Endpoint:
    """Where a page server listens, and how one signs in to it.

    Attributes:
        host: The address to listen on (loopback unless ``allow_remote``).
        port: The port (0: any free one; the server's ``url`` says which).
        allow_remote: Allow listening on an address other than loopback.
        token: The token that signs in (``None``: a new random one, the server's ``token``).
        allow_origins: Origins of other pages that may read the server's read-only JSON
            routes (CORS; none by default). Only servers that have such routes take them.
    """

    host: str = "127.0.0.1"
    port: int = 0
    allow_remote: bool = False
    token: str | None = None
    allow_origins: tuple[str, ...] = ()

    @classmethod
    def of(cls, args: argparse.Namespace) -> Endpoint:
        """The endpoint of ``--host``, ``--port``, ``--allow-remote`` and ``--allow-origin``."""
        origins = tuple(getattr(args, "allow_origin", None) or ())
        return cls(
            host=args.host, port=args.port, allow_remote=args.allow_remote, allow_origins=origins
        )

    @classmethod
    def given(cls, endpoint: Endpoint | None, old: dict[str, Any], who: str) -> Endpoint:
        """``endpoint``, with what the deprecated keywords ``old`` (``host=`` and so on) give.

        Raises:
            TypeError: ``old`` holds a keyword that is not one of the endpoint's fields.
        """
        fields = [f.name for f in dataclasses.fields(cls)]
        unknown = sorted(set(old) - set(fields))
        if unknown:
            raise TypeError(f"{who}() got an unexpected keyword argument {unknown[0]!r}")
        if old:
            warnings.warn(
                f"{who}({', '.join(f'{k}=...' for k in old)}) is deprecated and goes in the "
                "next release: pass endpoint=Endpoint(...)",
                DeprecationWarning,
                stacklevel=3,
            )
        return dataclasses.replace(endpoint or cls(), **old)
