"""What the inspector shows of an on-line GLAS agent in the mind: its trees and its learning."""

from __future__ import annotations

import threading
from bisect import bisect_right
from collections import deque
from typing import Any

from triune.core import Event, Mind
from triune.glas import ActionSelection, SolutionTree, TreeLearned, tree_text

TREES_KEPT = 1000
"""How many recent learned trees a view keeps, to show the tree in use at a step gone by."""


class GlasView:
    """Follows the trees a GLAS learner codelet learns, and shows the tree in use.

    Args:
        mind: A mind with on-line GLAS's codelets (an action selection among them).
    """

    def __init__(self, mind: Mind) -> None:
        self.mind = mind
        self.iterations: list[dict[str, Any]] = []
        """Each learning iteration heard: its number, the step it ended in (``None`` in real
        time), its events, F_i, N, ε and accuracy."""
        self._trees: deque[tuple[int, SolutionTree]] = deque(maxlen=TREES_KEPT)
        self._lock = threading.Lock()
        self._unsubscribe = mind.events.subscribe(self._learned, kinds=[TreeLearned])

    @staticmethod
    def applies(mind: Mind) -> bool:
        """Whether ``mind`` runs on-line GLAS (it has an action selection codelet)."""
        return any(isinstance(c, ActionSelection) for c in mind.codelets)

    def close(self) -> None:
        """Stop following the mind."""
        self._unsubscribe()

    def view_at(self, step: int) -> dict[str, Any]:
        """The iterations by the end of ``step``, and the tree then in use.

        The walk's node is not kept for a step gone by: ``node`` is ``None`` then.
        """
        with self._lock:
            iterations = [i for i in self.iterations if i["step"] is not None and i["step"] <= step]
            steps = [at for at, _ in self._trees]
            at = bisect_right(steps, step)
            tree = self._trees[at - 1][1] if at else None
        shown: dict[str, Any] = {"iterations": iterations, "node": None, "step": step}
        if tree is None:
            return {**shown, "tree": None, "text": None}
        text = tree_text(tree, f"the tree in use at step {step}")
        return {**shown, "tree": tree.to_json(), "text": text}

    def view(self) -> dict[str, Any]:
        """The iterations so far, and the tree in use as text with the node the walk is at."""
        selector = next(c for c in self.mind.codelets if isinstance(c, ActionSelection))
        tree = self.mind.memory("tree").info if "tree" in self.mind.raw_memory else None
        with self._lock:
            iterations = list(self.iterations)
        if not isinstance(tree, SolutionTree):
            return {"iterations": iterations, "tree": None, "node": None, "text": None}
        node = selector.walker.node
        return {
            "iterations": iterations,
            "tree": tree.to_json(),
            "node": node + 1,  # as the text numbers nodes, from 1
            "text": tree_text(tree, f"the tree in use; the walk is at node {node + 1}"),
        }

    def _learned(self, event: Event) -> None:
        assert isinstance(event, TreeLearned)
        i = event.iteration
        with self._lock:
            if event.step is not None:
                self._trees.append((event.step, i.tree))
            self.iterations.append(
                {
                    "iteration": i.iteration,
                    "step": event.step,
                    "events": i.events,
                    "normalized_fitness": i.normalized_fitness,
                    "nodes": i.nodes,
                    "exploration": i.exploration,
                    "accuracy": i.accuracy,
                }
            )
