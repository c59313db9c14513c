"""``triune assistive simulate``: days of a simulated user (a profile, or a real log)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

from triune._cli_tools import json_option, seed_option
from triune.assistive.agent import LearningAgent
from triune.assistive.users import (
    LAST_DAYS,
    PATHS,
    SHIPPED_PROFILES,
    SIMULATED_AGENTS,
    WRONG_COST,
    ConfidenceGate,
    PomdpAgent,
    SimulatedUser,
    UserProfile,
    load_activity_log,
    load_mapping,
    load_profile,
    routed,
    shipped_profile,
    simulate_days,
    summary,
    wolpaw_bits,
)
from triune.assistive.world import Agenda, Building, load_agenda, load_building
from triune.errors import ValidationError
from triune.glas import tree_text


def add_simulate_parser(commands: Any) -> None:
    """Add ``simulate`` to ``assistive``'s subcommands."""
    p = commands.add_parser(
        "simulate",
        help="days of a simulated user, helped by an agent",
        description="Simulate days of the user of a profile (its routine of wants and the "
        "accuracy of its brain-computer interface) at the menu screen, helped by an agent: "
        "none (no suggestions), thesis (the thesis' agent: room, time and agenda), markov1 "
        "(the want that most often followed the last one), ngram (counts of the last one to "
        "three wants, backing off to shorter ones), learning (GLAS learning the routine, its "
        "prediction advising the thesis' network), bayes (the user's true profile's most "
        "probable next want: the ceiling), oracle (the true next want), pomdp (the suggestion "
        "that saves the most interactions in expectation, or none; needs the extra pomdp). "
        "Prints a line a day; with --json one object a day, {day, wants, accepted, "
        "interactions, errors, suggested}, and a last line {summary: {agent, days, accept_rate, "
        "interactions_per_want, accept_rate_last_7_days}}.",
    )
    who = p.add_mutually_exclusive_group(required=True)
    who.add_argument(
        "--user",
        metavar="FILE",
        help="user profile (JSON), or the name of a shipped one: " + ", ".join(SHIPPED_PROFILES),
    )
    who.add_argument(
        "--log",
        metavar="FILE",
        help="a real user's activity log in the CASAS text format: each day's mapped "
        "activities, begun in time order, are that day's wants (needs --mapping)",
    )
    p.add_argument(
        "--mapping",
        metavar="FILE",
        help="JSON: each activity of --log → the building's want it stands for",
    )
    p.add_argument(
        "--start", metavar="ROOM", help="with --log: the room each day starts in (the first)"
    )
    p.add_argument("--building", help="building JSON file (default: Figure 4.4, reconstructed)")
    p.add_argument("--agent", required=True, choices=sorted(SIMULATED_AGENTS), help="who helps")
    p.add_argument(
        "--days",
        type=int,
        help="days to simulate (at least 7; with --log at most the log's, which is the default)",
    )
    seed_option(p, "the wants and the interface's errors")
    p.add_argument(
        "--sweep",
        type=float,
        metavar="PERIOD",
        help="the screen in automatic sweep mode, the box moving every PERIOD seconds: the "
        "user waits for it and only selects; each day also counts the periods waited and "
        "their seconds",
    )
    p.add_argument(
        "--wrong-cost",
        type=float,
        default=WRONG_COST,
        metavar="C",
        help="for --agent pomdp: what a wrong suggestion shown costs the user, in interactions "
        f"(reading it; default {WRONG_COST:g})",
    )
    p.add_argument(
        "--min-confidence",
        type=float,
        metavar="P",
        help="show a suggestion only when the agent's confidence in it is at least P (0 to "
        "1): the share of its counts, or its probability; for the predicting agents",
    )
    p.add_argument(
        "--path",
        choices=PATHS,
        help="for the predicting agents: the prediction shown as the suggestion (direct) or "
        "given to the thesis' network as advice, the network suggesting (network); by "
        "default learning takes the network's path and the others the direct one",
    )
    json_option(p, "one object per day, then a summary")
    p.set_defaults(handler=_simulate)


def user_profile(name: str, building: Building) -> UserProfile:
    """A profile file, or a shipped profile by name (when no such file exists)."""
    if name in SHIPPED_PROFILES and not os.path.exists(name):
        return shipped_profile(name, building)
    return load_profile(name, building)


def _user(args: argparse.Namespace, building: Building) -> tuple[SimulatedUser, Agenda | None, int]:
    """The simulated user (a profile, or a real log), its agenda, and the days to run."""
    if args.user is not None:
        if args.mapping is not None or args.start is not None:
            raise ValidationError("--mapping and --start go with --log, not --user")
        if args.days is None:
            raise ValidationError("--days is needed with --user")
        profile = user_profile(args.user, building)
        agenda = load_agenda(profile.agenda) if profile.agenda is not None else None
        return profile, agenda, args.days
    if args.mapping is None:
        raise ValidationError("--log needs --mapping (each activity → the building's want)")
    if args.start is not None and args.start not in building.room_names:
        rooms = ", ".join(building.room_names)
        raise ValidationError(f"--start must be a room of the building ({rooms}), got {args.start}")
    mapping = load_mapping(args.mapping, building)
    log = load_activity_log(args.log, mapping, building, start=args.start)
    days = len(log.wants) if args.days is None else args.days
    if days > len(log.wants) or days < LAST_DAYS:
        raise ValidationError(
            f"{args.log}: has {len(log.wants)} days with a mapped activity; --days must be "
            f"from {LAST_DAYS} to that, got {days}"
        )
    left = sum(log.unmapped.values())
    print(
        f"{log.name}: {len(log.wants)} days of mapped activities ({log.empty_days} days with "
        f"none left out); {left} activities the mapping does not name left out",
        file=sys.stderr,
    )
    return log, None, days


def _simulate(args: argparse.Namespace) -> int:
    if args.days is not None and args.days < LAST_DAYS:
        raise ValidationError(f"--days must be at least {LAST_DAYS}, got {args.days}")
    if args.sweep is not None and not args.sweep > 0:
        raise ValidationError(f"--sweep must be a period > 0 seconds, got {args.sweep}")
    building = load_building(args.building)
    user, agenda, args.days = _user(args, building)
    if not (args.wrong_cost >= 0 and args.wrong_cost < 1e6):
        raise ValidationError(f"--wrong-cost must be from 0 to 10^6, got {args.wrong_cost}")
    agent = SIMULATED_AGENTS[args.agent].for_user(building, agenda, user)
    if isinstance(agent, PomdpAgent):
        agent.wrong_cost = args.wrong_cost
    if args.path is not None:
        agent = routed(agent, args.path, building, agenda)
    if args.min_confidence is not None:
        agent = ConfidenceGate(agent, args.min_confidence)
    sweeping = args.sweep is not None
    days = simulate_days(user, building, agent, args.days, args.seed, sweep=sweeping)
    result = summary(args.agent, days)
    if args.json:
        for day in days:
            line: dict[str, Any] = day.to_json()
            if day.periods is not None:
                line["seconds"] = day.periods * args.sweep
            print(json.dumps(line))
        print(json.dumps({"summary": result}))
        return 0
    bits = wolpaw_bits(user.bci_accuracy)
    print(
        f"{user.name} with the agent {args.agent}, {args.days} days, seed {args.seed}; at "
        f"{user.bci_accuracy:.0%} accuracy a selection among 9 options carries {bits:.2f} bits"
    )
    print(f"{'day':>5}  {'wants':>5}  {'accepted':>8}  {'interactions':>12}  {'errors':>6}")
    for day in days:
        print(
            f"{day.day:>5}  {day.wants:>5}  {day.accepted:>8}  {day.interactions:>12}  "
            f"{day.errors:>6}"
        )
    print(
        f"a suggestion taken for {result['accept_rate']:.1%} of the wants "
        f"({result['accept_rate_last_7_days']:.1%} in the last {LAST_DAYS} days); "
        f"{result['interactions_per_want']:.2f} interactions a want"
    )
    if isinstance(agent, LearningAgent):
        learner = agent.learner
        print(f"the routine GLAS learned from the last {len(learner.days)} days:")
        print(tree_text(learner.tree))
    return 0
