"""Stopping rules: no error in two consecutive epochs (PBWM), or a streak of correct answers."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Criterion:
    """Counts greedy errors per epoch and says when two consecutive epochs had none.

    An *error* is a stimulus the learner's greedy choice (the action it would
    take without exploring) answers wrongly, judged as the stimulus is presented.

    Attributes:
        loops_per_epoch: Outer loops per epoch (25 in the literature).
        errors: Errors per epoch index.
        stimuli: Stimuli per epoch index.
    """

    loops_per_epoch: int = 25
    errors: dict[int, int] = field(default_factory=dict)
    stimuli: dict[int, int] = field(default_factory=dict)
    reached_at: int | None = None
    """Outer loops presented when the criterion was met (the end of the second clean epoch)."""

    def record(self, outer_loop: int, correct: bool) -> None:
        """One stimulus of outer loop ``outer_loop`` (counted from 0), answered correctly or not."""
        epoch = outer_loop // self.loops_per_epoch
        self.errors[epoch] = self.errors.get(epoch, 0) + (not correct)
        self.stimuli[epoch] = self.stimuli.get(epoch, 0) + 1
        done = epoch - 1  # epochs before the current one are complete
        if (
            self.reached_at is None
            and done >= 1
            and self.errors.get(done, 1) == 0
            and self.errors.get(done - 1, 1) == 0
        ):
            self.reached_at = (done + 1) * self.loops_per_epoch

    @property
    def reached(self) -> bool:
        """Whether the criterion was met."""
        return self.reached_at is not None

    def curve(self) -> list[float]:
        """The share of errors in each complete epoch, in order."""
        last = max(self.errors, default=-1)
        return [self.errors[e] / self.stimuli[e] for e in range(last) if self.stimuli.get(e)]


@dataclass
class StreakCriterion(Criterion):
    """The strong criterion of the later literature: ``streak`` correct answers in a row.

    Each stimulus is judged as it is presented, as for :class:`Criterion`, whose per-epoch
    error counts (and :meth:`curve`) it keeps as well; it is met at the stimulus that
    completes the streak, and ``reached_at`` is then the outer loops presented, counting the
    one in progress.

    Attributes:
        streak: Consecutive correct answers needed (1,000 in the literature).
        run: Correct answers in a row so far.
    """

    streak: int = 1000
    run: int = 0

    def record(self, outer_loop: int, correct: bool) -> None:
        """One stimulus of outer loop ``outer_loop`` (counted from 0), answered correctly or not."""
        epoch = outer_loop // self.loops_per_epoch
        self.errors[epoch] = self.errors.get(epoch, 0) + (not correct)
        self.stimuli[epoch] = self.stimuli.get(epoch, 0) + 1
        self.run = self.run + 1 if correct else 0
        if self.reached_at is None and self.run >= self.streak:
            self.reached_at = outer_loop + 1
