"""The assistive suggestion agent (thesis chapter 4) as a mind, following a user around.

The user starts in ROOM3 wanting water and the radio, heads for HALL1, and it is lunchtime on
a weekday by the agenda (examples/assistive/agenda.ics). Each suggestion is printed, and also
written as a JSON line to the stream a user interface would follow.
"""

from __future__ import annotations

import datetime as dt
import sys
from pathlib import Path

from triune.assistive.agent import MindSuggestionAgent
from triune.assistive.world import load_agenda

HERE = Path(__file__).resolve().parent

agent = MindSuggestionAgent(
    agenda=load_agenda(HERE / "assistive" / "agenda.ics"), stream=sys.stdout
)
user = agent.controller
user.set_time(dt.datetime(2026, 12, 16, 12, 15))  # a Wednesday, during lunch
user.at("ROOM3")
print("path ahead:", " → ".join(user.plan_to("HALL1")))
user.add_objectives(["WATER", "RADIO"])
agent.run(40)  # nothing to do in ROOM3: no suggestion
for room in ("COR1", "HALL1"):
    user.at(room)
    print(f"user in {room}")
    agent.run(40)
user.mark_done("WATER")  # the user took the suggestion
user.plan_to("ROOM2")
user.at("ROOM2")
print("user in ROOM2")
agent.run(40)
print("suggestions made:", ", ".join(s["suggestion"] for s in agent.suggestions))
