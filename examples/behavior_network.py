"""The soft-preconditions behavior network: build, step, explain, and run it in a mind.

Run it: ``python examples/behavior_network.py``.
"""

from triune import Mind
from triune.bn import Behavior, BehaviorNetwork, Goals, NetworkBinding, Parameters, Recorder

behaviors = [
    Behavior("EXPLORE", ["not_hungry"], [], add=["exploring", "hungry"], delete=["not_hungry"]),
    Behavior("FORAGE", ["hungry"], [], add=["foundFood"], delete=["exploring"]),
    # hungry is only a soft precondition: EAT can run on food found before hunger
    Behavior("EAT", ["foundFood"], ["hungry"], add=["not_hungry"], delete=["hungry"]),
]
goals = Goals(permanent=["exploring", "not_hungry"])
net = BehaviorNetwork(
    behaviors, Parameters(theta=0.3), state=["not_hungry", "foundFood"], goals=goals
)

recorder = Recorder(net)
recorder.run(3)
for step, name, activation in recorder.selections():
    print(f"step {step}: {name} selected at activation {activation:.4f}")
print()
print(recorder.explain(1, "EAT").text())

# The same network as codelets in a mind: one codelet per behavior, and a selector.
mind = Mind(seed=0)
twin = BehaviorNetwork(
    behaviors,
    Parameters(theta=0.3),
    state=["not_hungry", "foundFood"],
    goals=Goals(permanent=["exploring", "not_hungry"]),
)
binding = NetworkBinding(mind, twin)
mind.run(3)
print()
print("in a mind, the selections were:", [name for name, _ in binding.history])
