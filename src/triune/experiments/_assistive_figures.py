"""The assistive experiment's pictures: the building, the network, the study and the dynamics."""

from __future__ import annotations

import statistics
from typing import Any

from triune._graphviz import render
from triune.assistive.users import COST_MODELS
from triune.assistive.world import Building, assemble, building_dot, network_dot
from triune.bn import Recorder
from triune.experiments._assistive_scenarios import (
    BOXES,
    COFFEE_LEADS,
    ELV2_STILL,
    FEWER,
    FEWER_36,
    FIRST_AFTER,
    RADIO_ABOVE,
    WATER_LEADS,
    do_columns,
)
from triune.experiments._registry import Context, Figure


def drawings(context: Context, building: Building) -> list[Figure]:
    """The building and the assembled network, when Graphviz is installed."""
    out = []
    for stem, dot, caption, reproduces, note in (
        ("assistive-figure-4.4", building_dot(building), "The default building, by floor.",
         "Figure 4.4", "Our reconstruction: the thesis' figure is not in its text."),
        ("assistive-figure-4.6", network_dot(building), "The assembled behavior network.",
         "Figure 4.6", f"{len(assemble(building).behaviors)} behaviors: DO in the solid frame, GO "
         "in the dashed one; conflicter links red with arrows, successor links without."),
    ):  # fmt: skip
        path, relative = context.figure_path(stem, ".svg")
        if render(dot, path).drawn:
            out.append(Figure(relative, caption, reproduces, note))
    return out


def plots(
    context: Context,
    totals: dict[str, dict[str, list[int]]],
    hall1: Recorder,
    room3: Recorder,
    elv2: Recorder,
    names: list[str],
    verdicts: dict[str, bool | None],
) -> list[Figure]:
    """Figure 4.7's boxes, then the activations of Figures 4.8–4.10 and of ELV2."""
    plt = context.pyplot()
    if plt is None:
        return []
    return [
        _cost_boxes(context, plt, totals, names, verdicts),
        *_activations(context, plt, hall1, room3, elv2, verdicts),
    ]


def _cost_boxes(
    context: Context,
    plt: Any,
    totals: dict[str, dict[str, list[int]]],
    names: list[str],
    verdicts: dict[str, bool | None],
) -> Figure:
    """Figure 4.7: interactions per run in each scenario, by both costings."""
    path, relative = context.figure_path("assistive-figure-4.7")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    for ax, (model, label) in zip(axes, COST_MODELS.items(), strict=True):
        ax.boxplot(
            [totals[model][n] for n in names],
            patch_artist=True,
            boxprops={"facecolor": "#c6d9f0"},
        )
        ax.set_xticks(range(1, len(names) + 1), [n.replace(", ", ",\n") for n in names], fontsize=7)
        ax.set_title(f"costed by {label}", fontsize=10)
    axes[0].set_ylabel("interactions per run")
    fig.suptitle("Interactions to do three objectives (Figure 4.7; the fourth box is ours)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    means = [statistics.mean(totals["screen"][n]) for n in names]
    ordered = all(
        verdicts[q]
        for q in (
            FEWER,
            FEWER_36,
        )
    )
    boxes = verdicts[BOXES]
    return Figure(
        relative,
        "Interactions per run in each scenario, costed by the menu screen and by the thesis' "
        "middle-of-the-menu rule.",
        "Figure 4.7",
        ("The same ordering as" if ordered else "Not the ordering of")
        + " the thesis' first three boxes on the screen's costs ("
        + ", ".join(f"{n} {m:.1f}" for n, m in zip(names, means, strict=True))
        + "), "
        + ("with boxes of some width, as the thesis' have." if boxes else "but no boxes."),
    )


def _activations(
    context: Context,
    plt: Any,
    hall1: Recorder,
    room3: Recorder,
    elv2: Recorder,
    verdicts: dict[str, bool | None],
) -> list[Figure]:
    """Figures 4.8–4.10 and ELV2: the DO behaviors' activations, step by step."""
    out = []
    first_after = verdicts[FIRST_AFTER]
    coffee = verdicts[COFFEE_LEADS]
    water = verdicts[WATER_LEADS]
    radio = verdicts[RADIO_ABOVE]
    still = verdicts[ELV2_STILL]
    for stem, recorder, title, reproduces, note, window in (
        (
            "assistive-figure-4.8",
            hall1,
            "At HALL1, no objectives; TIME_COFFEE from step 60",
            "Figure 4.8",
            ("The first suggestion follows deliberation" if first_after else "The first "
             "suggestion does not follow deliberation")
            + ("; coffee leads after TIME_COFFEE, as in the thesis." if coffee
               else "; coffee does not lead after TIME_COFFEE, unlike the thesis."),
            None,
        ),
        (
            "assistive-figure-4.9",
            room3,
            "At ROOM3, objectives water and radio, path COR1 → HALL1",
            "Figure 4.9",
            "DO_WATER at HALL1 leads the DO behaviors in the first 20 steps, as in the thesis."
            if water
            else "DO_WATER at HALL1 does not lead the DO behaviors, unlike the thesis.",
            (0, 60),
        ),
        (
            "assistive-figure-4.10",
            room3,
            "The same, at steady state",
            "Figure 4.10",
            "DO_RADIO at ROOM1 above DO_WATER at ROOM2, as in the thesis."
            if radio
            else "DO_RADIO at ROOM1 not above DO_WATER at ROOM2, unlike the thesis.",
            (200, 300),
        ),
        (
            "assistive-elv2",
            elv2,
            "At ELV2 with nothing (DO behaviors only)",
            "section 4.6.2",
            "Every DO behavior stays at zero and nothing is suggested, as the thesis expects."
            if still
            else "Some DO behavior moves or a suggestion is made, unlike what the thesis "
            "expects.",
            None,
        ),
    ):  # fmt: skip
        path, relative = context.figure_path(stem)
        fig, ax = plt.subplots(figsize=(9, 4.5))
        part = (
            recorder
            if window is None
            else Recorder(
                recorder.network, [r for r in recorder.results if window[0] <= r.step < window[1]]
            )
        )
        part.plot(ax=ax, behaviors=do_columns(part), title=title, theta=window is None)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        out.append(Figure(relative, title + ".", reproduces, note))
    return out
