"""Where independent runs are made: here, in local processes, or on a Dask cluster.

:func:`spread` opens one of the three for a whole sweep and gives back a ``map`` that
yields the results in the order of the items, whatever order they finish in. Every run
must depend on its item alone (its own seed), so the results do not depend on where it
ran; on a cluster the function and the items travel by pickle.

A Dask cluster (the extra ``dask``) is named by a scheduler's address
(``tcp://host:8786``) or, for one made on this machine for the sweep, ``local:N``: N
worker processes of one thread each and no dashboard. When a worker is lost mid-sweep
the scheduler gives its runs to another worker; a run that raises is not retried.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from typing import Any

from triune._checks import is_whole
from triune._extras import require
from triune._limits import clip
from triune.errors import ValidationError

Mapper = Callable[[Callable[[Any], Any], Iterable[Any]], Iterator[Any]]
"""A ``map``: the builtin (serial), a process pool's, or :func:`spread`'s."""

CONNECT_SECONDS = 10
"""How long to wait for a scheduler to answer before giving up."""
MOST_LOCAL_WORKERS = 64
"""The most processes ``--jobs`` or ``local:N`` starts on this machine."""
LOST_WORKERS = 3
"""How many workers may die holding one run before a local cluster gives it up."""

QUIET_SCHEDULER = {"dashboard_address": "127.0.0.1:0"}
"""A local scheduler's health and metrics pages (it always serves them) on a free local port."""

_LOCAL = re.compile(r"local:([0-9]{1,4})")
_ADDRESS = re.compile(r"(tcp|tls|inproc|ucx|ws|wss)://\S+")


def check_dask(address: str, where: str = "--dask") -> None:
    """Raise :class:`ValidationError` unless ``address`` is ``local:N`` or a scheduler's address."""
    local = _LOCAL.fullmatch(address)
    if local is not None:
        if int(local.group(1)) < 1:
            raise ValidationError(f"{where}: a local cluster needs a worker or more, got {address}")
        if int(local.group(1)) > MOST_LOCAL_WORKERS:
            raise ValidationError(
                f"{where}: a local cluster has at most {MOST_LOCAL_WORKERS} workers, got "
                f"{address}; for more, start a cluster of several machines"
            )
        return
    if not _ADDRESS.fullmatch(address):
        raise ValidationError(
            f"{where}: expected local:N or a scheduler's address such as tcp://host:8786, "
            f"got {clip(repr(address))}"
        )


@contextmanager
def spread(jobs: int = 1, dask: str | None = None) -> Iterator[Mapper]:
    """A ``map`` over ``jobs`` local processes, or over the Dask cluster ``dask``.

    One job and no cluster is the builtin ``map``: the runs are made here, in order.

    Raises:
        ValidationError: ``jobs`` below 1 or above :data:`MOST_LOCAL_WORKERS`, both
            ``jobs`` > 1 and a cluster, a malformed cluster address, or a scheduler that
            does not answer.
        MissingExtraError: a cluster is named and the extra ``dask`` is not installed.
    """
    if not is_whole(jobs) or jobs < 1:
        raise ValidationError(f"--jobs must be a whole number >= 1, got {jobs!r}")
    if jobs > MOST_LOCAL_WORKERS:
        raise ValidationError(
            f"--jobs: at most {MOST_LOCAL_WORKERS} processes on one machine, got {jobs}"
        )
    if dask is None:
        if jobs == 1:
            yield map
            return
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            yield pool.map
        return
    if jobs > 1:
        raise ValidationError("--jobs and --dask exclude each other: the cluster sets the workers")
    check_dask(dask)
    require(("dask",), "running on a Dask cluster")
    with _client(dask) as client:
        yield _cluster_map(client)


@contextmanager
def _client(address: str) -> Iterator[Any]:
    import distributed  # noqa: F401  # sets its loggers' levels on import; they are set below

    quiet = logging.getLogger("distributed")
    level = quiet.level
    quiet.setLevel(logging.ERROR)  # its start and stop chatter is not the sweep's output
    try:
        with _connected(address) as client:
            yield client
    finally:
        quiet.setLevel(level)


@contextmanager
def _connected(address: str) -> Iterator[Any]:
    import dask
    from distributed import Client, LocalCluster

    local = _LOCAL.fullmatch(address)
    if local is not None:
        config = {"distributed.scheduler.allowed-failures": LOST_WORKERS}
        with (
            dask.config.set(config),
            LocalCluster(
                n_workers=int(local.group(1)),
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                scheduler_kwargs=QUIET_SCHEDULER,
                silence_logs=logging.ERROR,
            ) as cluster,
            Client(cluster) as client,
        ):
            yield client
        return
    try:
        client = Client(address, timeout=CONNECT_SECONDS)
    except OSError as exc:
        raise ValidationError(
            f"--dask {address}: no Dask scheduler answered within {CONNECT_SECONDS} s ({exc})"
        ) from None
    with client:
        yield client


def _cluster_map(client: Any) -> Mapper:
    def cluster_map(fn: Callable[[Any], Any], items: Iterable[Any]) -> Iterator[Any]:
        futures = client.map(fn, list(items), pure=False)
        waiting = list(futures)
        try:
            while waiting:
                yield waiting[0].result()
                waiting.pop(0)
        finally:
            if waiting:  # the caller stopped early, or a run raised: drop what is left
                client.cancel(waiting)

    return cluster_map
