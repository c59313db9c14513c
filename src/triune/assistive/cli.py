"""``triune assistive``: suggestions for a user in a building, and pictures of both."""

from __future__ import annotations

import argparse
import contextlib
import datetime as dt
import json
import sys
from pathlib import Path
from typing import Any

from triune._cli_tools import (
    EXIT_FAILED,
    check_serving,
    help_handler,
    json_option,
    non_negative,
    serve,
    serving_arguments,
)
from triune._files import check_output
from triune._graphviz import FORMATS, render
from triune._seeding import derive_rng
from triune.assistive._simulate_cli import add_simulate_parser, user_profile
from triune.assistive._users_cli import add_users_parser
from triune.assistive.agent import MindSuggestionAgent, RoutineLearner
from triune.assistive.screen import HOLD, MAX_HOLD, Endpoint, ScreenServer, ScreenSession
from triune.assistive.world import (
    Building,
    building_dot,
    load_agenda,
    load_building,
    network_dot,
)
from triune.errors import ValidationError

MAX_ROUTINE_DAYS = 365
"""The most days ``screen --routine`` learns from."""


def add_parser(sub: Any) -> None:
    """Add ``assistive`` and its subcommands to the ``triune`` command's subparsers."""
    assistive = sub.add_parser(
        "assistive",
        help="the suggestion agent of chapter 4",
        description="The assistive suggestion agent: a wheelchair user in a smart building.",
    )
    assistive.set_defaults(handler=help_handler(assistive))
    commands = assistive.add_subparsers(dest="assistive_command", metavar="COMMAND")
    _add_suggest(commands)
    _add_screen(commands)
    add_simulate_parser(commands)
    add_users_parser(commands)
    _add_render(commands)


def _add_suggest(commands: Any) -> None:
    p = commands.add_parser(
        "suggest",
        help="the suggestions the agent makes",
        description="Run the suggestion agent (a mind) for a user in ROOM and print the "
        "suggestions it makes; with --json one object: "
        '{"suggestions": [{"step", "suggestion", "behavior"}], "trace": [... as triune bn run '
        "--json ...]}. --to plans the path to a room, --path gives it; --goal WATER sets the "
        "once-only goal DO_WATER; --agenda and --time make TIME_<action> true during its events.",
    )
    _add_user_arguments(p)
    p.add_argument("--steps", type=int, default=100, help="steps to run (default 100)")
    p.add_argument("--stream", help="also write each suggestion as a JSON line to this file")
    json_option(p, "the result")
    p.set_defaults(handler=_suggest)


def _add_screen(commands: Any) -> None:
    p = commands.add_parser(
        "screen",
        help="the user's menu screen in a web browser",
        description="Serve the user's screen (the 3×3 main menu of Figure 4.3) with the "
        "suggestion agent behind it, and print its address. Three channels drive it: move "
        "(key 1 or →), select (2 or Enter), cancel (3 or Esc). Selecting 'Go to' and a room "
        "starts a trip; the wheelchair reaches the next room every --travel-steps steps. "
        "A suggestion, once shown, holds: the agent's newer one replaces it only at the main "
        "menu, with the box at home and no input for --hold seconds. Every request needs the "
        "sign-in printed at start-up (a browser opens the sign-in address; a local driver sends "
        "Authorization: Bearer with the token of --token-file), and a command names the version "
        "of the view it acts on; other requests are refused.",
    )
    _add_user_arguments(p)
    serving_arguments(p, 8765)
    p.add_argument("--rate", type=float, default=10.0, help="agent steps a second (0: paused)")
    p.add_argument("--travel-steps", type=int, default=30, help="steps from room to room")
    p.add_argument(
        "--hold",
        type=float,
        default=HOLD,
        metavar="SECONDS",
        help=f"seconds without input, at the main menu with the box at home, before a newer "
        f"suggestion replaces the one shown (default {HOLD:g})",
    )
    p.add_argument("--log", help="write each event (selection, arrival, suggestion) as a JSON line")
    p.add_argument(
        "--sweep",
        type=float,
        metavar="PERIOD",
        help="automatic sweep: the box moves by itself every PERIOD seconds and the user only "
        "selects; Lock Screen stops it, a select starts it again",
    )
    p.add_argument(
        "--routine",
        metavar="PROFILE",
        help="a user profile (a file, or a shipped one's name): GLAS first learns its routine "
        "from --routine-days days drawn from it, then advises the agent after each action done, "
        "and the screen says which history a suggestion it predicted rests on",
    )
    p.add_argument(
        "--routine-days", type=int, default=14, help="days the routine is learned from (14)"
    )
    p.add_argument("--routine-seed", type=non_negative, default=0, help="seeds those days")
    p.set_defaults(handler=_screen)


def _add_render(commands: Any) -> None:
    p = commands.add_parser(
        "render",
        help="draw the building or the assembled network",
        description="Draw the building graph, or with --network the assembled behavior network "
        "(DO and GO groups, successor and conflicter links, as in Figure 4.6). Without -o the "
        "DOT text is printed.",
    )
    p.add_argument("--building", help="building JSON file (default: Figure 4.4, reconstructed)")
    p.add_argument("--network", action="store_true", help="draw the behavior network")
    p.add_argument("-o", "--output", help=".svg, .png, .pdf or .dot")
    p.set_defaults(handler=_render)


def _add_user_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--building", help="building JSON file (default: Figure 4.4, reconstructed)")
    p.add_argument("--at", required=True, metavar="ROOM", help="where the user is")
    route = p.add_mutually_exclusive_group()
    route.add_argument("--to", metavar="ROOM", help="plan the path to ROOM")
    route.add_argument("--path", nargs="+", metavar="ROOM", help="the rooms ahead, in order")
    p.add_argument("--goal", nargs="+", default=[], metavar="ACTION", help="objectives")
    p.add_argument("--agenda", help="iCalendar (.ics) file")
    p.add_argument("--time", help="the time for the agenda (ISO, e.g. 2026-03-02T12:30)")


def _agent(args: argparse.Namespace) -> MindSuggestionAgent:
    """The agent the user arguments describe: building, agenda, room, path, goals, time."""
    building = load_building(args.building)
    agenda = load_agenda(args.agenda) if args.agenda else None
    if args.time is not None and agenda is None:
        raise ValidationError("--time needs --agenda")
    agent = MindSuggestionAgent(building, agenda=agenda)
    agent.controller.at(args.at)
    if args.to:
        agent.controller.plan_to(args.to)
    elif args.path:
        agent.controller.set_path(args.path)
    agent.controller.add_objectives(args.goal)
    if args.time is not None:
        try:
            when = dt.datetime.fromisoformat(args.time)
        except ValueError:
            raise ValidationError(
                f"--time must be an ISO date and time, got {args.time!r}"
            ) from None
        if agenda is not None:
            agenda.actions_at(when)  # a time the agenda cannot answer for fails here, clearly
        agent.controller.set_time(when)
    return agent


def _suggest(args: argparse.Namespace) -> int:
    if args.steps < 0:
        raise ValidationError(f"--steps must be >= 0, got {args.steps}")
    if args.stream:
        check_output(args.stream)
    agent = _agent(args)
    with contextlib.ExitStack() as stack:
        if args.stream:
            agent.stream = stack.enter_context(Path(args.stream).open("w", encoding="utf-8"))
        agent.run(args.steps)
    mind = agent.mind
    if mind.failure_count:
        failure = mind.errors[0]
        print(f"triune: the agent failed: {failure}", file=sys.stderr)
        return EXIT_FAILED
    if args.json:
        print(json.dumps({"suggestions": agent.suggestions, "trace": list(agent.trace)}))
        return 0
    path = agent.controller.path
    print(
        f"user at {args.at}"
        + (f", path ahead {' → '.join(path)}" if path else "")
        + (f", goals {', '.join(args.goal)}" if args.goal else "")
        + f"; {args.steps} steps"
    )
    if not agent.suggestions:
        print("no suggestion")
    for s in agent.suggestions:
        print(f"step {s['step']:>4}  {s['suggestion']:<14} ({s['behavior']})")
    return 0


def _screen(args: argparse.Namespace) -> int:
    check_serving(args)
    if args.log:
        check_output(args.log)
    if args.sweep is not None and not args.sweep > 0:
        raise ValidationError(f"--sweep must be a period > 0 seconds, got {args.sweep}")
    if not 0 <= args.hold <= MAX_HOLD:
        raise ValidationError(f"--hold must be from 0 to {MAX_HOLD:g} seconds, got {args.hold}")
    sweeping = args.sweep is not None
    agent = _agent(args)
    learner = _learned_routine(args, agent.building) if args.routine else None
    session = ScreenSession(
        agent, travel_steps=args.travel_steps, sweep=sweeping, learner=learner, hold=args.hold
    )
    server = ScreenServer(
        session,
        endpoint=Endpoint.of(args),
        rate=args.rate,
        sweep_period=args.sweep if sweeping else 0.0,
    )
    with contextlib.ExitStack() as stack:
        if args.log:  # opened once everything else is known to be right
            session.log = stack.enter_context(Path(args.log).open("w", encoding="utf-8"))
        stack.enter_context(server)
        serve(server, args, f"screen at {server.url} (user at {session.room})")
    print(f"{session.step} steps, {session.screen.interactions} interactions")
    return 0


def _learned_routine(args: argparse.Namespace, building: Building) -> RoutineLearner:
    """A learner that has learned ``--routine-days`` days of the ``--routine`` profile."""
    if not 1 <= args.routine_days <= MAX_ROUTINE_DAYS:
        raise ValidationError(
            f"--routine-days must be from 1 to {MAX_ROUTINE_DAYS}, got {args.routine_days}"
        )
    user = user_profile(args.routine, building)
    learner = RoutineLearner(building.actions())
    rng = derive_rng(args.routine_seed, "assistive-user", user.name, "wants")
    for day in range(1, args.routine_days + 1):
        learner.record_day(user.day(day, rng))
    return learner


def _render(args: argparse.Namespace) -> int:
    if args.output is not None:
        check_output(args.output, FORMATS)
    building = load_building(args.building)
    dot = network_dot(building) if args.network else building_dot(building)
    if args.output is None:
        sys.stdout.write(dot)
        return 0
    rendered = render(dot, args.output)
    print(
        rendered.message,
        file=sys.stdout if rendered.drawn or args.output.endswith(".dot") else sys.stderr,
    )
    return 0
