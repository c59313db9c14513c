"""Pieces every ``triune`` subcommand group shares."""

from __future__ import annotations

import argparse
import contextlib
import os
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Protocol

from triune._checks import check_origin
from triune._files import check_output
from triune._parallel import check_dask
from triune.errors import ValidationError

EXIT_USAGE = 2
EXIT_FAILED = 1


def non_negative(text: str) -> int:
    """An argparse type: a whole number >= 0."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got {value}")
    return value


def positive(text: str) -> int:
    """An argparse type: a whole number >= 1."""
    value = non_negative(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a number >= 1, got {value}")
    return value


def help_handler(parser: argparse.ArgumentParser) -> Callable[[argparse.Namespace], int]:
    """A handler for a command group run without a subcommand: print its help, exit 2."""

    def handler(_args: argparse.Namespace) -> int:
        parser.print_help()
        return EXIT_USAGE

    return handler


def dask_address(text: str) -> str:
    """An argparse type: ``local:N`` or a Dask scheduler's address."""
    try:
        check_dask(text, "expected")
    except ValidationError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("expected: ")) from None
    return text


OptionCheck = Callable[[argparse.Namespace], None]
"""A check of a parsed option, run by :func:`check_options` before the command's handler."""


def _check_with_options(parser: argparse.ArgumentParser, check: OptionCheck) -> None:
    """Have :func:`check_options` run ``check`` for the commands of ``parser``."""
    checks: tuple[OptionCheck, ...] = parser.get_default("option_checks") or ()
    parser.set_defaults(option_checks=(*checks, check))


def check_options(args: argparse.Namespace) -> None:
    """Check the options the shared declarations added, once, before any work.

    Raises:
        ValidationError: naming the option and its value.
    """
    for check in getattr(args, "option_checks", ()):
        check(args)


def record_option(parser: argparse.ArgumentParser, what: str) -> None:
    """``--record FILE``: record ``what`` in a trace store (its folder checked before any work)."""
    parser.add_argument("--record", metavar="FILE", help=f"record {what} in a trace store")
    _check_with_options(parser, _check_record)


def _check_record(args: argparse.Namespace) -> None:
    if args.record:
        check_output(args.record)


def origin_option(parser: argparse.ArgumentParser) -> None:
    """``--allow-origin ORIGIN`` (repeatable): a viewer at ORIGIN may read the JSON routes."""
    parser.add_argument(
        "--allow-origin",
        action="append",
        metavar="ORIGIN",
        help="let pages at ORIGIN (for example http://localhost:3000, a MindViewer) read the "
        "JSON routes, signed in by the bearer token or ?token=; repeatable, none by default",
    )
    _check_with_options(parser, _check_origins)


def _check_origins(args: argparse.Namespace) -> None:
    for origin in args.allow_origin or ():
        check_origin(origin)


def tick_option(parser: argparse.ArgumentParser, when: str) -> None:
    """``--tick``: how long a tick of a mind in real time lasts, from 1 ms to an hour."""
    parser.add_argument(
        "--tick", type=float, default=0.1, help=f"{when}, seconds a tick lasts (default 0.1)"
    )
    _check_with_options(parser, _check_tick)


def _check_tick(args: argparse.Namespace) -> None:
    if not 0.001 <= args.tick <= 3600:  # the tick log's own bounds, said before any work
        raise ValidationError(f"--tick must be from 0.001 to 3600 seconds, got {args.tick}")


def seed_option(parser: argparse.ArgumentParser, what: str) -> None:
    """``--seed N``: a whole number >= 0, 0 by default, that seeds ``what``."""
    parser.add_argument("--seed", type=non_negative, default=0, help=f"seeds {what} (default 0)")


def json_option(parser: argparse.ArgumentParser, what: str) -> None:
    """``--json``: print ``what`` as JSON instead of text."""
    parser.add_argument("--json", action="store_true", help=f"print {what} as JSON")


def spread_arguments(parser: argparse.ArgumentParser, runs: str) -> None:
    """Add ``--jobs N`` and ``--dask ADDRESS``: where ``runs`` are made."""
    parser.add_argument(
        "--jobs",
        type=positive,
        default=1,
        metavar="N",
        help=f"local processes to spread {runs} over (default 1); the results do not depend on it",
    )
    parser.add_argument(
        "--dask",
        type=dask_address,
        metavar="ADDRESS",
        help=f"spread {runs} over a Dask cluster instead: a scheduler's address "
        "(tcp://host:8786) or local:N for N local workers (needs the extra 'dask')",
    )


def serving_arguments(parser: argparse.ArgumentParser, port: int) -> None:
    """Where a page is served, for how long, where its token goes (see :func:`check_serving`)."""
    parser.add_argument(
        "--port", type=int, default=port, help=f"port (default {port}; 0: any free one)"
    )
    parser.add_argument("--host", default="127.0.0.1", help="address (default 127.0.0.1)")
    parser.add_argument(
        "--allow-remote",
        action="store_true",
        help="allow --host to be an address other than loopback (other machines can reach it)",
    )
    parser.add_argument("--duration", type=float, help="serve this many seconds, then stop")
    parser.add_argument(
        "--token-file",
        metavar="PATH",
        help="write the session's token there (mode 600), for a local program that sends "
        "Authorization: Bearer TOKEN",
    )


def check_serving(args: argparse.Namespace) -> None:
    """Check the serving options before any work: a bad one is refused, nothing written.

    Raises:
        ValidationError: naming the option and the value.
    """
    if args.duration is not None and not args.duration >= 0:
        raise ValidationError(f"--duration must be >= 0 seconds, got {args.duration}")
    if args.token_file:
        check_output(args.token_file)


def write_private(path: str | Path, text: str) -> None:
    """Write ``text`` to a file only its owner can read."""
    descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(descriptor, "w", encoding="utf-8") as file:
        file.write(text)
    os.chmod(path, 0o600)


class Serving(Protocol):
    """A started page server: where it is, and how to sign in."""

    @property
    def url(self) -> str: ...

    @property
    def sign_in_url(self) -> str: ...

    @property
    def token(self) -> str: ...


def serve(
    server: Serving, args: argparse.Namespace, what: str, then: Callable[[], str] | None = None
) -> None:
    """Say where ``server`` is and how to sign in, then serve until ``--duration`` or Ctrl-C.

    ``what`` begins the first line ("screen at URL (user at ROOM3)"); the second gives the
    sign-in address, which holds the token; ``--token-file`` gets the token alone. A line
    ``then()`` says, once it can (in a thread of its own), comes after them.
    """
    if args.token_file:
        write_private(args.token_file, server.token + "\n")
    print(f"{what}; Ctrl-C stops", flush=True)
    print(f"sign in at {server.sign_in_url}", flush=True)
    if then is not None:
        threading.Thread(target=lambda: print(then(), flush=True), daemon=True).start()
    with contextlib.suppress(KeyboardInterrupt):
        wait_interruptibly(args.duration)


def wait_interruptibly(seconds: float | None, slice_seconds: float = 0.1) -> None:
    """Wait ``seconds`` (forever if None) in slices, so that Ctrl-C always ends the wait.

    A signal that arrives just before the main thread blocks on a lock is recorded but does
    not wake it: one untimed wait then never returns (seen under load). Waking every slice
    lets the interpreter run the pending handler, so Ctrl-C is late by at most a slice.
    """
    deadline = None if seconds is None else time.monotonic() + seconds
    while True:
        left = slice_seconds if deadline is None else deadline - time.monotonic()
        if left <= 0:
            return
        time.sleep(min(left, slice_seconds))
