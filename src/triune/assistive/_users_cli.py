"""``triune assistive users generate``: seeded user profiles of a given order, as files."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from triune._cli_tools import help_handler, seed_option
from triune._files import write_whole
from triune.assistive.users import (
    BCI_ACCURACY,
    CONCENTRATION,
    ORDERS,
    PHASE_DAYS,
    WANTS,
    WANTS_PER_DAY,
    generate_profiles,
)
from triune.assistive.world import load_building
from triune.errors import ValidationError


def add_users_parser(commands: Any) -> None:
    """Add ``users`` and its ``generate`` subcommand to ``assistive``'s subcommands."""
    users = commands.add_parser(
        "users",
        help="simulated users' profiles",
        description="Simulated users' profiles, for `assistive simulate --user FILE`.",
    )
    users.set_defaults(handler=help_handler(users))
    sub = users.add_subparsers(dest="users_command", metavar="COMMAND")
    p = sub.add_parser(
        "generate",
        help="write seeded profiles of order 1, 2 or 3",
        description="Write COUNT seeded profiles whose next want depends on the last ORDER "
        "wants: each row of the routine (the day's start, and every history of 1 to ORDER "
        "wants) drawn from a symmetric Dirichlet distribution; a lower concentration makes "
        "one want dominate each row. The files are named after the profiles "
        "(order<K>-<seed>-<i>.json).",
    )
    p.add_argument("--order", type=int, required=True, choices=ORDERS, help="how many wants back")
    p.add_argument("--count", type=int, required=True, help="how many users")
    seed_option(p, "the users")
    p.add_argument("--building", help="building JSON file (default: Figure 4.4, reconstructed)")
    p.add_argument(
        "--concentration",
        type=float,
        default=CONCENTRATION,
        help=f"the rows' Dirichlet concentration (default {CONCENTRATION:g})",
    )
    p.add_argument(
        "--wants", type=int, default=WANTS, help=f"actions each user wants (default {WANTS})"
    )
    p.add_argument(
        "--wants-per-day", type=int, default=WANTS_PER_DAY, help=f"(default {WANTS_PER_DAY})"
    )
    p.add_argument(
        "--bci-accuracy", type=float, default=BCI_ACCURACY, help=f"(default {BCI_ACCURACY:g})"
    )
    p.add_argument(
        "--phases", type=int, default=1, help="routines in turn, each drawn anew (default 1)"
    )
    p.add_argument(
        "--phase-days",
        type=int,
        default=PHASE_DAYS,
        help=f"days each routine lasts (default {PHASE_DAYS})",
    )
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder to write to")
    p.set_defaults(handler=_generate)


def _generate(args: argparse.Namespace) -> int:
    building = load_building(args.building)
    profiles = generate_profiles(
        args.order,
        args.count,
        args.seed,
        building,
        concentration=args.concentration,
        wants=args.wants,
        wants_per_day=args.wants_per_day,
        bci_accuracy=args.bci_accuracy,
        phases=args.phases,
        phase_days=args.phase_days,
    )
    folder = Path(args.output)
    if folder.exists() and not folder.is_dir():
        raise ValidationError(f"{folder}: is not a folder")
    if not folder.parent.is_dir():
        raise ValidationError(f"{folder}: there is no folder {folder.parent}")
    paths = [folder / f"{data['name']}.json" for data in profiles]
    taken = [p for p in paths if p.exists()]
    if taken:
        raise ValidationError(f"{taken[0]}: exists already (nothing was written)")
    folder.mkdir(exist_ok=True)
    for path, data in zip(paths, profiles, strict=True):
        write_whole(path, json.dumps(data, indent=2) + "\n")
    print(f"wrote {len(paths)} profiles of order {args.order} to {folder}")
    return 0
