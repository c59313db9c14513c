"""The on-line GLAS experiment's figure: F_i and the greedy accuracy over learning iterations."""

from __future__ import annotations

from typing import Any

import numpy as np

from triune.experiments._registry import Context, Figure


def figure_6_2(
    context: Context,
    by_iteration: list[list[float]],
    runs: list[dict[str, Any]],
    task_runs: dict[str, list[Any]],
    iterations: int,
    thesis_n: int,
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
            f"The median F_i goes from {q[0, 1]:.3f} to {q[-1, 1]:.3f} (by {gain:+.3f} over "
            f"the last two iterations); the thesis' N settles at {thesis_n}, ours ends at a "
            f"median of {np.median(nodes[-1]):g}. The thesis gives no F_i values to compare.",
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
