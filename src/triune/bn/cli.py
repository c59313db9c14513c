"""``triune bn``: run, render, explain and plot behavior network files."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from typing import Any

import numpy as np

from triune._checks import whole
from triune._cli_tools import help_handler, json_option, non_negative, record_option, seed_option
from triune._files import check_output
from triune.bn._check import check_network, network_warnings
from triune.bn._files import load_network, parse_network, read_network_data
from triune.bn._kept_file import keep_network_file
from triune.bn._recorder import PLOT_FORMATS, Recorder
from triune.bn._render import FORMATS, render, to_dot
from triune.bn._scenario import Scenario
from triune.bn._simulation import Simulation
from triune.errors import TriuneError
from triune.trace import TraceRecorder

WIDE = 8
"""Networks with more behaviors than this get a compact table."""


def add_parser(sub: Any) -> None:
    """Add ``bn`` and its subcommands to the ``triune`` command's subparsers."""
    bn = sub.add_parser(
        "bn",
        help="behavior networks: run, check, render, explain, plot",
        description="Run, draw and question soft-preconditions behavior networks "
        "described in YAML or JSON files.",
    )
    bn.set_defaults(handler=help_handler(bn))
    commands = bn.add_subparsers(dest="bn_command", metavar="COMMAND")
    _add_run_and_check(commands)
    _add_render_and_explain(commands)
    _add_plot(commands)


def _add_run_and_check(commands: Any) -> None:
    p = commands.add_parser(
        "run",
        help="run a network and print each step",
        description="Run the network of FILE (applying its timeline) and print each step: a "
        "table, or with --json one object per line: step (from 0), activation (every behavior "
        "at the end of the step, the winner reset to 0), theta (θ_now after the step), "
        "selected, selected_activation, state. For an extended network (mode: extended) "
        "selected and selected_activation list every behavior that ran and state maps each "
        "proposition to its truth value.",
    )
    p.add_argument("file", metavar="FILE", help="network file (.yaml, .yml or .json)")
    p.add_argument("--steps", type=non_negative, default=20, help="steps to run (default 20)")
    json_option(p, "one object per step")
    record_option(p, "every step, with its terms,")
    _simulate_option(p, "; prints state_after")
    p.set_defaults(handler=_run)

    p = commands.add_parser(
        "check",
        help="list a network file's errors, then what is likely a mistake",
        description="Check the network of FILE: every error at once (loading stops at the "
        "first), then, if it loads, warnings: a goal or precondition that no behavior adds and "
        "that is not true at the start (nor set by the timeline); a behavior that can never "
        "become executable (deletes aside); a proposition named only once in the whole file, "
        "with the closest other name; a behavior with no effects; a protected goal no behavior "
        "deletes; a resource no behavior uses. Exit status 0 with warnings only, 2 with errors.",
    )
    p.add_argument("file", metavar="FILE", help="network file (.yaml, .yml or .json)")
    json_option(p, "one object: errors and warnings")
    p.set_defaults(handler=_check)


def _add_render_and_explain(commands: Any) -> None:
    p = commands.add_parser(
        "render",
        help="draw the network (Graphviz)",
        description="Draw the network of FILE: behaviors as nodes, successor links as arrows, "
        "conflicter links in red ending in a box, links through soft preconditions dashed. "
        "Without -o the DOT text is printed. Drawing .svg, .png or .pdf needs Graphviz's dot; "
        "without it the DOT text is written instead, and the command says so.",
    )
    p.add_argument("file", metavar="FILE", help="network file")
    p.add_argument("-o", "--output", help="output file: .dot, .svg, .png or .pdf")
    p.set_defaults(handler=_render)

    p = commands.add_parser(
        "explain",
        help="why a behavior was or was not selected at a step",
        description="Run FILE up to step T and explain behavior NAME there: its activation, "
        "each term and each link's contribution, whether it was executable (and which "
        "precondition was missing), θ_now, and why it was or was not selected.",
    )
    p.add_argument("file", metavar="FILE", help="network file")
    p.add_argument(
        "--step", type=non_negative, required=True, metavar="T", help="step index (from 0)"
    )
    p.add_argument("--behavior", required=True, metavar="NAME", help="the behavior")
    json_option(p, "the explanation")
    _simulate_option(p, "before the step explained (as bn run --simulate)")
    p.set_defaults(handler=_explain)


def _add_plot(commands: Any) -> None:
    p = commands.add_parser(
        "plot",
        help="plot activations over time",
        description="Run FILE and plot every behavior's activation over time, selections "
        "marked and θ_now dotted (needs matplotlib: pip install 'triune[plot]').",
    )
    p.add_argument("file", metavar="FILE", help="network file")
    p.add_argument("--steps", type=non_negative, default=50, help="steps to run (default 50)")
    p.add_argument("-o", "--output", required=True, help="image file (.png, .svg, .pdf)")
    p.add_argument("--behaviors", nargs="+", metavar="NAME", help="only these behaviors")
    p.set_defaults(handler=_plot)


def _simulate_option(p: argparse.ArgumentParser, what: str) -> None:
    """``--simulate`` and ``--seed``: close the loop through the file's world entries."""
    p.add_argument(
        "--simulate",
        action="store_true",
        help="close the loop: after each step the world applies the add and delete lists of "
        f"each behavior that ran (with its 'world' entry's success and delay){what}",
    )
    seed_option(p, "the behaviors' success, with --simulate")


def _record(scenario: Scenario, steps: int, simulation: Simulation | None = None) -> Recorder:
    recorder = Recorder(scenario.network, follow=True)
    for _ in scenario.run(steps) if simulation is None else simulation.run(steps):
        pass
    recorder.close()
    return recorder


def _check(args: argparse.Namespace) -> int:
    report = check_network(args.file)
    if args.json:
        print(json.dumps(report.to_json()))
    else:
        for error in report.errors:
            print(f"error: {error}")
        for warning in report.warnings:
            print(f"warning: {args.file}: {warning.message}")
        if not report.errors and not report.warnings:
            print(f"{args.file}: no errors, no warnings")
    return 2 if report.errors else 0


def _run(args: argparse.Namespace) -> int:
    data = read_network_data(args.file)
    scenario = parse_network(data, args.file)
    for warning in network_warnings(scenario, data):  # once, before the run
        print(f"warning: {args.file}: {warning.message}", file=sys.stderr)
    with contextlib.ExitStack() as stack:
        if args.record:
            recorder = stack.enter_context(TraceRecorder(args.record))
            recorder.follow(scenario.network.events, source="network")
            keep_network_file(recorder, args.file, args.seed if args.simulate else None)
        _print_run(
            scenario,
            args.steps,
            args.json,
            Simulation(scenario, args.seed) if args.simulate else None,
        )
    return 0


def _print_run(
    scenario: Scenario, steps: int, as_json: bool, simulation: Simulation | None = None
) -> None:
    names = scenario.network.names
    if not as_json:
        print(_header(names) + ("  | state after" if simulation else ""))
    for _ in range(whole(steps, "bn run", "steps")):
        after: frozenset[str] | None = None
        truth_after = None
        if simulation is None:
            result = scenario.step()
        else:
            simulated = simulation.step()
            result, after = simulated.result, simulated.state_after
            truth_after = simulated.truth_after
        if as_json:
            line = result.to_json()
            if truth_after is not None:
                line["state_after"] = dict(sorted(truth_after.items()))
            elif after is not None:
                line["state_after"] = sorted(after)
            print(json.dumps(line))
            continue
        won = ", ".join(
            f"{name} ({value:.4f})"
            for name, value in zip(result.ran, result.ran_activations, strict=True)
        )
        won = won or "-"
        if len(names) <= WIDE:
            cells = "".join(
                f"{v:>{max(10, len(n) + 2)}.4f}"
                for n, v in zip(names, result.activation, strict=True)
            )
        else:
            top = np.argsort(-result.activation, kind="stable")[:3]
            cells = "  " + ", ".join(f"{names[i]} {result.activation[i]:.4f}" for i in top)
        if truth_after is not None:
            tail = "  | " + (", ".join(f"{p} {v:g}" for p, v in sorted(truth_after.items())) or "-")
        else:
            tail = "" if after is None else "  | " + (", ".join(sorted(after)) or "-")
        print(f"{result.step:>5}  {result.theta:>8.4f}  {won:<28}{cells}{tail}")


def _header(names: tuple[str, ...]) -> str:
    head = f"{'step':>5}  {'θ after':>8}  {'selected (activation)':<28}"
    if len(names) <= WIDE:
        return head + "".join(f"{n:>{max(10, len(n) + 2)}}" for n in names)
    return head + "  highest activations"


def _render(args: argparse.Namespace) -> int:
    if args.output is not None:
        check_output(args.output, FORMATS)
    scenario = load_network(args.file)
    params = scenario.network.parameters
    dot = to_dot(
        scenario.network.behaviors, soft=params.mode.soft_preconditions, title=scenario.name
    )
    if args.output is None:
        sys.stdout.write(dot)
        return 0
    rendered = render(dot, args.output)
    print(
        rendered.message,
        file=sys.stderr
        if not rendered.drawn
        and rendered.path.suffix == ".dot"
        and not str(args.output).endswith(".dot")
        else sys.stdout,
    )
    return 0


def _explain(args: argparse.Namespace) -> int:
    scenario = load_network(args.file)
    scenario.network.behavior(args.behavior)
    simulation = Simulation(scenario, args.seed) if args.simulate else None
    recorder = _record(scenario, args.step + 1, simulation)
    explanation = recorder.explain(args.step, args.behavior)
    if args.json:
        print(json.dumps(explanation.to_json(), indent=2))
    else:
        print(explanation.text())
    return 0


def _plot(args: argparse.Namespace) -> int:
    check_output(args.output, PLOT_FORMATS)
    scenario = load_network(args.file)
    recorder = _record(scenario, args.steps)
    try:
        recorder.plot(args.output, behaviors=args.behaviors, title=scenario.name)
    except ImportError as exc:
        raise TriuneError(str(exc)) from exc
    print(f"wrote {args.output}")
    return 0
