"""The assistive-generalization experiment's figures."""

from __future__ import annotations

from types import ModuleType
from typing import Any

import numpy as np

from triune.experiments._registry import Context, Figure

COLORS = {
    "none": "#7f7f7f",
    "thesis": "#1f77b4",
    "markov1": "#ff7f0e",
    "ngram": "#8c564b",
    "pomdp": "#e377c2",
    "learning": "#2ca02c",
    "learning-network": "#17becf",
    "bayes": "#d62728",
    "oracle": "#9467bd",
}
SOURCE = "our generated users of the suggestion agent of chapter 4"
NOT_IN_THESIS = "Not in the thesis: it measured no users over days."


def _per_order(plt: ModuleType, orders: list[str]) -> tuple[Any, list[Any]]:
    """A figure of one panel an order, side by side, the panels titled and sharing y."""
    fig, axes = plt.subplots(1, len(orders), figsize=(4.4 * len(orders), 3.6), sharey=True)
    panels = list(np.atleast_1d(axes))
    for axis, order in zip(panels, orders, strict=True):
        axis.set_title(f"order {order}", fontsize=10)
    return fig, panels


def _saved(plt: ModuleType, fig: Any, path: Any) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def by_day_figure(
    plt: ModuleType, context: Context, by_day: dict[str, dict[str, list[float]]]
) -> Figure:
    """The accept rate day by day, per order and agent (means over users and seeds)."""
    path, relative = context.figure_path("assistive-generalization-by-day")
    orders = list(by_day)
    fig, panels = _per_order(plt, orders)
    for axis, order in zip(panels, orders, strict=True):
        for agent, rates in by_day[order].items():
            days = np.arange(1, len(rates) + 1)
            axis.plot(days, rates, color=COLORS[agent], label=agent, linewidth=1.2)
        axis.set_xlabel("day")
        axis.set_ylim(-0.05, 1.05)
    panels[0].set_ylabel("suggestions accepted a want")
    panels[-1].legend(fontsize=7, loc="center right")
    _saved(plt, fig, path)
    return Figure(
        relative,
        "The accept rate day by day, for users of each order: each agent's mean over the "
        "users and seeds.",
        SOURCE,
        NOT_IN_THESIS,
    )


def gap_figure(
    plt: ModuleType, context: Context, per_user: dict[str, dict[str, list[float]]]
) -> Figure:
    """Per user, each predicting agent's accept rate less bayes', by order."""
    path, relative = context.figure_path("assistive-generalization-gap")
    orders = list(per_user)
    agents = [a for a in ("markov1", "ngram", "pomdp", "learning") if a in per_user[orders[0]]]
    fig, panels = _per_order(plt, orders)
    for axis, order in zip(panels, orders, strict=True):
        bayes = np.asarray(per_user[order]["bayes"])
        for k, agent in enumerate(agents):
            gaps = np.asarray(per_user[order][agent]) - bayes
            spread = np.linspace(-0.15, 0.15, len(gaps)) if len(gaps) > 1 else np.zeros(1)
            axis.scatter(k + spread, gaps, s=10, color=COLORS[agent])
            axis.hlines(gaps.mean(), k - 0.3, k + 0.3, color="#222222", linewidth=1.2)
        axis.axhline(0.0, color="#888888", linewidth=0.8)
        axis.set_xticks(range(len(agents)), agents, fontsize=8)
    panels[0].set_ylabel("accept rate less bayes', last 7 days")
    _saved(plt, fig, path)
    return Figure(
        relative,
        "The gap to the ceiling, user by user: each predicting agent's accept rate in the last "
        "7 days less that of bayes, which knows the user's true profile (a dot a user, its "
        "seeds' mean; the bar the mean over users).",
        SOURCE,
        NOT_IN_THESIS,
    )


def confidence_figure(
    plt: ModuleType, context: Context, curve: dict[str, list[dict[str, float]]]
) -> Figure:
    """Interactions saved against wrong suggestions shown, as --min-confidence varies."""
    path, relative = context.figure_path("assistive-generalization-confidence")
    fig, axis = plt.subplots(figsize=(5.6, 4.0))
    for agent, points in curve.items():
        wrong = [p["wrong_per_day"] for p in points]
        saved = [p["saved_per_want"] for p in points]
        axis.plot(wrong, saved, marker="o", markersize=3, color=COLORS[agent], label=agent)
    if "learning" in curve:
        for p in curve["learning"]:
            axis.annotate(
                f"{p['min_confidence']:g}",
                (p["wrong_per_day"], p["saved_per_want"]),
                fontsize=6,
                textcoords="offset points",
                xytext=(3, 3),
            )
    axis.set_xlabel("wrong suggestions shown a day")
    axis.set_ylabel("interactions saved a want (against none)")
    axis.legend(fontsize=7)
    _saved(plt, fig, path)
    return Figure(
        relative,
        "What --min-confidence trades, over every user: interactions saved a want against "
        "wrong suggestions shown a day, as the threshold goes from 0 to 0.9 (learning's "
        "points labelled with it).",
        SOURCE,
        NOT_IN_THESIS,
    )
