"""A user drives the screen of Figure 4.3 with its three channels; the agent suggests.

The user is in ROOM3 and wants a coffee. Through "Go to" they send the wheelchair to HALL1, and
there they accept the agent's suggestion instead of looking for coffee in the "Do" menu. The
same screen runs in a browser with ``triune assistive screen --at ROOM3 --goal COFFEE``.
"""

from __future__ import annotations

from triune.assistive.agent import MindSuggestionAgent
from triune.assistive.screen import ScreenSession


def press(session: ScreenSession, channels: list[str]) -> None:
    for channel in channels:
        session.command(channel)
    marked = session.screen.marked
    print(
        f"  {' '.join(channels)} -> {session.screen.menu.title}, marked: {marked and marked.label}"
    )


agent = MindSuggestionAgent()
agent.controller.at("ROOM3")
agent.controller.add_objectives(["COFFEE"])
session = ScreenSession(agent, travel_steps=20)

print("in ROOM3: Go to (option 3), then HALL1 (the first room offered)")
press(session, ["move"] * 3 + ["select"])
press(session, ["select"])
while session.room != "HALL1" or session.suggestion() is None:
    session.tick()
print(f"step {session.step}: in {session.room}, the agent suggests {session.suggestion()}")
print("Accept Suggestion (option 5)")
press(session, ["move"] * 5 + ["select"])
for event in session.events:
    print(event)
print(f"done: {sorted(agent.controller.done)}; interactions: {session.screen.interactions}")
# Through "Do" (option 4) the coffee would have cost 4 moves and a selection, then its place in
# HALL1's Do menu in moves and a selection; accepting the suggestion cost 5 moves and one.
through_do = 4 + 1 + session.actions_here().index("COFFEE") + 1
print(f"accepting the suggestion: 6 interactions; through the Do menu: {through_do}")
