"""The assistive suggestion agent (thesis chapter 4): a wheelchair user in a smart building.

Four subpackages: :mod:`~triune.assistive.world` (the building, the agenda, the network
assembled from them), :mod:`~triune.assistive.agent` (the suggestion agents),
:mod:`~triune.assistive.screen` (the menu screen and its server) and
:mod:`~triune.assistive.users` (simulated users, the cost study). Their names are also found
here for one release, with a deprecation warning naming the subpackage.
"""

from triune._moved import moved_name
from triune.assistive import agent, screen, users, world

__all__ = ["agent", "screen", "users", "world"]


def __getattr__(name: str) -> object:  # the names that moved to the subpackages, for a release
    return moved_name(__name__, name)
