"""A brain–computer interface user at the menu screen: moves are sure, selections are not.

The user drives a :class:`~triune.assistive.screen.MenuScreen` to a chain of options (``["DO",
"WATER"]``): moves the selection box to each and selects it. Each selection, and each cancel,
is what the user meant with probability ``accuracy``; otherwise another option of the same
menu, drawn uniformly, is selected (for a cancel: any option of the menu). After such a wrong
selection the user cancels (a cancel that may go wrong in its turn, which then needs one more)
and tries again from wherever the screen then is. A wrong selection changes nothing in the
simulated world: it costs its interaction and the cancels. On a screen in automatic sweep
mode the user does not move the box but waits for it, a sweep period at a time.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from triune.assistive.screen import MenuScreen, Selection
from triune.errors import ValidationError

MAIN_MENU_OPTIONS = 9
"""Options of the main menu: the choices a selection there is among."""

SUBMENUS = {"DO": "do", "GO_TO": "go_to"}
"""The main menu's options that open a menu, and the menu each opens."""


@dataclass
class BciUser:
    """Drives a screen with the selections of a brain–computer interface.

    Attributes:
        accuracy: The probability that a selection or a cancel is the one meant.
        rng: Draws whether each goes right, and what is selected when it does not.
        errors: Wrong selections so far.
    """

    accuracy: float
    rng: np.random.Generator = field(repr=False)
    errors: int = 0

    def choose(self, screen: MenuScreen, keys: Sequence[str]) -> Selection | None:
        """Select ``keys`` in turn, from the main menu down; return the last selection.

        Raises:
            ValidationError: a key the menu on the screen does not hold.
        """
        if not keys:
            raise ValidationError("BCI user: nothing to choose")
        while True:
            depth = _depth(screen, keys)
            if depth is None:  # a menu it did not mean to open
                self._undo(screen)
                continue
            options = [o.key for o in screen.menu.options]
            if keys[depth] not in options:
                raise ValidationError(
                    f"BCI user: the {screen.menu.name} menu has no option {keys[depth]!r}"
                )
            index = options.index(keys[depth])
            while screen.box != index:
                if screen.sweep and not screen.locked:
                    screen.sweep_tick()  # the user waits for the box
                else:
                    screen.move()
            others = [i for i in range(len(options)) if i != index]
            if self._right() or not others:
                result = screen.select()
                if depth == len(keys) - 1:
                    return result
                continue
            screen.misselect(others[int(self.rng.integers(len(others)))])
            self.errors += 1
            self._undo(screen)

    def _undo(self, screen: MenuScreen) -> None:
        """Cancel until the wrong selections are undone (each cancel may go wrong too)."""
        pending = 1
        while pending:
            if self._right():
                screen.cancel()
                pending -= 1
                continue
            options = len(screen.menu.options)
            if options:
                screen.misselect(int(self.rng.integers(options)))
            else:
                screen.select()  # in an empty menu a selection selects nothing
            self.errors += 1
            pending += 1

    def _right(self) -> bool:
        return self.accuracy >= 1.0 or float(self.rng.random()) < self.accuracy


def _depth(screen: MenuScreen, keys: Sequence[str]) -> int | None:
    """How far down ``keys`` the screen is: 0 at the main menu, 1 in the menu keys[0] opens."""
    if screen.menu.name == "main":
        return 0
    if len(keys) > 1 and screen.menu.name == SUBMENUS.get(keys[0]):
        return 1
    return None


def wolpaw_bits(accuracy: float, options: int = MAIN_MENU_OPTIONS) -> float:
    """Wolpaw's information per selection, in bits, for ``options`` choices at ``accuracy``.

    B = log2 N + P log2 P + (1 − P) log2((1 − P) / (N − 1)) (Wolpaw et al., 2002), with the
    errors spread evenly over the other options, as the simulated interface spreads them.
    At or below chance (P ≤ 1/N) a selection carries nothing: 0.

    Examples:
        >>> round(wolpaw_bits(0.9), 4), round(wolpaw_bits(1.0), 4)
        (2.4009, 3.1699)
    """
    if options < 2:
        raise ValidationError(f"Wolpaw's bits: options must be at least 2, got {options}")
    if not 0.0 <= accuracy <= 1.0:
        raise ValidationError(f"Wolpaw's bits: accuracy must be in [0, 1], got {accuracy}")
    if accuracy <= 1.0 / options:
        return 0.0
    bits = math.log2(options) + accuracy * math.log2(accuracy)
    if accuracy < 1.0:
        bits += (1.0 - accuracy) * math.log2((1.0 - accuracy) / (options - 1))
    return bits
