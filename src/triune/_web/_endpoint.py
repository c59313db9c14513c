"""Where a page is served and to whom: its address, its port, and the token that signs in."""

from __future__ import annotations

import argparse
from dataclasses import dataclass


@dataclass(frozen=True)
class Endpoint:
    """Where a page server listens, and how one signs in to it.

    Attributes:
        host: The address to listen on (loopback unless ``allow_remote``).
        port: The port (0: any free one; the server's ``url`` says which).
        allow_remote: Allow listening on an address other than loopback.
        token: The token that signs in (``None``: a new random one, the server's ``token``).
    """

    host: str = "127.0.0.1"
    port: int = 0
    allow_remote: bool = False
    token: str | None = None

    @classmethod
    def of(cls, args: argparse.Namespace) -> Endpoint:
        """The endpoint of a command's ``--host``, ``--port`` and ``--allow-remote``."""
        return cls(host=args.host, port=args.port, allow_remote=args.allow_remote)
