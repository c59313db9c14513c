"""The assistive-learning experiment's figure: learning curves, per user and agent."""

from __future__ import annotations

from types import ModuleType

import numpy as np

from triune.experiments._registry import Context, Figure

COLORS = {
    "none": "#7f7f7f",
    "thesis": "#1f77b4",
    "markov1": "#ff7f0e",
    "learning": "#2ca02c",
    "oracle": "#9467bd",
}
STYLES = {"none": ":", "thesis": "--", "markov1": "-.", "learning": "-", "oracle": ":"}


def curves_figure(
    plt: ModuleType,
    context: Context,
    runs: dict[str, dict[str, np.ndarray]],
    wants: int,
    change_day: int,
) -> Figure:
    """Acceptance and interactions per want, per day, each agent's mean over the seeds."""
    path, relative = context.figure_path("assistive-learning-curves")
    profiles = list(runs)
    fig, axes = plt.subplots(2, len(profiles), figsize=(4.2 * len(profiles), 6.4), sharex=True)
    for column, profile in enumerate(profiles):
        for agent, array in runs[profile].items():
            days = np.arange(1, array.shape[1] + 1)
            style = {"color": COLORS[agent], "linestyle": STYLES[agent], "label": agent}
            axes[0][column].plot(days, array[:, :, 0].mean(axis=0) / wants, **style)
            axes[1][column].plot(days, array[:, :, 1].mean(axis=0) / wants, **style)
        axes[0][column].set_title(profile, fontsize=10)
        axes[0][column].set_ylim(-0.05, 1.05)
        axes[1][column].set_xlabel("day")
        if profile == "routine-change":
            for row in (0, 1):
                axes[row][column].axvline(change_day, color="#444444", linewidth=0.8)
    axes[0][0].set_ylabel("suggestions accepted a want")
    axes[1][0].set_ylabel("interactions a want")
    axes[0][-1].legend(fontsize=8, loc="lower right")
    fig.suptitle("Learning curves: each agent's mean over the seeds, day by day")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Figure(
        relative,
        "Acceptance of suggestions and interactions per want, day by day, per user and agent "
        "(the line on routine-change marks the day its routine changes).",
        "the suggestion agent of chapter 4 on our simulated users",
        "Not in the thesis: it measured no users over days.",
    )
