"""Spreading runs: here, over local processes and over a real Dask cluster, the same results."""

from __future__ import annotations

import builtins
import json
import os
import signal
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from triune import _parallel
from triune._parallel import check_dask, spread
from triune.cli import main
from triune.errors import ValidationError
from triune.glas import PUBLISHED, Problem, load_events
from triune.glas._learn import Job, run_job

distributed = pytest.importorskip("distributed")

TABLE_5_3_EVENTS = Path(__file__).resolve().parents[1] / "src/triune/data/table-5.3-events.csv"


def _jobs(count: int) -> list[Job]:
    """Searches of Table 5.3's events, each taking a fraction of a second."""
    problem = Problem(load_events(TABLE_5_3_EVENTS), 7, 3, PUBLISHED, False)
    return [Job(problem, 6 + seed % 3, "default", seed) for seed in range(count)]


def _fitnesses(results: list[Any]) -> list[tuple[int, float, list[int]]]:
    return [(r.nodes, r.fitness, list(r.tree.parents) + list(r.tree.stimuli)) for r in results]


@pytest.fixture(scope="module")
def cluster() -> Iterator[Any]:
    """A scheduler and two worker processes on this machine, as ``dask worker`` would start."""
    import dask

    with (
        # A worker killed with results the scheduler has yet to gather: the gather's connection
        # is refused at once, but dask waits out its connect timeout (30 s) before it
        # reschedules; on this machine's loopback 5 s is ample.
        dask.config.set(
            {
                "distributed.scheduler.allowed-failures": 3,
                "distributed.comm.timeouts.connect": "5s",
            }
        ),
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            scheduler_kwargs=_parallel.QUIET_SCHEDULER,
        ) as local,
    ):
        yield local


def test_one_job_is_the_builtin_map_and_several_are_processes() -> None:
    with spread() as mapper:
        assert mapper is builtins.map
    jobs = _jobs(4)
    with spread(2) as mapper:
        spread_out = list(mapper(run_job, jobs))
    assert _fitnesses(spread_out) == _fitnesses([run_job(j) for j in jobs])


def test_a_cluster_by_address_gives_the_serial_results_in_order(cluster: Any) -> None:
    jobs = _jobs(6)
    with spread(dask=cluster.scheduler_address) as mapper:
        on_cluster = list(mapper(run_job, jobs))
    assert _fitnesses(on_cluster) == _fitnesses([run_job(j) for j in jobs])


def test_a_worker_lost_mid_sweep_is_retried_without_changing_results(cluster: Any) -> None:
    jobs = _jobs(8)
    serial = _fitnesses([run_job(j) for j in jobs])
    with distributed.Client(cluster) as client:
        pids = list(client.run(os.getpid).values())
    killed = threading.Event()

    def kill_one_worker() -> None:
        time.sleep(0.3)  # the sweep has begun: both workers hold runs
        os.kill(pids[0], signal.SIGKILL)
        killed.set()

    with spread(dask=cluster.scheduler_address) as mapper:
        threading.Thread(target=kill_one_worker).start()
        on_cluster = list(mapper(run_job, jobs))
    assert killed.is_set()
    assert _fitnesses(on_cluster) == serial
    with distributed.Client(cluster) as client:  # the nanny started a new worker
        client.wait_for_workers(2, timeout=30)
        assert pids[0] not in client.run(os.getpid).values()


def test_a_local_cluster_is_made_for_the_sweep_and_closed_after() -> None:
    jobs = _jobs(3)
    with spread(dask="local:2") as mapper:
        on_cluster = list(mapper(run_job, jobs))
    assert _fitnesses(on_cluster) == _fitnesses([run_job(j) for j in jobs])


@pytest.mark.parametrize(
    ("address", "message"),
    [
        ("local:0", "a local cluster needs a worker or more, got local:0"),
        ("local:65", "a local cluster has at most 64 workers, got local:65"),
        ("localhost", "expected local:N or a scheduler's address such as tcp://host:8786"),
        ("local:two", "expected local:N or a scheduler's address"),
        ("tcp://", "expected local:N or a scheduler's address"),
    ],
)
def test_malformed_addresses_are_refused_before_anything_starts(address: str, message: str) -> None:
    with pytest.raises(ValidationError, match=message):
        check_dask(address)
    with pytest.raises(ValidationError, match=message), spread(dask=address):
        pass


def test_more_processes_than_a_machine_holds_are_refused() -> None:
    with pytest.raises(ValidationError, match="--jobs: at most 64 processes"), spread(65):
        pass


def test_jobs_and_a_cluster_exclude_each_other() -> None:
    with (
        pytest.raises(ValidationError, match="--jobs and --dask exclude each other"),
        spread(2, "local:2"),
    ):
        pass


def test_a_scheduler_that_does_not_answer_is_named(monkeypatch: pytest.MonkeyPatch) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # closed once the block ends: nobody listens there
    monkeypatch.setattr(_parallel, "CONNECT_SECONDS", 1)
    address = f"tcp://127.0.0.1:{port}"
    with (
        pytest.raises(ValidationError, match=f"--dask {address}: no Dask scheduler answered"),
        spread(dask=address),
    ):
        pass


def test_glas_learn_sweeps_seeds_and_optimizers_the_same_on_a_cluster(
    cluster: Any, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    args = ["glas", "learn", str(TABLE_5_3_EVENTS), "--nodes", "4", "--seeds", "0-2"]
    args += ["--optimizer", "default,ga-thesis", "--json", "--quiet"]
    assert main(args) == 0
    serial = json.loads(capsys.readouterr().out)
    assert main([*args, "--dask", cluster.scheduler_address]) == 0
    assert json.loads(capsys.readouterr().out) == serial
    runs = serial["runs"]
    assert [(r["optimizer"], r["seed"]) for r in runs] == [
        (o, s) for o in ("default", "ga-thesis") for s in (0, 1, 2)
    ]
    alone = ["glas", "learn", str(TABLE_5_3_EVENTS), "--nodes", "4", "--seed", "1"]
    assert main([*alone, "--optimizer", "ga-thesis", "--json", "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out) == {k: runs[4][k] for k in ("results", "best")}
