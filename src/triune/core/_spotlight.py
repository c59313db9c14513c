"""One decision of a global workspace: which coalition won and what it broadcast."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Spotlight:
    """One decision of the global workspace.

    Attributes:
        step: The cycle it was made in (stepped mode), else ``None``.
        time: Seconds since the epoch (real-time mode), else ``None``.
        coalition: Names of the winning coalition's codelets (empty if no coalition competed).
        activation: The winning coalition's activation (its most activated codelet).
        contents: Names of the memories broadcast: the winner's outputs.
    """

    step: int | None
    time: float | None
    coalition: tuple[str, ...]
    activation: float
    contents: tuple[str, ...]
