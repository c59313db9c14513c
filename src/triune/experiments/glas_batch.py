"""GLAS in batch mode on Table 5.3: the thesis' Figures 5.8 and 5.9.

The best fitness for N = 2..9 under both profiles, learned with the default
method and with the genetic algorithm exactly as the thesis ran it; the
optimum of every N up to 6 (7 in the full configuration is left to the
benchmark: it takes minutes) checked by exhaustive search; and the best trees
for N = 6, 7 and 8 drawn as in Figure 5.9.
"""

from __future__ import annotations

from importlib import resources
from typing import Any

from triune._graphviz import render
from triune.envs._onetwoax_rules import ACTIONS, STIMULI
from triune.experiments._registry import Check, Context, Figure, Outcome, register
from triune.glas import PROFILES, Profile, exhaustive, learn, parse_events
from triune.glas._render import tree_dot, tree_text

THESIS = {6: 40.2857, 7: 43.2500, 8: 42.3333}
"""Figure 5.9's fitnesses (published profile)."""
NAMES: dict[str, Any] = {"stimulus_names": STIMULI[:7], "action_names": ACTIONS}


def table_5_3() -> Any:
    """The 28 events of the thesis' Table 5.3 (shipped with triune)."""
    text = resources.files("triune.data").joinpath("table-5.3-events.csv").read_text("utf-8")
    return parse_events(text, "table-5.3-events.csv")


@register(
    "glas-batch",
    title="GLAS learning Table 5.3 for N = 2..9",
    reproduces="Figures 5.8 and 5.9, section 5.4",
)
def run(context: Context) -> Outcome:
    """Sweep N under both profiles; check the published optima and draw Figure 5.9."""
    events = table_5_3()
    nodes = list(range(2, 10))
    exhaustive_up_to = 5 if context.quick else 6
    runs: list[tuple[str, Profile]] = [
        ("default", "published"),
        ("default", "thesis"),
        ("ga-thesis", "published"),
    ]
    sweeps: dict[str, Any] = {}
    total = len(runs) * len(nodes) + 2 * (exhaustive_up_to - 1)
    with context.progress.task("glas-batch", total=total) as task:
        for optimizer, profile in runs:
            sweeps[f"{optimizer}/{profile}"] = learn(
                events,
                nodes,
                optimizer=optimizer,
                profile=profile,
                seed=context.seed,
                n_stimuli=7,
                n_actions=3,
                progress=lambda _r: task.advance(),
                **NAMES,
            )
        oracle: dict[Profile, dict[int, float]] = {"published": {}, "thesis": {}}
        for profile in PROFILES:
            for n in range(2, exhaustive_up_to + 1):
                oracle[profile][n] = exhaustive(
                    events, n, n_stimuli=7, n_actions=3, profile=profile
                ).fitness
                task.advance()

    published = sweeps["default/published"]
    by_n = {r.nodes: r for r in published.results}
    numbers: dict[str, Any] = {
        "events": len(events),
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
    }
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
    thesis_best = sweeps["default/thesis"].best.nodes
    checks.append(
        Check(
            "best N (thesis profile: Expressions 5.1 and 5.2 as written)",
            7,
            thesis_best,
            thesis_best == 7,
            "the thesis' formulas peak elsewhere: Figure 5.8 came from the implementation's "
            "fitness (SPEC section 9)"
            if thesis_best != 7
            else "",
        )
    )
    for profile, optimum in oracle.items():
        key = f"default/{profile}"
        found = {r.nodes: r.fitness for r in sweeps[key].results}
        misses = [n for n, v in optimum.items() if round(found[n], 9) < round(v, 9)]
        checks.append(
            Check(
                f"default learner reaches the exhaustive optimum, "
                f"N = 2..{exhaustive_up_to} ({profile})",
                "—",
                "all" if not misses else f"misses N = {misses}",
                not misses,
                "exhaustive search over every tree with the best actions",
            )
        )
    thesis_ga = {r.nodes: r.fitness for r in sweeps["ga-thesis/published"].results}
    checks.append(
        Check(
            "the thesis' GA settings, one run (published profile), N = 6, 7, 8",
            "40.2857, 43.2500, 42.3333",
            ", ".join(f"{thesis_ga[n]:.4f}" for n in (6, 7, 8)),
            all(round(thesis_ga[n], 4) == THESIS[n] for n in (6, 7, 8)),
            "α=100, μ=2, λ=2, n_g=1000 with the actions searched: one seeded run per N",
        )
    )
    figures = _plot(context, sweeps, oracle) + _trees(context, published)
    summary = (
        f"GLAS learned the {len(events)} events of Table 5.3 for N = 2..9. With the default "
        f"method the published profile gives {by_n[6].fitness:.4f}, {by_n[7].fitness:.4f} and "
        f"{by_n[8].fitness:.4f} for N = 6, 7 and 8 (the thesis: 40.2857, 43.2500, 42.3333), and "
        f"the best N is {published.best.nodes}; under the thesis profile (Expressions 5.1 and "
        f"5.2 as written) the best N is {thesis_best}. Exhaustive search over every tree "
        "confirms the "
        f"optima up to N = {exhaustive_up_to} for both profiles (N = 7 is checked in the "
        "benchmark). The genetic algorithm exactly as the thesis ran it, one seeded run per N, "
        f"reaches {', '.join(f'{thesis_ga[n]:.4f}' for n in (6, 7, 8))} for N = 6, 7, 8.\n\n"
        "The best tree for N = 7, as text:\n\n```\n" + tree_text(by_n[7].tree) + "\n```"
    )
    return Outcome(summary=summary, numbers=numbers, figures=figures, checks=checks)


def _plot(
    context: Context, sweeps: dict[str, Any], oracle: dict[Profile, dict[int, float]]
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
        opt = oracle[profile]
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
            "Exact where the thesis gives numbers: "
            + ", ".join(f"N = {n}: {by_n[n]:.4f} (thesis {v:.4f})" for n, v in THESIS.items())
            + ".",
        )
    ]


def _trees(context: Context, published: Any) -> list[Figure]:
    out = []
    by_n = {r.nodes: r for r in published.results}
    for n in (6, 7, 8):
        result = by_n[n]
        title = f"N = {n} (fitness {result.fitness:.4f})"
        path, relative = context.figure_path(f"glas-figure-5.9-n{n}", ".svg")
        rendered = render(tree_dot(result.tree, title), path)
        if not rendered.drawn:
            continue
        out.append(
            Figure(
                relative,
                f"The best tree found for N = {n}.",
                "Figure 5.9",
                f"Fitness {result.fitness:.4f}; the thesis' tree for this N has {THESIS[n]:.4f}.",
            )
        )
    return out
