"""The registry of experiments that ``triune reproduce`` runs."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from triune.errors import ExperimentError
from triune.experiments._progress import Progress


@dataclass(frozen=True)
class Figure:
    """A figure an experiment wrote into the report.

    Attributes:
        file: Its path relative to the report folder (``figures/...``).
        caption: What it shows.
        reproduces: The thesis figure or table it reproduces (``"Figure 5.8"``).
        closeness: How close it is to the thesis, in words and numbers.
    """

    file: str
    caption: str
    reproduces: str
    closeness: str


@dataclass(frozen=True)
class Check:
    """One quantity of the thesis set against ours.

    Attributes:
        quantity: What is compared.
        thesis: The thesis' value (``None`` when the thesis gives no number).
        ours: Our value.
        agrees: Whether they agree within the stated tolerance; ``None`` when
            the comparison is qualitative.
        note: The tolerance, or why they differ.
    """

    quantity: str
    thesis: Any
    ours: Any
    agrees: bool | None
    note: str = ""


@dataclass
class Outcome:
    """What an experiment returns: text, numbers, figures and checks for the report.

    Attributes:
        summary: Markdown: what was run and what it shows.
        numbers: Every number of the result, as JSON data (goes to ``results.json``).
        figures: The figures written under the context's folder.
        checks: The thesis' values against ours.
    """

    summary: str
    numbers: dict[str, Any]
    figures: list[Figure] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)


@dataclass
class Context:
    """What an experiment's ``run`` receives.

    Attributes:
        seed: The base seed; an experiment derives all its randomness from it.
        quick: Run a reduced configuration (for smoke tests); the report says so.
        directory: The report folder being written.
        progress: Where to show progress.
    """

    seed: int
    quick: bool
    directory: Path
    progress: Progress

    def figure_path(self, stem: str, suffix: str = ".png") -> tuple[Path, str]:
        """Return where to write a figure: its absolute path and its path relative to the report."""
        folder = self.directory / "figures"
        folder.mkdir(parents=True, exist_ok=True)
        relative = f"figures/{stem}{suffix}"
        return self.directory / relative, relative

    def pyplot(self) -> ModuleType | None:
        """Return ``matplotlib.pyplot`` on a file-only backend; ``None`` if it is not installed."""
        try:
            import matplotlib

            matplotlib.use("Agg")
            return importlib.import_module("matplotlib.pyplot")
        except ImportError:
            return None


Run = Callable[[Context], Outcome]


@dataclass(frozen=True)
class Experiment:
    """A result of the thesis that triune regenerates.

    Attributes:
        name: Its name on the command line (``triune reproduce NAME``).
        title: A one-line title.
        reproduces: What of the thesis it reproduces (``"Figures 5.8 and 5.9"``).
        run: Runs it and returns its :class:`Outcome`.
    """

    name: str
    title: str
    reproduces: str
    run: Run


class ExperimentRegistry:
    """Experiments by name, in registration order."""

    def __init__(self) -> None:
        self._experiments: dict[str, Experiment] = {}

    def add(self, experiment: Experiment) -> Experiment:
        """Register ``experiment``.

        Raises:
            ExperimentError: the name is taken or empty.
        """
        if not experiment.name or experiment.name != experiment.name.strip():
            raise ExperimentError(
                f"experiment name must be a non-empty word, got {experiment.name!r}"
            )
        if experiment.name in self._experiments:
            raise ExperimentError(f"an experiment called {experiment.name!r} is already registered")
        self._experiments[experiment.name] = experiment
        return experiment

    def register(self, name: str, *, title: str, reproduces: str) -> Callable[[Run], Run]:
        """Decorator: register the decorated ``run(context) -> Outcome`` function."""

        def decorate(run: Run) -> Run:
            self.add(Experiment(name, title, reproduces, run))
            return run

        return decorate

    def get(self, name: str) -> Experiment:
        """Return the experiment called ``name``.

        Raises:
            ExperimentError: none is; the message lists the registered ones.
        """
        try:
            return self._experiments[name]
        except KeyError:
            known = ", ".join(self._experiments) or "none"
            raise ExperimentError(f"no experiment called {name!r}; registered: {known}") from None

    def select(self, names: Sequence[str] = ()) -> list[Experiment]:
        """The named experiments in the order given (each once); all when none is named."""
        if not names:
            return list(self._experiments.values())
        return [self.get(name) for name in dict.fromkeys(names)]

    def names(self) -> list[str]:
        """Every registered name, in registration order."""
        return list(self._experiments)

    def __iter__(self) -> Iterator[Experiment]:
        return iter(list(self._experiments.values()))

    def __len__(self) -> int:
        return len(self._experiments)


REGISTRY = ExperimentRegistry()
"""The experiments ``triune reproduce`` knows."""


def register(name: str, *, title: str, reproduces: str) -> Callable[[Run], Run]:
    """Register an experiment in :data:`REGISTRY` (a decorator on its ``run`` function)."""
    return REGISTRY.register(name, title=title, reproduces=reproduces)
