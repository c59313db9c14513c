"""GLAS's compiled kernels, compiled once before any test runs.

With the extra ``fast``, numba compiles GLAS's walk and the annealing's moves the first time
they run and keeps them in ``__pycache__``. On a fresh clone that first compilation (about
6 s, more on a loaded machine) would fall on whichever test first learns a tree, and count
against its time budget; here the session's first process compiles each kernel for the
argument types the package passes it, before the tests start (and before pytest-xdist's
workers do, which then read the cache); ``make test`` fills the cache beforehand, beside the
lint. Without numba this does nothing.
"""

from __future__ import annotations

import importlib.util
from importlib import resources

import pytest


def compile_kernels() -> None:
    """Learn a small tree every way the package evaluates one: each kernel meets its types.

    The walk's types differ with whether the events' arrays are read-only (as kept) or
    copies (events of another integer type), and with whether the exhaustive search calls it.
    """
    import numpy as np

    from triune.glas import PROFILES, Events, IncrementalLearner, exhaustive, learn, load_events

    text = resources.files("triune.data").joinpath("table-5.3-events.csv")
    with resources.as_file(text) as path:
        kept = load_events(path)
    copied = Events(kept.stimuli.astype(np.int32), kept.actions.astype(np.int32), kept.rewards)
    for events in (kept, copied):
        for profile in PROFILES:
            learn(events, [2], profile=profile, n_stimuli=7, n_actions=3)
        exhaustive(events, 2, n_stimuli=7, n_actions=3)
    learner = IncrementalLearner(n_stimuli=7, n_actions=3, first_nodes=(2,))
    learner.learn(kept, learner.learn(kept, None, 0).tree, 0)


def pytest_sessionstart(session: pytest.Session) -> None:
    if hasattr(session.config, "workerinput") or importlib.util.find_spec("numba") is None:
        return  # an xdist worker: the first process has compiled them
    compile_kernels()
