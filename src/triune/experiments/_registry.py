"""The registry of experiments that ``triune reproduce`` runs."""

from __future__ import annotations

import builtins
import importlib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any, Literal, TypeVar, get_args

import numpy as np

from triune._parallel import Mapper
from triune._progress import Progress, Task
from triune.errors import ExperimentError
from triune.experiments._prose import prose_problems, unsourced_numbers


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


R = TypeVar("R")

ReferenceSource = Literal["thesis", "literature", "ours"]
"""Whose value a check compares with: the thesis', another publication's, or our own goal."""
REFERENCE_SOURCES: tuple[ReferenceSource, ...] = get_args(ReferenceSource)

Status = Literal["agrees", "differs", "failed"]
"""An experiment's verdict: every comparable check agrees, some check differs, or it raised."""


@dataclass(frozen=True)
class Check:
    """One quantity set against a reference, with a verdict.

    Attributes:
        quantity: What is compared.
        reference: The value compared with (a number, or words for a qualitative claim).
        ours: Our value.
        agrees: Whether ours agrees with the reference by the rule given in ``note``;
            ``None`` only when the two cannot be compared, and then
            ``not_comparable`` says why.
        note: The rule (a tolerance, a relation), or why ours differs.
        reference_source: Whose the reference is: ``thesis``, ``literature`` or
            ``ours`` (a goal we set ourselves).
        not_comparable: Why there is no verdict (one line); set exactly when
            ``agrees`` is ``None``.

    Raises:
        ExperimentError: an unknown source, a verdict that is not true, false or
            ``None``, or a missing (or superfluous) reason for having no verdict.
    """

    quantity: str
    reference: Any
    ours: Any
    agrees: bool | None
    note: str = ""
    reference_source: ReferenceSource = "thesis"
    not_comparable: str | None = None

    def __post_init__(self) -> None:
        where = f"check {self.quantity!r}"
        if self.reference_source not in REFERENCE_SOURCES:
            raise ExperimentError(
                f"{where}: reference_source must be one of {', '.join(REFERENCE_SOURCES)}, "
                f"got {self.reference_source!r}"
            )
        verdict: object = self.agrees
        if isinstance(verdict, np.bool_):  # a comparison of numpy numbers
            verdict = bool(verdict)
            object.__setattr__(self, "agrees", verdict)
        if verdict is None:
            reason = self.not_comparable
            if not isinstance(reason, str) or not reason.strip() or "\n" in reason:
                raise ExperimentError(
                    f"{where}: a check without a verdict needs not_comparable, a one-line reason"
                )
        elif not isinstance(verdict, bool):
            raise ExperimentError(f"{where}: agrees must be true, false or None, got {verdict!r}")
        elif self.not_comparable is not None:
            raise ExperimentError(f"{where}: not_comparable is only for a check without a verdict")

    @property
    def verdict(self) -> str:
        """``agrees``, ``differs`` or ``not comparable``."""
        if self.agrees is None:
            return "not comparable"
        return "agrees" if self.agrees else "differs"


@dataclass
class Outcome:
    """What an experiment returns: text, numbers, figures and checks for the report.

    Attributes:
        summary: Markdown: what was run and what it shows.
        numbers: Every number of the result, as JSON data (goes to ``results.json``).
        figures: The figures written under the context's folder.
        checks: Our values against their references; at least one must have a verdict.
    """

    summary: str
    numbers: dict[str, Any]
    figures: list[Figure] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)

    @property
    def differing(self) -> list[Check]:
        """The checks that do not agree."""
        return [c for c in self.checks if c.agrees is False]

    @property
    def status(self) -> Status:
        """``differs`` when some check does not agree, else ``agrees``."""
        return "differs" if self.differing else "agrees"

    def validate(self, experiment: str) -> None:
        """Refuse an outcome that no check judges, or whose summary is not finished prose.

        Raises:
            ExperimentError: no check has a verdict; or the summary holds a placeholder left
                unformatted (``{GAMMAS[0]:g}``) or a word twice in a row ("the the").
        """
        if not any(c.agrees is not None for c in self.checks):
            raise ExperimentError(
                f"experiment {experiment!r} returned no check with a verdict, so nothing says "
                "whether it reproduces what it claims"
            )
        problems = prose_problems(self.summary)
        if problems:
            raise ExperimentError(f"experiment {experiment!r}: its summary has {problems[0]}")
        checked = [[c.reference, c.ours, c.note] for c in self.checks]
        stray = unsourced_numbers(self.summary, [self.numbers, checked])
        if stray:
            raise ExperimentError(
                f"experiment {experiment!r}: its summary says {', '.join(stray[:5])}, which no "
                "number of its results or its checks gives (write prose from the results)"
            )


@dataclass
class Context:
    """What an experiment's ``run`` receives.

    Attributes:
        seed: The base seed; an experiment derives all its randomness from it.
        quick: Run a reduced configuration (for smoke tests); the report says so.
        directory: The report folder being written.
        progress: Where to show progress.
        mapper: How :meth:`map` makes the runs: the builtin ``map`` (here, in order), a
            process pool's, or a Dask cluster's (see ``triune reproduce --jobs`` and
            ``--dask``).
    """

    seed: int
    quick: bool
    directory: Path
    progress: Progress
    mapper: Mapper = builtins.map

    def map(
        self,
        fn: Callable[[Any], R],
        items: Sequence[Any],
        advance: Task | Callable[[], None] | None = None,
    ) -> list[R]:
        """``fn`` over ``items``, the results in order, made by :attr:`mapper`.

        Unless the runs are made here, ``fn`` and the items must be picklable. Each run
        must depend on its item alone (its own seed), so that the results do not depend on
        where it ran. ``advance`` is called as each result comes; a progress
        :class:`~triune._progress.Task` is advanced, and its line names the item whose
        result comes next (the oldest under way).
        """
        task, step = (advance, advance.advance) if isinstance(advance, Task) else (None, advance)
        out: list[R] = []
        if task is not None and items:
            task.under_way(unit_name(items[0]))
        for result in self.mapper(fn, items):
            out.append(result)
            if step is not None:
                step()
            if task is not None:
                task.under_way(unit_name(items[len(out)]) if len(out) < len(items) else None)
        return out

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


def unit_name(item: Any) -> str:
    """An item of a map as a progress line names it: a tuple's words and numbers, or its text."""
    if isinstance(item, tuple):
        parts = [unit_name(x) for x in item if isinstance(x, str | int | float | tuple)]
        return ", ".join(parts)
    return str(item) if isinstance(item, str | int | float) else type(item).__name__


Run = Callable[[Context], Outcome]


@dataclass(frozen=True)
class Experiment:
    """A result of the thesis that triune regenerates.

    Attributes:
        name: Its name on the command line (``triune reproduce NAME``).
        title: A one-line title.
        reproduces: What of the thesis it reproduces (``"Figures 5.8 and 5.9"``).
        run: Runs it and returns its :class:`Outcome`.
        extras: The optional extras it cannot run without (its module imports them only
            inside ``run``, so that listing the experiments needs none).
        named_only: Run only when named (a long study): ``triune reproduce`` without
            names leaves it out.
    """

    name: str
    title: str
    reproduces: str
    run: Run
    extras: tuple[str, ...] = ()
    named_only: bool = False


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

    def register(
        self,
        name: str,
        *,
        title: str,
        reproduces: str,
        extras: tuple[str, ...] = (),
        named_only: bool = False,
    ) -> Callable[[Run], Run]:
        """Decorator: register the decorated ``run(context) -> Outcome`` function."""

        def decorate(run: Run) -> Run:
            self.add(Experiment(name, title, reproduces, run, extras, named_only))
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
        """The named experiments in the order given (each once).

        When none is named: every one but those that run only when named.
        """
        if not names:
            return [e for e in self._experiments.values() if not e.named_only]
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


def register(
    name: str,
    *,
    title: str,
    reproduces: str,
    extras: tuple[str, ...] = (),
    named_only: bool = False,
) -> Callable[[Run], Run]:
    """Register an experiment in :data:`REGISTRY` (a decorator on its ``run`` function)."""
    return REGISTRY.register(
        name, title=title, reproduces=reproduces, extras=extras, named_only=named_only
    )
