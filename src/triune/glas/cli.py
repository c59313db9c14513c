"""``triune glas``: fitness, learn, run, render and exhaustive search of solution trees."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from triune._cli_tools import (
    help_handler,
    json_option,
    record_option,
    seed_option,
    spread_arguments,
)
from triune._files import check_output, write_whole
from triune._graphviz import FORMATS, render
from triune._limits import clip
from triune._parallel import spread
from triune.errors import ValidationError
from triune.glas._alphabets import ALPHABETS, alphabet_names, parse_stimuli
from triune.glas._cli_online import run_online
from triune.glas._events import load_events
from triune.glas._exhaustive import exhaustive, tree_count
from triune.glas._learn import LearnResult, NodeResult, parse_nodes, parse_seeds, sweep
from triune.glas._methods import METHODS
from triune.glas._profile import PROFILE_NAMES, PUBLISHED, WalkProfile, walk_profile
from triune.glas._render import tree_dot, tree_text
from triune.glas._tree import SolutionTree
from triune.glas._walk import fitness, walk


def add_parser(sub: Any) -> None:
    """Add ``glas`` and its subcommands to the ``triune`` command's subparsers."""
    glas = sub.add_parser(
        "glas",
        help="GLAS solution trees: fitness, learn, run, render",
        description="Evaluate, learn, run and draw GLAS solution trees (thesis chapter 5).",
    )
    glas.set_defaults(handler=help_handler(glas))
    commands = glas.add_subparsers(dest="glas_command", metavar="COMMAND")
    _add_fitness_and_learn(commands)
    _add_run_and_render(commands)
    _add_online(commands)
    _add_exhaustive(commands)


def _add_fitness_and_learn(commands: Any) -> None:
    p = commands.add_parser(
        "fitness",
        help="the fitness of a tree on events",
        description="Walk TREE over the events and print its fitness; with --json: "
        '{"fitness": f, "reward": ρ, "actions": [...], "nodes": [... 1-based]}.',
    )
    p.add_argument("--tree", required=True, help="tree JSON file")
    p.add_argument("--events", required=True, help="events CSV file")
    _profile_option(p)
    json_option(p, "the result")
    p.set_defaults(handler=_fitness)

    p = commands.add_parser(
        "learn",
        help="learn the best tree for each N from events",
        description="Search the best tree of each N for the events and print the results; "
        'with --json: {"results": [{"nodes": N, "fitness": f, "tree": {...}}, ...], '
        '"best": {...}}; a sweep over several seeds or optimizers prints a line a run, and '
        'with --json {"runs": [{"optimizer", "seed", "results", "best"}, ...]}. Optimizers: '
        + "; ".join(f"{m.name}: {m.summary}" for m in METHODS.values()),
    )
    p.add_argument("events", metavar="EVENTS", help="events CSV file")
    p.add_argument("--nodes", default="2-9", help="N to search: 7, 2-9 or 3,5,7 (default 2-9)")
    p.add_argument(
        "--optimizer",
        default="default",
        help="learning method, or several separated by commas for a sweep (default: default)",
    )
    _profile_option(p)
    _alphabet_option(p)
    seed_option(p, "the search, or the agent and its environment")
    p.add_argument(
        "--seeds",
        help="a sweep over seeds instead: 0-19, 3 or 0,5,7 (each optimizer × seed × N is one run)",
    )
    spread_arguments(p, "the searches")
    p.add_argument("-o", "--output", help="write the best tree's JSON there (one run only)")
    json_option(p, "the result")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(handler=_learn)


def _add_run_and_render(commands: Any) -> None:
    p = commands.add_parser(
        "run",
        help="the action a tree chooses for each stimulus",
        description="Walk TREE over a sequence of stimuli (names or codes) and print the "
        "answering node and the action for each.",
    )
    p.add_argument("tree", metavar="TREE", help="tree JSON file")
    p.add_argument("--stimuli", required=True, help="comma-separated stimuli, e.g. 1,B,A,X")
    _profile_option(p)
    json_option(p, "the result")
    p.set_defaults(handler=_run)

    p = commands.add_parser(
        "render",
        help="draw a tree (text, or Graphviz as in Figure 5.9)",
        description="Print TREE as text, or draw it: -o out.svg, .png, .pdf (Graphviz's dot) "
        "or .dot. Without Graphviz the DOT text is written instead, and the command says so.",
    )
    p.add_argument("tree", metavar="TREE", help="tree JSON file")
    p.add_argument("-o", "--output", help=".svg, .png, .pdf, .dot or .txt")
    p.add_argument("--title", help="a title")
    p.set_defaults(handler=_render)


def _add_online(commands: Any) -> None:
    p = commands.add_parser(
        "online",
        help="learn a task from scratch by acting in it (chapter 6)",
        description="Run the on-line GLAS agent of Figure 6.1 in stepped mode: it acts in the "
        "environment, bundles events and learns a new tree every N_e events. Prints, per "
        "learning iteration, the normalized fitness F_i, the N chosen, the exploration rate and "
        "the greedy accuracy on a fresh evaluation stream; with --json one object per line: "
        '{"iteration", "events", "normalized_fitness", "nodes", "exploration", "accuracy", '
        '"target_accuracy", "tree"}.',
    )
    p.add_argument("--env", default="triune/OneTwoAX-v0", help="Gymnasium environment id")
    p.add_argument(
        "--generator",
        choices=["thesis", "standard"],
        help="1-2-AX stimulus generator (default: thesis)",
    )
    p.add_argument("--events", type=int, default=1000, help="events to run (default 1000)")
    p.add_argument("--every", type=int, default=100, help="N_e, events per iteration (100)")
    seed_option(p, "the search, or the agent and its environment")
    p.add_argument(
        "--seeds",
        help="a sweep: one agent per seed (0-19, 3 or 0,5,7), a summary line each; with --json "
        '{"seed", "events", "iterations": [...]} per line',
    )
    spread_arguments(p, "the sweep's agents")
    _profile_option(p)
    p.add_argument("--epsilon-start", type=float, default=1.0, help="ε before the first tree")
    p.add_argument("--epsilon-decay", type=float, default=0.7, help="ε factor per iteration")
    p.add_argument("--epsilon-floor", type=float, default=0.02, help="smallest ε")
    p.add_argument("--checkpoint", help="save the agent there at the end")
    p.add_argument("--resume", help="continue from a checkpoint (then --events counts in total)")
    json_option(p, "one object per iteration")
    record_option(p, "every event")
    p.set_defaults(handler=run_online)


def _add_exhaustive(commands: Any) -> None:
    p = commands.add_parser(
        "exhaustive",
        help="the optimum over every tree of N nodes (small N)",
        description="Evaluate every tree of N nodes (with the best actions) and print the "
        "optimum: the oracle the learners are checked against. (N−1)!·S^(N−1) trees.",
    )
    p.add_argument("events", metavar="EVENTS", help="events CSV file")
    p.add_argument("--nodes", type=int, required=True, help="N")
    _profile_option(p)
    _alphabet_option(p)
    json_option(p, "the result")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(handler=_exhaustive)


def _profile_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--profile",
        type=_shipped_profile,
        default=PUBLISHED,
        metavar="{" + ",".join(PROFILE_NAMES) + "}",
        help="walk and fitness semantics (default: published)",
    )


def _alphabet_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--alphabet",
        choices=list(ALPHABETS),
        default="1-2-AX",
        help="stimulus and action names: 1-2-AX (U 1 2 A B X Y; I L R, the "
        "default), standard (adds C and Z) or codes",
    )


def _shipped_profile(name: str) -> WalkProfile:
    """``--profile``: a shipped profile's name, read here once."""
    try:
        return walk_profile(name)
    except ValidationError:
        raise argparse.ArgumentTypeError(
            f"invalid choice: {name!r} (choose from {', '.join(PROFILE_NAMES)})"
        ) from None


def _fitness(args: argparse.Namespace) -> int:
    tree = SolutionTree.load(args.tree)
    events = load_events(args.events)
    if (
        events.stimuli.size
        and tree.n_stimuli is not None
        and events.stimuli.max() >= tree.n_stimuli
    ):
        raise ValidationError(f"{args.events}: stimulus codes beyond the tree's {tree.n_stimuli}")
    result = fitness(tree, events, args.profile)
    if args.json:
        print(
            json.dumps(
                {
                    "fitness": result.fitness,
                    "reward": result.reward,
                    "actions": result.actions,
                    "nodes": result.nodes,
                }
            )
        )
        return 0
    print(f"fitness {result.fitness:.4f} ({args.profile} profile)")
    print(
        f"reward ρ {result.reward:g} over {len(events)} events; {result.n_start} start nodes; "
        f"{result.n_intermediate_events} events answered by intermediate nodes"
    )
    print("actions " + " ".join(tree.action_name(a) for a in result.actions))
    print("nodes   " + " ".join(str(n) for n in result.nodes))
    return 0


def _learn(args: argparse.Namespace) -> int:
    from triune._progress import Progress

    optimizers = _optimizers(args.optimizer)
    seeds = parse_seeds(args.seeds) if args.seeds is not None else [args.seed]
    one = len(optimizers) == 1 and len(seeds) == 1 and args.seeds is None
    if args.output:
        if not one:
            raise ValidationError(
                "-o writes one tree: a sweep over seeds or optimizers has one a run (use --json)"
            )
        check_output(args.output, (".json",))
    events = load_events(args.events)
    nodes = parse_nodes(args.nodes)
    stimulus_names, action_names, n_stimuli, n_actions = alphabet_names(args.alphabet, events)
    progress = Progress(enabled=not args.quiet)
    runs = len(nodes) * len(optimizers) * len(seeds)
    task = progress.task(f"learning N={args.nodes}", total=runs)

    def report(result: NodeResult) -> None:
        task.advance()

    with task, spread(args.jobs, args.dask) as mapper:
        results = sweep(
            events,
            nodes,
            optimizers=optimizers,
            profile=args.profile,
            seeds=seeds,
            n_stimuli=n_stimuli,
            n_actions=n_actions,
            stimulus_names=stimulus_names,
            action_names=action_names,
            map=mapper,
            progress=report,
        )
    if not one:
        return _print_sweep(results, args.json)
    (result,) = results
    if args.output:
        result.best.tree.save(args.output)
    if args.json:
        print(json.dumps(result.to_json()))
        return 0
    print(f"{'N':>3}  {'fitness':>9}  {'seconds':>8}  {'evaluations':>11}")
    for r in result.results:
        print(f"{r.nodes:>3}  {r.fitness:>9.4f}  {r.seconds:>8.3f}  {r.evaluations:>11,}")
    best = result.best
    print()
    print(
        tree_text(
            best.tree,
            f"best: N = {best.nodes}, fitness {best.fitness:.4f} "
            f"({result.method}, {args.profile} profile, seed {result.seed})",
        )
    )
    if args.output:
        print(f"\nwrote {args.output}")
    return 0


def _optimizers(text: str) -> list[str]:
    names = list(dict.fromkeys(part.strip() for part in text.split(",")))
    unknown = [name for name in names if name not in METHODS]
    if unknown:
        raise ValidationError(
            f"--optimizer: unknown {clip(repr(unknown[0]))}; choose from {', '.join(METHODS)}"
        )
    return names


def _print_sweep(results: tuple[LearnResult, ...], as_json: bool) -> int:
    if as_json:
        runs = [{"optimizer": r.method, "seed": r.seed, **r.to_json()} for r in results]
        print(json.dumps({"runs": runs}))
        return 0
    print(f"{'optimizer':<12}  {'seed':>6}  {'best N':>6}  {'fitness':>9}  {'seconds':>8}")
    for r in results:
        seconds = sum(n.seconds for n in r.results)
        print(
            f"{r.method:<12}  {r.seed:>6}  {r.best.nodes:>6}  {r.best.fitness:>9.4f}  "
            f"{seconds:>8.3f}"
        )
    return 0


def _run(args: argparse.Namespace) -> int:
    tree = SolutionTree.load(args.tree)
    stimuli = parse_stimuli(args.stimuli, tree)
    result = walk(tree, stimuli, args.profile)
    if args.json:
        print(json.dumps({"stimuli": stimuli, "actions": result.actions, "nodes": result.nodes}))
        return 0
    for s, node, action in zip(stimuli, result.nodes, result.actions, strict=True):
        print(f"{tree.stimulus_name(s):>4}  node {node:>2}  {tree.action_name(action)}")
    return 0


def _render(args: argparse.Namespace) -> int:
    if args.output is not None:
        check_output(args.output, (*FORMATS, ".txt"))
    tree = SolutionTree.load(args.tree)
    if args.output is None:
        print(tree_text(tree, args.title))
        return 0
    if Path(args.output).suffix.lower() == ".txt":
        write_whole(args.output, tree_text(tree, args.title) + "\n")
        print(f"wrote {args.output}")
        return 0
    rendered = render(tree_dot(tree, args.title), args.output)
    print(
        rendered.message,
        file=sys.stdout if rendered.drawn or args.output.endswith(".dot") else sys.stderr,
    )
    return 0


def _exhaustive(args: argparse.Namespace) -> int:
    from triune._progress import Progress

    events = load_events(args.events)
    stimulus_names, action_names, n_stimuli, n_actions = alphabet_names(args.alphabet, events)
    total = tree_count(args.nodes, n_stimuli)
    task = Progress(enabled=not args.quiet).task(f"exhaustive N={args.nodes}", total=total)
    with task:
        result = exhaustive(
            events,
            args.nodes,
            n_stimuli=n_stimuli,
            n_actions=n_actions,
            profile=args.profile,
            progress=lambda done: task.advance(done - task.done),
        )
    tree = result.tree.with_names(stimulus_names, action_names) if stimulus_names else result.tree
    if args.json:
        print(
            json.dumps(
                {
                    "nodes": args.nodes,
                    "fitness": result.fitness,
                    "optimal_trees": result.count,
                    "searched": result.searched,
                    "tree": tree.to_json(),
                }
            )
        )
        return 0
    print(
        f"N = {args.nodes}: optimum {result.fitness:.4f} ({args.profile} profile), reached by "
        f"{result.count:,} of {result.searched:,} trees"
    )
    print(tree_text(tree, "the first optimal tree"))
    return 0
