"""Pieces every ``triune`` subcommand group shares."""

from __future__ import annotations

import argparse
from collections.abc import Callable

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
