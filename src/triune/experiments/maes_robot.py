"""Maes' robot (1989) in every network mode: who sands the board and paints itself, and when.

The robot of :mod:`triune.bn.maes_robot`, with two hands and with one, in each shipped mode,
under the mode's own default parameters and under Maes' (π = 20, θ = 45, φ = 20, γ = 70,
δ = 50, where the mode reads them). The world is the file's closed loop (``bn run
--simulate``): every effect of a behavior that ran happens at once. Reported as found: which
runs reach both goals and in how many steps, and where each of the others gets stuck.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from triune.bn import Parameters, Scenario, Simulation, network_mode
from triune.bn.maes_robot import GOALS, MAES_PARAMETERS, robot_network
from triune.errors import StateError
from triune.experiments._registry import Check, Context, Outcome, register

MODES = ("maes", "spbn", "extended", "dorer", "cst")
"""The shipped modes."""
LIMIT = 300
"""Steps after which a run counts as stuck."""
TAIL = 50
"""The last steps that say what a stuck run keeps doing."""


@dataclass(frozen=True)
class ParameterSet:
    """Parameters a run gives, where its mode reads them; the mode's defaults for the rest."""

    name: str
    given: Mapping[str, float]

    def parameters(self, mode_name: str) -> Parameters:
        """The parameters of a network of ``mode_name``."""
        mode = network_mode(mode_name)
        read = {k: v for k, v in self.given.items() if k in mode.syntax.parameters}
        return Parameters.for_mode(mode, **read)


DEFAULTS = ParameterSet("defaults", {})
MAES_1989 = ParameterSet("Maes 1989", MAES_PARAMETERS)
PARAMETER_SETS = (DEFAULTS, MAES_1989)


def run_robot(mode_name: str, which: ParameterSet, hands: int, seed: int) -> dict[str, Any]:
    """One run: the step each goal first held, and what the run did (or where it stopped)."""
    parameters = which.parameters(mode_name)
    simulation = Simulation(Scenario(robot_network(hands, parameters)), seed=seed)
    reached: dict[str, int] = {}
    ran: list[tuple[str, ...]] = []
    painted_first = False
    overflow = None
    for step in range(LIMIT):
        try:
            done = simulation.step()
        except StateError:
            overflow = step
            break
        ran.append(done.result.ran)
        for goal in GOALS:
            if goal in done.state_after and goal not in reached:
                reached[goal] = step + 1
        if "self-painted" in reached and "board-sanded" not in reached:
            painted_first = True
        if len(reached) == len(GOALS):
            break
    return {
        "mode": mode_name,
        "parameters": which.name,
        "hands": hands,
        "sanded": reached.get("board-sanded"),
        "painted": reached.get("self-painted"),
        "both": max(reached.values()) if len(reached) == len(GOALS) else None,
        "stuck": None if len(reached) == len(GOALS) else _stuck(ran, painted_first, overflow),
        "selections": sum(len(r) for r in ran),
    }


def _stuck(ran: list[tuple[str, ...]], painted_first: bool, overflow: int | None) -> str:
    """Where a run that did not reach both goals got stuck, in a few words."""
    if overflow is not None:
        return f"activations overflowed at step {overflow}"
    tail = Counter(name for step in ran[-TAIL:] for name in step)
    last = max((i for i, step in enumerate(ran) if step), default=None)
    if not tail:
        doing = "nothing runs" if last is None else f"nothing runs after step {last + 1}"
    else:
        names = ", ".join(name for name, _ in tail.most_common(3))
        doing = f"in its last {TAIL} steps it repeats {names}"
    if painted_first:
        return f"painted itself first and is no longer operational, so it cannot sand; {doing}"
    return doing


@register(
    "maes-robot",
    title="Maes' robot in every network mode: sanding a board and painting itself",
    reproduces="Maes (1989), the robot that sands a board and spray-paints itself",
)
def run(context: Context) -> Outcome:
    """The robot with two hands and with one, every mode, both parameter sets."""
    runs = [(m, w, h) for m in MODES for w in PARAMETER_SETS for h in (2, 1)]
    rows = []
    with context.progress.task(f"Maes' robot, {len(runs)} runs", total=len(runs)) as task:
        for mode, which, hands in runs:
            rows.append(run_robot(mode, which, hands, context.seed))
            task.advance()
    maes = next(
        r for r in rows if (r["mode"], r["parameters"], r["hands"]) == ("maes", MAES_1989.name, 2)
    )
    solved = [r for r in rows if r["both"] is not None]
    checks = [
        Check(
            "Maes' network with her parameters and two hands reaches both goals",
            "yes: Maes (1989) reports the robot sanding the board, then painting itself",
            _outcome(maes),
            maes["both"] is not None,
            "Maes writes one proposition hand-is-empty; here each hand has its own, so "
            "putting an object down frees the hand that held it",
            reference_source="literature",
        )
    ]
    text = (
        "Maes' robot must have the board sanded and itself painted (two once-only goals); "
        "painting leaves it no longer operational, so it must sand first. With one hand it "
        "can sand only in the vise, so it must place the board there before taking the "
        "sander (seven steps at least). Each mode ran it under its own defaults "
        f"and under Maes' parameters, in the file's closed loop, for at most {LIMIT} steps "
        "(in the modes whose behaviors run concurrently, `extended` and `dorer`, the hands "
        "and the objects are resources of one unit each).\n\n"
        "| mode | parameters | hands | board sanded at | painted at | both at "
        "| where it got stuck |\n"
        "|---|---|---:|---:|---:|---:|---|\n"
        + "\n".join(
            f"| `{r['mode']}` | {r['parameters']} | {r['hands']} | {_at(r['sanded'])} | "
            f"{_at(r['painted'])} | {_at(r['both'])} | {r['stuck'] or '-'} |"
            for r in rows
        )
        + "\n\n"
        + _finding(rows, solved)
    )
    numbers = {"limit": LIMIT, "maes_parameters": MAES_PARAMETERS, "rows": rows}
    return Outcome(summary=text, numbers=numbers, checks=checks)


def _at(step: int | None) -> str:
    return "-" if step is None else str(step)


def _outcome(row: dict[str, Any]) -> str:
    if row["both"] is not None:
        return f"both by step {row['both']}"
    return f"board sanded at {_at(row['sanded'])}, painted at {_at(row['painted'])}: {row['stuck']}"


def _finding(rows: list[dict[str, Any]], solved: list[dict[str, Any]]) -> str:
    if not solved:
        return f"None of the {len(rows)} runs reached both goals."
    names = "; ".join(
        f"`{r['mode']}` with {r['parameters']} and {r['hands']} hand{'s' * (r['hands'] > 1)}, "
        f"by step {r['both']}"
        for r in solved
    )
    return f"{len(solved)} of the {len(rows)} runs reached both goals: {names}."
