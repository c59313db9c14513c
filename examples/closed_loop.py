"""A behavior network that acts: a mind whose selections change a world of our own design.

A robot in a corridor of five cells must fetch a parcel at the far end and bring it home.
The network chooses; an action codelet hands each choice to the world and writes back what
is true, and the next cycle sees it. Run it: ``python examples/closed_loop.py``.
"""

from triune import Mind
from triune.bn import Behavior, BehaviorNetwork, Goals, NetworkBinding


class Corridor:
    """Cells 0 (home) to 4; the parcel waits at 4. A world: propositions() and act()."""

    def __init__(self) -> None:
        self.cell, self.holding, self.delivered = 0, False, 0

    def propositions(self) -> set[str]:
        true = {"at_home"} if self.cell == 0 else {"at_far_end"} if self.cell == 4 else set()
        true |= {"holding"} if self.holding else {"empty_handed"}
        return true | ({"delivered"} if self.delivered else set())

    def act(self, behavior: str) -> None:
        if behavior == "GO_OUT":
            self.cell = min(4, self.cell + 1)
        elif behavior == "GO_HOME":
            self.cell = max(0, self.cell - 1)
        elif behavior == "PICK" and self.cell == 4:
            self.holding = True
        elif behavior == "DROP" and self.cell == 0 and self.holding:
            self.holding, self.delivered = False, self.delivered + 1


network = BehaviorNetwork(
    [
        Behavior("GO_OUT", ["empty_handed"], add=["at_far_end"], delete=["at_home"]),
        Behavior("PICK", ["at_far_end", "empty_handed"], add=["holding"], delete=["empty_handed"]),
        Behavior("GO_HOME", ["holding"], add=["at_home"], delete=["at_far_end"]),
        Behavior(
            "DROP", ["at_home", "holding"], add=["delivered", "empty_handed"], delete=["holding"]
        ),
    ],
    goals=Goals(permanent=["delivered"]),
)
world = Corridor()
mind = Mind(seed=0)
binding = NetworkBinding(mind, network, world=world)
mind.run(150)
chosen = [name for name, _ in binding.history if name]
print(f"{len(chosen)} behaviors acted on; the first ones: {', '.join(chosen[:12])}")
print(f"parcels delivered: {world.delivered}; the robot is at cell {world.cell}")
