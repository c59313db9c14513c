"""Running experiments and writing their report folder (Markdown, figures, JSON)."""

from __future__ import annotations

import datetime
import json
import os
import platform
import shutil
import sys
import tempfile
import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from triune import __version__
from triune._checks import is_whole
from triune._extras import missing, require
from triune._jsonable import to_jsonable
from triune._parallel import check_dask, spread
from triune._progress import Progress
from triune.errors import ExperimentError
from triune.experiments._registry import (
    REGISTRY,
    Check,
    Context,
    Experiment,
    ExperimentRegistry,
    Outcome,
    Status,
)

REPORT_FILE = "report.md"
RESULTS_FILE = "results.json"


@dataclass(frozen=True)
class Entry:
    """One experiment's run: its outcome, or the error that stopped it."""

    experiment: Experiment
    outcome: Outcome | None
    error: str | None
    seconds: float

    @property
    def ok(self) -> bool:
        """Whether the experiment ran to the end."""
        return self.outcome is not None

    @property
    def status(self) -> Status:
        """``failed`` when it raised, else what its checks say (``agrees`` or ``differs``)."""
        return "failed" if self.outcome is None else self.outcome.status


@dataclass(frozen=True)
class Report:
    """A written report folder."""

    directory: Path
    entries: tuple[Entry, ...]

    @property
    def failed(self) -> tuple[Entry, ...]:
        """The experiments that raised."""
        return tuple(e for e in self.entries if not e.ok)


def reproduce(
    names: Sequence[str] = (),
    directory: Path | str = "report",
    *,
    seed: int = 0,
    quick: bool = False,
    progress: Progress | None = None,
    registry: ExperimentRegistry = REGISTRY,
    jobs: int = 1,
    dask: str | None = None,
) -> Report:
    """Run the named experiments (all when none is named) and write the report folder.

    The folder is written beside its destination and moved into place when
    complete, so an interrupted run leaves any previous report intact. An
    experiment that raises is reported as failed; the others still run.

    Args:
        names: Experiments to run, in this order.
        directory: The report folder; an existing one is replaced only if it is
            empty or a report written by triune.
        seed: Base seed handed to every experiment.
        quick: Run the reduced configurations (the report says so).
        progress: Where to show progress; standard error by default.
        registry: Where to look experiments up.
        jobs: How many processes each experiment may spread its runs over; the numbers do
            not depend on it.
        dask: A Dask cluster to spread the runs over instead: a scheduler's address
            (``tcp://host:8786``) or ``local:N`` (needs the extra ``dask``).

    Raises:
        ExperimentError: an unknown name, or a destination triune must not replace.
        ValidationError: ``dask`` is malformed, names a scheduler that does not answer, or
            comes with ``jobs`` > 1.
        MissingExtraError: an extra the experiments need is not installed (checked
            before anything runs).
    """
    if not is_whole(jobs) or jobs < 1:
        raise ExperimentError(f"reproduce: jobs must be a whole number >= 1, got {jobs!r}")
    if dask is not None:
        check_dask(dask, "reproduce: dask")
        if jobs > 1:
            raise ExperimentError("reproduce: jobs and dask exclude each other")
        require(("dask",), "reproducing on a Dask cluster")
    experiments = registry.select(names)
    absent = set(missing(extra for e in experiments for extra in e.extras))
    needing = [e.name for e in experiments if absent & set(e.extras)]
    require(sorted(absent), "reproducing " + ", ".join(needing))
    target = Path(directory)
    _check_replaceable(target)
    progress = progress if progress is not None else Progress()
    target.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        entries = []
        with spread(jobs, dask) as mapper:
            for experiment in experiments:
                context = Context(
                    seed=seed, quick=quick, directory=scratch, progress=progress, mapper=mapper
                )
                entries.append(_run_one(experiment, context, progress))
        meta = _meta(seed, quick)
        (scratch / RESULTS_FILE).write_text(
            json.dumps(_results(entries, meta), indent=2) + "\n", encoding="utf-8"
        )
        left_out = [e for e in registry if e.named_only and e not in experiments]
        (scratch / REPORT_FILE).write_text(
            render_markdown(entries, meta, left_out), encoding="utf-8"
        )
        if target.exists():
            shutil.rmtree(target)
        os.replace(scratch, target)
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    return Report(target, tuple(entries))


def _run_one(experiment: Experiment, context: Context, progress: Progress) -> Entry:
    start = time.perf_counter()
    progress.write(f"reproducing {experiment.name}: {experiment.title}")
    try:
        outcome = experiment.run(context)
        outcome.validate(experiment.name)
    except Exception:
        error = traceback.format_exc()
        entry = Entry(experiment, None, error, time.perf_counter() - start)
        progress.write(f"{experiment.name}: failed in {entry.seconds:.1f} s\n{error}")
        return entry
    entry = Entry(experiment, outcome, None, time.perf_counter() - start)
    progress.write(f"{experiment.name}: {_status_text(entry)} in {entry.seconds:.1f} s")
    return entry


def _status_text(entry: Entry) -> str:
    """The status, and for ``differs`` how many checks differ."""
    if entry.outcome is None or entry.status != "differs":
        return entry.status
    checks = entry.outcome.checks
    judged = sum(c.agrees is not None for c in checks)
    return f"differs ({len(entry.outcome.differing)} of {judged} checks)"


def _check_replaceable(target: Path) -> None:
    if not target.exists():
        return
    if not target.is_dir():
        raise ExperimentError(f"cannot write the report to {target}: it is a file, not a folder")
    if not any(target.iterdir()):
        return
    results = target / RESULTS_FILE
    try:
        written_by_triune = "triune" in json.loads(results.read_text(encoding="utf-8"))
    except (OSError, ValueError, TypeError):
        written_by_triune = False
    if not written_by_triune:
        raise ExperimentError(
            f"refusing to replace {target}: it is not empty and holds no {RESULTS_FILE} written "
            "by triune; choose another --output folder"
        )


def _meta(seed: int, quick: bool) -> dict[str, Any]:
    return {
        "triune": __version__,
        "generated": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "seed": seed,
        "quick": quick,
        "python": platform.python_version(),
        "platform": f"{platform.system()} {platform.machine()}",
        "command": " ".join(["triune", *sys.argv[1:]]) if sys.argv else "triune",
    }


def _results(entries: Sequence[Entry], meta: dict[str, Any]) -> dict[str, Any]:
    experiments: dict[str, Any] = {}
    for e in entries:
        item: dict[str, Any] = {
            "title": e.experiment.title,
            "reproduces": e.experiment.reproduces,
            "status": e.status,
            "seconds": round(e.seconds, 3),
        }
        if e.outcome is not None:
            item["differing"] = [c.quantity for c in e.outcome.differing]
            item["numbers"] = to_jsonable(e.outcome.numbers)
            item["checks"] = to_jsonable(e.outcome.checks)
            item["figures"] = to_jsonable(e.outcome.figures)
        else:
            item["error"] = e.error
        experiments[e.experiment.name] = item
    return {**meta, "experiments": experiments}


def _cell(value: Any) -> str:
    if value is None:
        return "none given"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value).replace("|", "\\|").replace("\n", " ")


def _verdict(check: Check) -> str:
    if check.agrees is None:
        return f"{check.verdict}: {check.not_comparable}"
    return check.verdict if check.agrees else f"**{check.verdict}**"


def render_markdown(
    entries: Sequence[Entry], meta: dict[str, Any], left_out: Sequence[Experiment] = ()
) -> str:
    """The report's Markdown text; ``left_out``: the experiments that run only when named."""
    configuration = (
        "the quick (reduced) configuration" if meta["quick"] else "the full configuration"
    )
    lines = [
        "# triune: reproduction report",
        "",
        f"Generated {meta['generated']} by triune {meta['triune']} (Python {meta['python']}, "
        f"{meta['platform']}) with seed {meta['seed']} and {configuration}. "
        f"The numbers are in `{RESULTS_FILE}`.",
        "",
    ]
    if not entries:
        lines += ["No experiment is registered yet.", ""]
        return "\n".join(lines)
    if left_out:
        lines += [
            "Not in this report: the long studies that add no result of the thesis and run "
            "only when named (`triune reproduce NAME`): "
            + "; ".join(f"`{e.name}` ({_cell(e.title)})" for e in left_out)
            + ".",
            "",
        ]
    lines += [
        "An experiment *agrees* when every check that can be compared agrees with its "
        "reference, *differs* when some check does not (its section lists which), and "
        "*failed* when it stopped with an error. Each check says whose its reference is: "
        "the thesis', another publication's (literature), or a goal of ours.",
        "",
        "| experiment | reproduces | status | time |",
        "|---|---|---|---|",
    ]
    for e in entries:
        status = _status_text(e) if e.status == "agrees" else f"**{_status_text(e)}**"
        lines.append(
            f"| [{e.experiment.name}](#{e.experiment.name}) | {_cell(e.experiment.reproduces)} "
            f"| {status} | {e.seconds:.1f} s |"
        )
    lines.append("")
    for e in entries:
        lines += [
            f'<a id="{e.experiment.name}"></a>',
            f"## {e.experiment.title} (`{e.experiment.name}`)",
            "",
            f"Reproduces: {e.experiment.reproduces}.",
            "",
        ]
        if e.outcome is None:
            lines += ["**This experiment failed:**", "", "```", (e.error or "").rstrip(), "```", ""]
            continue
        if e.outcome.differing:
            lines += ["**Status: differs.** These checks do not agree:", ""]
            lines += [f"- {c.quantity}" for c in e.outcome.differing]
            lines.append("")
        else:
            lines += ["**Status: agrees.** Every check that can be compared agrees.", ""]
        lines += [e.outcome.summary.strip(), ""]
        if e.outcome.checks:
            lines += [
                "| quantity | reference | whose | ours | verdict | note |",
                "|---|---|---|---|---|---|",
            ]
            for c in e.outcome.checks:
                lines.append(
                    f"| {_cell(c.quantity)} | {_cell(c.reference)} | {c.reference_source} "
                    f"| {_cell(c.ours)} | {_verdict(c)} | {_cell(c.note)} |"
                )
            lines.append("")
        for f in e.outcome.figures:
            lines += [
                f"![{f.caption}]({f.file})",
                "",
                f"*{f.caption}* Reproduces {f.reproduces}. {f.closeness}",
                "",
            ]
    return "\n".join(lines)
