"""GLAS in batch mode's report: the searches' numbers, judged and told (Figures 5.8 and 5.9).

The searches are run by :mod:`triune.experiments.glas_batch`; here they are held
(:class:`Searched`), given as numbers, set against the thesis and told in words and figures.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from triune import glas
from triune._graphviz import render
from triune.envs import ACTIONS, STIMULI
from triune.experiments._registry import Check, Context, Figure
from triune.glas import LearnResult, SolutionTree, WalkProfile, tree_dot, tree_text, walk

PROFILES: tuple[WalkProfile, ...] = (glas.PUBLISHED, glas.THESIS)
"""The thesis' two profiles: its implementation's, and its expressions as written."""
THESIS = {6: 40.2857, 7: 43.2500, 8: 42.3333}
"""Figure 5.9's fitnesses (published profile): (a), (b) and (d)."""
ONE_START = 43.1250
"""Figure 5.9c: the alternative N = 7 solution, with a single start node."""
TABLE_5_1 = ("1 B A X 2 Y B Y", "L L L R L L L R")
"""Table 5.1: stimuli and their correct actions."""


@dataclass(frozen=True)
class Searched:
    """What the searches found: each sweep of N, each exhaustive optimum, the one-start tree.

    Attributes:
        events: How many events were learned.
        sweeps: Each sweep of N = 2..9, by ``optimizer/profile``.
        oracle: Each profile's exhaustive optimum, by N.
        one_start: The exhaustive search over one-start trees of N = 7 (full runs only).
        exhaustive_up_to: The largest N searched exhaustively.
    """

    events: int
    sweeps: dict[str, LearnResult]
    oracle: dict[str, dict[int, float]]
    one_start: Any
    exhaustive_up_to: int

    @property
    def published(self) -> LearnResult:
        """The default learner's sweep under the published profile."""
        return self.sweeps["default/published"]

    @property
    def by_n(self) -> dict[int, Any]:
        """That sweep's result for each N."""
        return {r.nodes: r for r in self.published.results}

    @property
    def thesis_ga(self) -> dict[int, float]:
        """The fitness the thesis' GA reached for each N (published profile)."""
        return {r.nodes: r.fitness for r in self.sweeps["ga-thesis/published"].results}

    def misses(self, profile: str) -> list[int]:
        """The N whose exhaustive optimum the default learner missed under ``profile``."""
        found = {r.nodes: r.fitness for r in self.sweeps[f"default/{profile}"].results}
        optimum = self.oracle[profile]
        return [n for n, v in optimum.items() if round(found[n], 9) < round(v, 9)]


def table_5_1_actions(tree: SolutionTree) -> str:
    """The actions ``tree`` answers Table 5.1's stimuli with, as names (``"L L L R ..."``)."""
    codes = [STIMULI.index(name) for name in TABLE_5_1[0].split()]
    return " ".join(ACTIONS[a] for a in walk(tree, codes).actions)


def numbers(found: Searched) -> dict[str, Any]:
    """Every number of the report, as ``results.json`` holds it."""
    sweeps, oracle, one_start, by_n = found.sweeps, found.oracle, found.one_start, found.by_n
    return {
        "events": found.events,
        "sweeps": {
            key: [
                {
                    "nodes": r.nodes,
                    "fitness": r.fitness,
                    "seconds": r.seconds,
                    "evaluations": r.evaluations,
                    "tree": r.tree.to_json(),
                }
                for r in sweep.results
            ]
            for key, sweep in sweeps.items()
        },
        "exhaustive_optimum": {p: {str(n): v for n, v in o.items()} for p, o in oracle.items()},
        "one_start_node_n7": None
        if one_start is None
        else {
            "fitness": one_start.fitness,
            "trees_reaching_it": one_start.count,
            "searched": one_start.searched,
            "tree": one_start.tree.to_json(),
        },
        "table_5_1": {"stimuli": TABLE_5_1[0], "actions": table_5_1_actions(by_n[7].tree)},
    }


def judge(found: Searched) -> list[Check]:
    """The report's checks against the thesis (and, for the searches, our own)."""
    return [*_figure_checks(found), *_search_checks(found)]


def _figure_checks(found: Searched) -> list[Check]:
    """Figures 5.8 and 5.9 and Table 5.1, number for number."""
    published, by_n, one_start = found.published, found.by_n, found.one_start
    checks = [
        Check(
            f"best fitness, N = {n} (published profile)",
            f"{value:.4f}",
            f"{by_n[n].fitness:.4f}",
            round(by_n[n].fitness, 4) == value,
            "to four decimals (Figure 5.9)",
        )
        for n, value in THESIS.items()
    ]
    checks.append(
        Check(
            "best N (published profile)",
            7,
            published.best.nodes,
            published.best.nodes == 7,
            "Figure 5.8: fitness rises to N = 7, then falls",
        )
    )
    thesis_best = found.sweeps["default/thesis"].best.nodes
    checks.append(
        Check(
            "best N (thesis profile: Expressions 5.1 and 5.2 as written)",
            7,
            thesis_best,
            thesis_best == 7,
            "Figure 5.8 peaks at N = 7"
            + (
                f"; the formulas as written peak at N = {thesis_best}, so the figure's numbers "
                "came from the implementation's fitness, ρ − (N + 1) + n_start / (N + 1) (the "
                "published profile)"
                if thesis_best != 7
                else ""
            ),
        )
    )
    actions = table_5_1_actions(by_n[7].tree)
    checks.append(
        Check(
            f"actions of the best N = 7 tree on Table 5.1's stimuli {TABLE_5_1[0]}",
            TABLE_5_1[1],
            actions,
            actions == TABLE_5_1[1],
            "Table 5.1's correct actions, action for action",
        )
    )
    if one_start is None:
        checks.append(
            Check(
                "best fitness, N = 7 with one start node (Figure 5.9c)",
                f"{ONE_START:.4f}",
                "not searched",
                None,
                not_comparable="the search over every one-start tree of N = 7 (14 million "
                "trees, about half a minute) runs in the full configuration only",
            )
        )
    else:
        checks.append(
            Check(
                "best fitness, N = 7 with one start node (Figure 5.9c)",
                f"{ONE_START:.4f}",
                f"{one_start.fitness:.4f}",
                round(one_start.fitness, 4) == ONE_START,
                f"to four decimals; exhaustive over all {one_start.searched:,} one-start trees "
                f"of 7 nodes, {one_start.count} of which reach it",
            )
        )
    return checks


def _search_checks(found: Searched) -> list[Check]:
    """The learners against the exhaustive optima, and the thesis' own GA."""
    checks = []
    exhaustive_up_to = found.exhaustive_up_to
    for name in found.oracle:
        misses = found.misses(name)
        checks.append(
            Check(
                f"default learner reaches the exhaustive optimum, "
                f"N = 2..{exhaustive_up_to} ({name})",
                "the optimum of every N",
                "all" if not misses else f"misses N = {misses}",
                not misses,
                "exhaustive search over every tree with the best actions",
                reference_source="ours",
            )
        )
    thesis_ga = found.thesis_ga
    ga_agrees = all(round(thesis_ga[n], 4) == THESIS[n] for n in (6, 7, 8))
    checks.append(
        Check(
            "the thesis' GA settings, one run (published profile), N = 6, 7, 8",
            "40.2857, 43.2500, 42.3333",
            ", ".join(f"{thesis_ga[n]:.4f}" for n in (6, 7, 8)),
            ga_agrees,
            "α=100, μ=2, λ=2, n_g=1000 with the actions searched: one seeded run per N"
            + (
                "; a single run of this GA rarely reaches the optimum (benchmarks/README.md "
                "counts how often over 20 seeds), so the thesis' figures are presumably the "
                "best of several runs"
                if not ga_agrees
                else ""
            ),
        )
    )
    return checks


def write(found: Searched) -> str:
    """The report's prose, from the numbers."""
    published, by_n, one_start, thesis_ga = (
        found.published,
        found.by_n,
        found.one_start,
        found.thesis_ga,
    )
    exhaustive_up_to = found.exhaustive_up_to
    thesis_best = found.sweeps["default/thesis"].best.nodes
    actions = table_5_1_actions(by_n[7].tree)
    learner_optimal = not any(found.misses(name) for name in found.oracle)
    return (
        f"GLAS learned the {found.events} events of Table 5.3 for N = 2..9. With the default "
        f"method the published profile gives {by_n[6].fitness:.4f}, {by_n[7].fitness:.4f} and "
        f"{by_n[8].fitness:.4f} for N = 6, 7 and 8 (the thesis: 40.2857, 43.2500, 42.3333), and "
        f"the best N is {published.best.nodes}; under the thesis profile (Expressions 5.1 and "
        f"5.2 as written) the best N is {thesis_best}. Exhaustive search over every tree "
        + ("confirms the" if learner_optimal else "does not confirm all the")
        + f" optima up to N = {exhaustive_up_to} for both profiles (N = 7 is checked in the "
        "benchmark). The genetic algorithm exactly as the thesis ran it, one seeded run per N, "
        f"reaches {', '.join(f'{thesis_ga[n]:.4f}' for n in (6, 7, 8))} for N = 6, 7, 8. "
        f"On Table 5.1's stimuli ({TABLE_5_1[0]}) the best N = 7 tree answers {actions} (the "
        f"table: {TABLE_5_1[1]}).\n\n"
        "The best tree for N = 7, as text:\n\n```\n"
        + tree_text(by_n[7].tree)
        + "\n```"
        + (
            ""
            if one_start is None
            else "\n\nThe best tree for N = 7 with a single start node (Figure 5.9c), found by "
            f"searching all {one_start.searched:,} such trees, has fitness "
            f"{one_start.fitness:.4f}:\n\n```\n" + tree_text(_named(one_start.tree)) + "\n```"
        )
    )


def figures(context: Context, found: Searched) -> list[Figure]:
    """Figure 5.8 (fitness against N) and Figure 5.9's trees."""
    return _plot(context, found.sweeps, found.oracle) + _trees(
        context, found.published, found.one_start
    )


def _plot(
    context: Context, sweeps: dict[str, Any], oracle: dict[str, dict[int, float]]
) -> list[Figure]:
    plt = context.pyplot()
    if plt is None:
        return []
    path, relative = context.figure_path("glas-figure-5.8")
    fig, ax = plt.subplots(figsize=(7, 4.2))
    styles = {
        "default/published": ("published profile, default learner", "tab:blue", "o-"),
        "default/thesis": ("thesis profile, default learner", "tab:orange", "s-"),
        "ga-thesis/published": ("published profile, the thesis' GA (one run)", "tab:grey", "^--"),
    }
    for key, sweep in sweeps.items():
        label, color, style = styles[key]
        xs = [r.nodes for r in sweep.results]
        ax.plot(xs, [r.fitness for r in sweep.results], style, color=color, label=label)
    ax.scatter(
        list(THESIS),
        list(THESIS.values()),
        marker="*",
        s=160,
        color="black",
        zorder=5,
        label="thesis, Figure 5.9",
    )
    for profile, color in zip(PROFILES, ("tab:blue", "tab:orange"), strict=True):
        opt = oracle[profile.name]
        ax.scatter(
            list(opt),
            list(opt.values()),
            marker="x",
            s=50,
            color=color,
            zorder=6,
            label=f"exhaustive optimum ({profile})",
        )
    ax.set_xlabel("number of nodes N")
    ax.set_ylabel("best fitness")
    ax.set_title("GLAS on Table 5.3 (Figure 5.8)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    by_n = {r.nodes: r.fitness for r in sweeps["default/published"].results}
    return [
        Figure(
            relative,
            "Best fitness against N on Table 5.3.",
            "Figure 5.8",
            (
                "Equal to four decimals where the thesis gives numbers: "
                if all(round(by_n[n], 4) == v for n, v in THESIS.items())
                else "Not equal everywhere the thesis gives numbers: "
            )
            + ", ".join(f"N = {n}: {by_n[n]:.4f} (thesis {v:.4f})" for n, v in THESIS.items())
            + ".",
        )
    ]


def _named(tree: SolutionTree) -> SolutionTree:
    return tree.with_names(list(STIMULI[:7]), list(ACTIONS))


def _trees(context: Context, published: Any, one_start: Any) -> list[Figure]:
    by_n = {r.nodes: r for r in published.results}
    drawn: list[tuple[str, SolutionTree, float, str, str, float]] = [
        (
            f"n{n}",
            by_n[n].tree,
            by_n[n].fitness,
            f"The best tree found for N = {n}.",
            label,
            THESIS[n],
        )
        for n, label in ((6, "a"), (7, "b"), (8, "d"))
    ]
    if one_start is not None:
        drawn.insert(
            2,
            (
                "n7-one-start",
                _named(one_start.tree),
                one_start.fitness,
                "The best tree for N = 7 with a single start node.",
                "c",
                ONE_START,
            ),
        )
    out = []
    for stem, tree, value, caption, label, reference in drawn:
        title = f"({label}) N = {tree.n} (fitness {value:.4f})"
        path, relative = context.figure_path(f"glas-figure-5.9-{stem}", ".svg")
        rendered = render(tree_dot(tree, title), path)
        if not rendered.drawn:
            continue
        same = round(value, 4) == reference
        out.append(
            Figure(
                relative,
                caption,
                f"Figure 5.9{label}",
                f"Fitness {value:.4f}; the thesis' tree has {reference:.4f}"
                + (" (equal to four decimals)." if same else " (they differ)."),
            )
        )
    return out
