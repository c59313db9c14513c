"""Recording a behavior network's steps, and plotting activation over time."""

from __future__ import annotations

import os
from collections import deque
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from triune._checks import whole
from triune._extras import require
from triune._files import check_output
from triune.bn._explain import Explanation, explain
from triune.bn._links import Floats
from triune.bn._network import BehaviorNetwork
from triune.bn._step_result import NetworkStepped, StepResult
from triune.core import Event
from triune.errors import ValidationError

PLOT_FORMATS = (".png", ".svg", ".pdf")
"""The image files :meth:`Recorder.plot` writes."""

TERMS = ("state", "goals", "protect", "backward", "forward", "take", "raw", "clamped", "scaled")


RECORDER_KEEP = 100_000
"""How many recent steps a :class:`Recorder` keeps by default."""


class Recorder:
    """Keeps the steps of a network: activations, each term, θ_now and the selection.

    With ``follow=True`` it subscribes to the network's events and keeps every step the
    network runs, whoever runs it (a scenario, a codelet binding, your own loop); otherwise
    it keeps the steps run through :meth:`step` and those given to :meth:`append`.

    It keeps the most recent ``keep`` steps (100,000 by default), so that a network can be
    recorded for days in bounded memory.

    Examples:
        >>> from triune.bn import Behavior, BehaviorNetwork
        >>> net = BehaviorNetwork([Behavior("A", ["p"], [], ["g"])], state=["p"])
        >>> rec = Recorder(net)
        >>> rec.run(3)
        >>> rec.activations().shape
        (3, 1)
    """

    def __init__(
        self,
        network: BehaviorNetwork,
        results: Iterable[StepResult] = (),
        *,
        keep: int = RECORDER_KEEP,
        follow: bool = False,
    ) -> None:
        keep = whole(keep, "recorder", "keep", 1)
        self.network = network
        self.results: deque[StepResult] = deque(results, maxlen=keep)
        """The most recent steps, at most ``keep`` of them (older ones are dropped)."""
        self._unfollow = (
            network.events.subscribe(self._stepped, kinds=[NetworkStepped]) if follow else None
        )

    def _stepped(self, event: Event) -> None:
        assert isinstance(event, NetworkStepped)
        self.results.append(event.result)

    def close(self) -> None:
        """Stop following the network (a recorder made with ``follow=True``)."""
        if self._unfollow is not None:
            self._unfollow()
            self._unfollow = None

    def append(self, result: StepResult) -> None:
        """Keep ``result`` (for steps run elsewhere, for example by a scenario)."""
        self.results.append(result)

    def step(self) -> StepResult:
        """Step the network and keep the result (a following recorder keeps it as it follows)."""
        result = self.network.step()
        if self._unfollow is None:
            self.results.append(result)
        return result

    def run(self, steps: int) -> None:
        """Step the network ``steps`` times, keeping every result."""
        for _ in range(steps):
            self.step()

    @property
    def names(self) -> tuple[str, ...]:
        """The behaviors of the latest step."""
        return self.results[-1].names if self.results else self.network.names

    def activations(self) -> Floats:
        """Activations at the end of each step: one row per step, one column per behavior."""
        self._require_same_behaviors()
        return np.vstack([r.activation for r in self.results]) if self.results else np.zeros((0, 0))

    def term(self, name: str) -> Floats:
        """One term (``state``, ``goals``, ... ``scaled``) per step and behavior."""
        if name not in TERMS:
            raise ValidationError(f"recorder: unknown term {name!r}; terms: {', '.join(TERMS)}")
        self._require_same_behaviors()
        return np.vstack([getattr(r.terms, name) for r in self.results])

    def thetas(self) -> Floats:
        """θ_now each selection was made against."""
        return np.asarray([r.theta_before for r in self.results])

    def selections(self) -> list[tuple[int, str, float]]:
        """(step, behavior, activation when it won) of every selection.

        In an extended network every behavior that ran at a step is one entry, in the order
        taken.
        """
        return [
            (r.step, name, float(won))
            for r in self.results
            for name, won in zip(r.ran, r.ran_activations, strict=True)
        ]

    def explain(self, step: int, behavior: str) -> Explanation:
        """Why ``behavior`` was or was not selected at ``step``."""
        index = next((i for i, r in enumerate(self.results) if r.step == step), None)
        if index is None:
            recorded = (
                f"{self.results[0].step}..{self.results[-1].step}" if self.results else "none"
            )
            raise ValidationError(f"recorder: step {step} was not recorded; recorded: {recorded}")
        return explain(self.network, self.results[index], behavior)

    def to_json(self) -> list[dict[str, Any]]:
        """Every step with every term, as JSON data."""
        out = []
        for r in self.results:
            entry = r.to_json()
            entry["theta_now"] = r.theta_before
            entry["terms"] = {
                name: dict(zip(r.names, getattr(r.terms, name).tolist(), strict=True))
                for name in TERMS
            }
            entry["executable"] = [n for n, e in zip(r.names, r.terms.executable, strict=True) if e]
            out.append(entry)
        return out

    def plot(
        self,
        path: str | Path | None = None,
        *,
        behaviors: Sequence[str] | None = None,
        title: str | None = None,
        theta: bool = True,
        ax: Any = None,
    ) -> Any:
        """Activation over time with selections marked, as in the thesis' Figures 4.8-4.10.

        Args:
            path: Save the figure there (any format matplotlib writes).
            behaviors: The behaviors to draw; default every behavior that was ever
                above zero.
            title: The figure's title.
            theta: Draw θ_now as a dotted line.
            ax: Draw into this matplotlib axes instead of a new figure.

        Returns:
            The matplotlib figure.

        Raises:
            ValidationError: nothing recorded, or an unknown behavior.
            ImportError: matplotlib is not installed (``pip install 'triune[plot]'``).
        """
        if not self.results:
            raise ValidationError("recorder: nothing to plot; run some steps first")
        require(("plot",), "plotting")
        import matplotlib

        if ax is None:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        values = self.activations()
        chosen = self._chosen(behaviors, values)
        steps = np.asarray([r.step for r in self.results])
        if ax is None:
            fig, ax = plt.subplots(figsize=(9, 4.5))
        else:
            fig = ax.figure
        cmap = plt.get_cmap("tab10" if len(chosen) <= 10 else "tab20")
        colors = {name: cmap(i % cmap.N) for i, name in enumerate(chosen)}
        self._draw_activations(ax, chosen, colors, values, steps)
        if theta:
            ax.plot(steps, self.thetas(), color="grey", linestyle=":", linewidth=1.2, label="θ_now")
        ax.set_xlabel("step")
        ax.set_ylabel("activation")
        ax.set_title(title or "Behavior activations (▼ marks a selection)")
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        fig.tight_layout()
        if path is not None:
            _save(fig, path)
        return fig

    def _chosen(self, behaviors: Sequence[str] | None, values: np.ndarray) -> list[str]:
        """The behaviors to draw: those given (each checked), or every one ever above zero."""
        names = self.names
        chosen = (
            list(behaviors)
            if behaviors is not None
            else [n for i, n in enumerate(names) if values[:, i].max() > 0]
        )
        unknown = [b for b in chosen if b not in names]
        if unknown:
            raise ValidationError(
                f"recorder: unknown behaviors {unknown}; behaviors: {', '.join(names)}"
            )
        return chosen

    def _draw_activations(
        self,
        ax: Any,
        chosen: list[str],
        colors: dict[str, Any],
        values: np.ndarray,
        steps: np.ndarray,
    ) -> None:
        """Each chosen behavior's activation, falling to 0 where it won, and its selections."""
        won_at = {(step, name): won for step, name, won in self.selections()}
        for name in chosen:
            column = self.names.index(name)
            xs: list[float] = []
            ys: list[float] = []
            for row, step in enumerate(steps.tolist()):
                if (step, name) in won_at:  # the winner's value, then its reset to 0
                    xs += [step, step]
                    ys += [won_at[(step, name)], 0.0]
                else:
                    xs.append(step)
                    ys.append(float(values[row, column]))
            ax.plot(xs, ys, color=colors[name], label=name, linewidth=1.4)
        for step, name, won in self.selections():
            if name in colors:
                ax.plot(
                    [step],
                    [won],
                    marker="v",
                    color=colors[name],
                    markersize=8,
                    markeredgecolor="black",
                    linestyle="none",
                )

    def _require_same_behaviors(self) -> None:
        if self.results and any(r.names != self.results[0].names for r in self.results):
            raise ValidationError(
                "recorder: the network's behaviors changed during the recording; "
                "split the recording where they changed"
            )


def _save(fig: Any, path: str | Path) -> None:
    """Write ``fig`` to ``path`` whole or not at all (through a partial file)."""
    target = check_output(path, PLOT_FORMATS)
    partial = target.with_name(f".{target.name}.partial")
    try:
        fig.savefig(partial, dpi=120, format=target.suffix[1:].lower())
        os.replace(partial, target)
    finally:
        partial.unlink(missing_ok=True)
