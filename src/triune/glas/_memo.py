"""What one search has evaluated, by genome: a tree met again is looked up, not walked again.

An annealing chain proposes one gene change at a time, mostly around the few trees it sits
on, so most of the trees a search proposes it has evaluated before (about two in three in the
first learning iteration of on-line GLAS). A tree's fitness and best actions depend only on
its genes and the search's events, which do not change during a search, so a tree found here
gets the very numbers walking it again would give.

A genome is numbered exactly in a mixed radix (the parent of node k among k choices, each
stimulus among the codes, each action among the codes unless they are assigned) and looked up
in a table of the compiled code; on the numpy path, or when the genomes have more numbers than
an int64 holds, every tree is walked.
"""

from __future__ import annotations

from typing import Any, TypeVar, cast

import numpy as np
from numpy.typing import NDArray

from triune.glas._fast import remembering
from triune.glas._optimizers import Problem
from triune.glas._walk import Floats, Ints

_LARGEST = 2**62
_Array = TypeVar("_Array", bound=NDArray[Any])


class EvaluationMemo:
    """The fitness and actions of every tree of ``n`` nodes a search of ``problem`` evaluated.

    Attributes:
        walked: How many trees were walked; the others were looked up.
    """

    def __init__(self, problem: Problem, n: int) -> None:
        self.problem = problem
        self.n = n
        self.walked = 0
        radices = list(range(1, n)) + [problem.n_stimuli] * (n - 1)
        if not problem.exact_actions:
            radices += [problem.n_actions] * (n - 1)
        weights, size = [], 1
        for radix in radices:
            weights.append(size)
            size *= radix
        fits = size <= _LARGEST
        self._compiled = remembering() if fits else None
        self._weights = np.asarray(weights if fits else [], dtype=np.int64)
        self._count = 0
        self._table_keys = np.full(1024, -1, dtype=np.int64)
        self._table_rows = np.empty(1024, dtype=np.intp)
        self._keys = np.empty(512, dtype=np.int64)
        self._fitness = np.empty(512, dtype=np.float64)
        self._actions = np.empty((512, n), dtype=np.intp)

    def evaluate(self, parents: Ints, stimuli: Ints, actions: Ints) -> tuple[Floats, Ints]:
        """Fitness and actions of each tree, as :meth:`Problem.evaluate` gives them."""
        if self._compiled is None:
            result = self.problem.evaluate(parents, stimuli, actions)
            self.walked += parents.shape[0]
            return result.fitness, result.actions
        self._make_room(parents.shape[0])
        genome_keys, remember = self._compiled
        keys = genome_keys(parents, stimuli, actions, self._weights)
        rows, first = remember(keys, self._table_keys, self._table_rows, self._count)
        if first.size:
            result = self.problem.evaluate(parents[first], stimuli[first], actions[first])
            start, stop = self._count, self._count + first.size
            self._keys[start:stop] = keys[first]
            self._fitness[start:stop] = result.fitness
            self._actions[start:stop] = result.actions
            self._count = stop
            self.walked += first.size
        return self._fitness[rows], self._actions[rows]

    def _make_room(self, more: int) -> None:
        """Room for ``more`` new trees: the table at most half full, the rows long enough."""
        needed = self._count + more
        if needed > self._fitness.size:
            size = max(needed, 2 * self._fitness.size)
            self._keys = _longer(self._keys, size, self._count)
            self._fitness = _longer(self._fitness, size, self._count)
            self._actions = _longer(self._actions, size, self._count)
        if 2 * needed > self._table_keys.size:
            size = self._table_keys.size
            while 2 * needed > size:
                size *= 2
            self._table_keys = np.full(size, -1, dtype=np.int64)
            self._table_rows = np.empty(size, dtype=np.intp)
            assert self._compiled is not None
            self._compiled[1](self._keys[: self._count], self._table_keys, self._table_rows, 0)


def _longer(array: _Array, size: int, held: int) -> _Array:
    out = np.empty((size, *array.shape[1:]), dtype=array.dtype)
    out[:held] = array[:held]
    return cast("_Array", out)
