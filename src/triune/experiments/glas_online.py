"""On-line GLAS (thesis chapter 6): Figure 6.2, and the standard 1-2-AX task against baselines.

1. On the thesis' random stream, with N_e = 100, the agent of Figure 6.1 learns
   from scratch: the normalized fitness F_i of its tree and the N it chose, per
   iteration, over many seeds (Figure 6.2).
2. On the standard generator (with C and Z), GLAS, tabular Q-learning and (with
   torch) a supervised LSTM run in one harness until no greedy error in two
   consecutive epochs of 25 outer loops, or a budget.
"""

from __future__ import annotations

import statistics
from typing import Any

import numpy as np

from triune.envs.onetwoax import OneTwoAXEnv
from triune.experiments._registry import Check, Context, Figure, Outcome, register
from triune.glas._online import AgentConfig, OnlineAgent, Walker
from triune.glas._render import tree_text
from triune.glas._tree import SolutionTree

CHAPTER_5_TREE = SolutionTree([0, 1, 1, 2, 3, 4, 5], [0, 1, 2, 3, 4, 5, 6], [0, 1, 1, 1, 1, 2, 2])
LITERATURE = [
    ("HER (archibrain)", "746 ± 509", "95 of 100"),
    ("DNC (archibrain)", "731 ± 138", "—"),
    ("LSTM, supervised (archibrain)", "1,566 ± 371", "—"),
    ("AuGMEnT (archibrain)", "fails", "0"),
    (
        "RecurrentPPO (sb3-contrib, measured by the issue's author)",
        "no learning in 4·10^5 steps",
        "0",
    ),
]


def behaves_like_chapter_5(tree: SolutionTree, seed: int, stimuli: int = 2000) -> bool:
    """Whether ``tree`` chooses the same actions as the chapter-5 tree on a fresh thesis stream."""
    env = OneTwoAXEnv("thesis", episode_length=stimuli)
    observation, _ = env.reset(seed=seed)
    ours, theirs = Walker(tree, 7), Walker(CHAPTER_5_TREE, 7)
    for _ in range(stimuli):
        s = int(observation)
        if ours.step(s) != theirs.step(s):
            return False
        observation, _, terminated, truncated, _ = env.step(1)
        if terminated or truncated:
            break
    return True


def figure_6_2_run(seed: int, iterations: int) -> dict[str, Any]:
    """One agent on the thesis stream for ``iterations`` learning iterations."""
    agent = OnlineAgent(OneTwoAXEnv("thesis", episode_length=10**9), AgentConfig(seed=seed))
    rows = [i for i in agent.iterate(iterations)]
    final = rows[-1].tree
    return {
        "seed": seed,
        "normalized_fitness": [r.normalized_fitness for r in rows],
        "nodes": [r.nodes for r in rows],
        "exploration": [r.exploration for r in rows],
        "accuracy": [r.accuracy for r in rows],
        "target_accuracy": [r.target_accuracy for r in rows],
        "seconds": [r.seconds for r in rows],
        "final_tree": final.to_json(),
        "like_chapter_5": behaves_like_chapter_5(final, 10_000 + seed),
    }


def _median_text(values: list[int | None]) -> str:
    known = [v for v in values if v is not None]
    return f"{statistics.median(known):g}" if known else "— (never)"


def _quartiles(values: list[float]) -> tuple[float, float, float]:
    q = np.percentile(values, [25, 50, 75])
    return float(q[0]), float(q[1]), float(q[2])


@register(
    "glas-online",
    title="On-line GLAS learning 1-2-AX from scratch, and against baselines",
    reproduces="Figure 6.2, section 6.3; the standard 1-2-AX task of the PBWM literature",
)
def run(context: Context) -> Outcome:
    """Figure 6.2 over seeds, then the standard task for GLAS and the baselines."""
    from triune.baselines import learners

    seeds = [context.seed + i for i in range(3 if context.quick else 20)]
    iterations = 8 if context.quick else 15
    budget = 400 if context.quick else 3000
    task_seeds = seeds[:2] if context.quick else seeds
    contenders = learners()
    with context.progress.task(
        "glas-online", total=len(seeds) + len(task_seeds) * len(contenders)
    ) as task:
        runs = []
        for seed in seeds:
            runs.append(figure_6_2_run(seed, iterations))
            task.advance()
        task_runs: dict[str, list[Any]] = {name: [] for name in contenders}
        for name, fn in contenders.items():
            for seed in task_seeds:
                task_runs[name].append(fn(seed, budget))
                task.advance()

    by_iteration = [[r["normalized_fitness"][i] for r in runs] for i in range(iterations)]
    median_f = [statistics.median(v) for v in by_iteration]
    final_f = median_f[-1]
    settle = next(i + 1 for i, f in enumerate(median_f) if f >= 0.95 * final_f)
    final_nodes = [r["nodes"][-1] for r in runs]
    like = sum(r["like_chapter_5"] for r in runs)
    accuracy = [r["accuracy"][-1] for r in runs]
    targets = [r["target_accuracy"][-1] for r in runs]
    first_full = [
        next((i + 1 for i, t in enumerate(r["target_accuracy"]) if t == 1.0), None) for r in runs
    ]
    summary_task = {}
    for name, results in task_runs.items():
        loops = [r.loops_to_criterion for r in results if r.reached]
        summary_task[name] = {
            "reached": len(loops),
            "runs": len(results),
            "median_loops": statistics.median(loops) if loops else None,
            "quartiles": _quartiles(loops) if loops else None,
            "mean_loops": float(np.mean(loops)) if loops else None,
            "std_loops": float(np.std(loops)) if loops else None,
            "median_seconds": statistics.median(r.seconds for r in results),
        }
    numbers = {
        "figure_6_2": {
            "seeds": seeds,
            "iterations": iterations,
            "every": 100,
            "median_normalized_fitness": median_f,
            "quartiles_normalized_fitness": [_quartiles(v) for v in by_iteration],
            "median_nodes": [
                statistics.median(r["nodes"][i] for r in runs) for i in range(iterations)
            ],
            "settles_at_iteration": settle,
            "final_nodes": final_nodes,
            "like_chapter_5": like,
            "final_accuracy": accuracy,
            "final_target_accuracy": targets,
            "first_iteration_all_targets_right": first_full,
            "runs": runs,
        },
        "standard_task": {
            "budget_outer_loops": budget,
            "seeds": task_seeds,
            "summary": summary_task,
            "runs": {name: [r.to_json() for r in results] for name, results in task_runs.items()},
        },
    }
    glas = summary_task["GLAS"]
    checks = [
        Check(
            "iteration at which the median F_i reaches 95% of its final value",
            "about the 5th (section 6.3)",
            settle,
            None,
            f"median F_i {median_f[settle - 1]:.3f} there, {final_f:.3f} at iteration {iterations}",
        ),
        Check(
            "N of the final trees",
            "7 from iteration 2 on",
            f"median {statistics.median(final_nodes):g} "
            f"(range {min(final_nodes)}–{max(final_nodes)})",
            statistics.median(final_nodes) == 7,
            "ours grow past 7: as events accumulate, nodes for rare contexts (Y after A, X "
            "after B) earn more than their size penalty",
        ),
        Check(
            "final trees acting exactly like the chapter-5 tree (2,000 fresh stimuli)",
            "the chapter-5 tree",
            f"{like} of {len(runs)}",
            None,
            "a tree can differ from it and be right more often",
        ),
        Check(
            "greedy accuracy of the final trees",
            None,
            f"median {statistics.median(accuracy):.1%}, targets {statistics.median(targets):.0%}",
            None,
            "on a fresh stream of 1,000 stimuli; targets are ~3% of the thesis stream",
        ),
        Check(
            f"GLAS on the standard task: median outer loops to criterion, seeds reaching it "
            f"within {budget}",
            "goal: at most 500, and 19 of 20",
            f"{glas['median_loops']}, {glas['reached']} of {glas['runs']}",
            bool(
                glas["median_loops"] is not None
                and glas["median_loops"] <= 500
                and glas["reached"] >= 0.95 * glas["runs"]
            ),
            "no greedy error in two consecutive epochs of 25 outer loops",
        ),
        Check(
            "tabular Q-learning on the current stimulus (no memory)",
            "cannot learn the task",
            f"{summary_task['Q-learning']['reached']} of "
            f"{summary_task['Q-learning']['runs']} reach it",
            summary_task["Q-learning"]["reached"] == 0,
        ),
    ]
    figures = _plot(context, by_iteration, runs, task_runs, iterations)
    lines = [
        f"**Figure 6.2.** {len(seeds)} agents learned the thesis' random stream from scratch, "
        f"learning a tree every 100 events for {iterations} iterations. The median normalized "
        f"fitness rose from {median_f[0]:.3f} to {final_f:.3f} and was within 5% of its final "
        f"value from iteration {settle} (the thesis: convergence around iteration 5). Every "
        f"target was answered right from iteration {_median_text(first_full)} (median). The "
        f"final trees have {statistics.median(final_nodes):g} nodes (median; the "
        f"thesis' has 7), {like} of {len(runs)} act exactly like the chapter-5 tree, and answer "
        f"{statistics.median(accuracy):.1%} of a fresh stream correctly.",
        "",
        f"**The standard task** (outer loops of a digit and 1–4 pairs with C and Z; criterion: no "
        f"greedy error in two consecutive epochs of 25 outer loops; budget {budget} outer loops; "
        f"seeds {task_seeds[0]}–{task_seeds[-1]}):",
        "",
        "| learner | reached | outer loops to criterion: median (quartiles) | mean ± sd "
        "| median seconds |",
        "|---|---:|---:|---:|---:|",
    ]
    for name, s in summary_task.items():
        quart = (
            "—"
            if s["quartiles"] is None
            else f"{s['median_loops']:g} ({s['quartiles'][0]:g}–{s['quartiles'][2]:g})"
        )
        mean = "—" if s["mean_loops"] is None else f"{s['mean_loops']:.0f} ± {s['std_loops']:.0f}"
        lines.append(
            f"| {name} | {s['reached']} of {s['runs']} | {quart} | {mean} "
            f"| {s['median_seconds']:.1f} |"
        )
    if "LSTM (supervised)" not in summary_task:
        lines += [
            "",
            "The LSTM baseline needs torch (`pip install 'triune[baselines]'`); it was not run.",
        ]
    lines += [
        "",
        "Anchors from the literature (not run here; archibrain resets memory between outer "
        "loops and trains its LSTM with supervision, as our LSTM does):",
        "",
        "| learner | outer loops to criterion | succeeding runs |",
        "|---|---:|---:|",
    ]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in LITERATURE]
    best = runs[0]
    lines += [
        "",
        f"The final tree of seed {best['seed']}:",
        "",
        "```",
        tree_text(
            SolutionTree.from_json(best["final_tree"]).with_names(list("U12ABXY"), list("ILR"))
        ),
        "```",
    ]
    return Outcome(summary="\n".join(lines), numbers=numbers, figures=figures, checks=checks)


def _plot(
    context: Context,
    by_iteration: list[list[float]],
    runs: list[dict[str, Any]],
    task_runs: dict[str, list[Any]],
    iterations: int,
) -> list[Figure]:
    plt = context.pyplot()
    if plt is None:
        return []
    out = []
    path, relative = context.figure_path("glas-figure-6.2")
    fig, ax = plt.subplots(figsize=(7, 4))
    xs = np.arange(1, iterations + 1)
    q = np.asarray([np.percentile(v, [25, 50, 75]) for v in by_iteration])
    ax.fill_between(xs, q[:, 0], q[:, 2], color="tab:blue", alpha=0.2, label="quartiles")
    ax.plot(xs, q[:, 1], "o-", color="tab:blue", label="normalized fitness F_i (median)")
    ax.set_xlabel("iteration (100 events each)")
    ax.set_ylabel("normalized fitness F_i")
    ax.set_ylim(0, 1)
    right = ax.twinx()
    nodes = np.asarray([[r["nodes"][i] for r in runs] for i in range(iterations)])
    right.plot(xs, np.median(nodes, axis=1), "s--", color="tab:orange", label="N (median)")
    right.fill_between(xs, nodes.min(axis=1), nodes.max(axis=1), color="tab:orange", alpha=0.12)
    right.set_ylabel("number of nodes N")
    handles = ax.get_legend_handles_labels()
    more = right.get_legend_handles_labels()
    ax.legend(handles[0] + more[0], handles[1] + more[1], loc="lower right", fontsize=8)
    ax.set_title(f"On-line GLAS on the thesis stream, {len(runs)} seeds (Figure 6.2)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    gain = q[-1, 1] - q[max(0, iterations - 3), 1]
    out.append(
        Figure(
            relative,
            "Normalized fitness and N per learning iteration.",
            "Figure 6.2",
            f"The median F_i rises from {q[0, 1]:.3f} to {q[-1, 1]:.3f} (by {gain:.3f} over "
            "the last two iterations); the thesis' N settles at 7, ours ends at a median of "
            f"{np.median(nodes[-1]):g}. The thesis gives no F_i values to compare.",
        )
    )

    path, relative = context.figure_path("glas-standard-task")
    fig, ax = plt.subplots(figsize=(7, 4))
    colors = {"GLAS": "tab:blue", "Q-learning": "tab:grey", "LSTM (supervised)": "tab:green"}
    for name, results in task_runs.items():
        length = max(len(r.curve) for r in results)
        grid = np.full((len(results), length), np.nan)
        for i, r in enumerate(results):
            grid[i, : len(r.curve)] = r.curve
            grid[i, len(r.curve) :] = 0.0 if r.reached else np.nan
        median = np.nanmedian(grid, axis=0)
        loops = (np.arange(length) + 1) * 25
        ax.plot(loops, np.maximum(median, 1e-4), label=name, color=colors.get(name))
    ax.set_yscale("log")
    ax.set_xlabel("outer loops")
    ax.set_ylabel("greedy errors per stimulus (median epoch)")
    ax.set_title("Standard 1-2-AX: learning curves")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    out.append(
        Figure(
            relative,
            "Share of greedy errors per epoch, median over seeds (a learner "
            "that met the criterion counts as error-free afterwards).",
            "the standard task of Hazy et al. (2007)",
            "Not in the thesis.",
        )
    )
    return out
