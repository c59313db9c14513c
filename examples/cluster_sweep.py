"""A GLAS learning sweep on a Dask cluster, the same to the last bit as made here.

Learns Table 5.3's trees for N = 6 and 7 from three seeds: first serially, then with the
searches spread over a Dask cluster through the ``map`` that ``triune.glas.sweep`` takes.
Without an address the example starts a cluster of two local workers for itself; with one
(``tcp://host:8786``, a scheduler started by ``dask scheduler``) it uses that cluster.

Needs the ``dask`` extra:

    python examples/cluster_sweep.py [tcp://host:8786]
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Iterator
from importlib import resources
from typing import Any

from distributed import Client, LocalCluster

from triune.glas import parse_events, sweep

EVENTS = parse_events(
    resources.files("triune.data").joinpath("table-5.3-events.csv").read_text("utf-8"),
    "table-5.3-events.csv",
)


def on(client: Client) -> Callable[[Callable[[Any], Any], Iterable[Any]], Iterator[Any]]:
    """A ``map`` that runs each item on the cluster and yields the results in order."""

    def cluster_map(fn: Callable[[Any], Any], items: Iterable[Any]) -> Iterator[Any]:
        for future in client.map(fn, list(items), pure=False):
            yield future.result()

    return cluster_map


def learn(mapper: Callable[..., Iterator[Any]] = map) -> list[tuple[int, int, float]]:
    """The best N and fitness for each seed."""
    results = sweep(EVENTS, range(6, 8), seeds=range(3), n_stimuli=7, n_actions=3, map=mapper)
    return [(r.seed, r.best.nodes, r.best.fitness) for r in results]


def main(address: str | None) -> None:
    here = learn()
    if address is None:
        with (
            LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster,
            Client(cluster) as client,
        ):
            there = learn(on(client))
    else:
        with Client(address) as client:
            there = learn(on(client))
    for seed, nodes, fitness in there:
        print(f"seed {seed}: best N = {nodes}, fitness {fitness:.4f}")
    print("the same as made here:", there == here)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
