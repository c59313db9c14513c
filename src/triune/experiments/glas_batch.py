"""GLAS in batch mode on Table 5.3: the thesis' Figures 5.8 and 5.9, and Table 5.1.

The best fitness for N = 2..9 under both profiles, learned with the default
method and with the genetic algorithm exactly as the thesis ran it; the
optimum of every N up to 6 checked by exhaustive search (N = 7 over every tree
takes minutes and is left to the benchmark); the best tree of N = 7 with a
single start node, by exhaustive search over those trees (Figure 5.9c; full
configuration only); the actions of the best N = 7 tree on Table 5.1's
stimuli; and the trees drawn as in Figure 5.9.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from importlib import resources
from typing import Any

from triune import glas
from triune.envs import ACTIONS, STIMULI
from triune.experiments._glas_batch_report import (
    PROFILES,
    Searched,
    figures,
    judge,
    numbers,
    write,
)
from triune.experiments._registry import Context, Outcome, register
from triune.glas import (
    LearnResult,
    WalkProfile,
    exhaustive,
    learn,
    parse_events,
)

NAMES: dict[str, Any] = {"stimulus_names": STIMULI[:7], "action_names": ACTIONS}


def table_5_3() -> Any:
    """The 28 events of the thesis' Table 5.3 (shipped with triune)."""
    text = resources.files("triune.data").joinpath("table-5.3-events.csv").read_text("utf-8")
    return parse_events(text, "table-5.3-events.csv")


def _search(search: Callable[[], Any]) -> Any:
    """Run one search (picklable, for the context's processes)."""
    return search()


@register(
    "glas-batch",
    title="GLAS learning Table 5.3 for N = 2..9",
    reproduces="Figures 5.8 and 5.9 and Table 5.1, sections 5.3 and 5.4",
)
def run(context: Context) -> Outcome:
    """Sweep N under both profiles; check the published optima and draw Figure 5.9."""
    events = table_5_3()
    nodes = list(range(2, 10))
    exhaustive_up_to = 5 if context.quick else 6
    runs: list[tuple[str, WalkProfile]] = [
        ("default", glas.PUBLISHED),
        ("default", glas.THESIS),
        ("ga-thesis", glas.PUBLISHED),
    ]
    sweeps: dict[str, Any] = {}
    # Every search is one run of the context's map, the longest (N = 7 with one start
    # node, 14 million trees) first; each N's result depends on the seed, the optimizer
    # and N alone, so it is the one a sweep gives.
    searches: list[Callable[[], Any]] = []
    if not context.quick:
        searches.append(partial(exhaustive, events, 7, n_stimuli=7, n_actions=3, start_nodes=1))
    for optimizer, profile in runs:
        for n in nodes:
            searches.append(
                partial(
                    learn,
                    events,
                    [n],
                    optimizer=optimizer,
                    profile=profile,
                    seed=context.seed,
                    n_stimuli=7,
                    n_actions=3,
                    **NAMES,
                )
            )
    for profile in PROFILES:
        for n in range(2, exhaustive_up_to + 1):
            searches.append(
                partial(exhaustive, events, n, n_stimuli=7, n_actions=3, profile=profile)
            )
    with context.progress.task(
        f"three sweeps of N = 2..9, exhaustive searches up to N = {exhaustive_up_to}",
        total=len(searches),
    ) as task:
        results = iter(context.map(_search, searches, task))
    one_start = None if context.quick else next(results)
    for optimizer, profile in runs:
        per_n = [next(results).results[0] for _ in nodes]
        sweeps[f"{optimizer}/{profile}"] = LearnResult(
            tuple(per_n), optimizer, profile, context.seed
        )
    oracle: dict[str, dict[int, float]] = {p.name: {} for p in PROFILES}
    for profile in PROFILES:
        for n in range(2, exhaustive_up_to + 1):
            oracle[profile.name][n] = next(results).fitness

    found = Searched(len(events), sweeps, oracle, one_start, exhaustive_up_to)
    return Outcome(
        summary=write(found),
        numbers=numbers(found),
        figures=figures(context, found),
        checks=judge(found),
    )
