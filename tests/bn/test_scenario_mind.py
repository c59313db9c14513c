"""A network file run in a mind is the engine's run, step for step, timeline included."""

from __future__ import annotations

from pathlib import Path

from triune.bn import (
    Behavior,
    BehaviorNetwork,
    Goals,
    Scenario,
    TimelineEvent,
    load_network,
    scenario_mind,
)

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "networks" / "explorer.yaml"


def compare(make: object, steps: int) -> None:
    assert callable(make)
    engine = [r.to_json() for r in make().run(steps)]
    mind, binding = scenario_mind(make())
    for t in range(steps):
        mind.step()
        selected, _ = binding.history[-1]
        assert dict(binding.activation.info) == engine[t]["activation"], t
        assert binding.theta.info == engine[t]["theta"] and selected == engine[t]["selected"], t


def test_the_example_file_runs_alike_on_the_engine_and_in_a_mind() -> None:
    compare(lambda: load_network(EXAMPLE), 60)  # its timeline sets and unsets propositions


def test_goals_added_and_removed_by_the_timeline_run_alike() -> None:
    def make() -> Scenario:
        network = BehaviorNetwork(
            [
                Behavior("a", preconditions=["p"], add=["g"]),
                Behavior("b", preconditions=["g"], add=["h"], delete=["p"]),
            ],
            state=["p"],
            goals=Goals(),
        )
        timeline = [
            TimelineEvent(3, goals={"permanent": ("h",)}),
            TimelineEvent(9, set=("p",), remove_goals=("h",)),
            TimelineEvent(12, goals={"once_only": ("g",)}),
        ]
        return Scenario(network, timeline)

    compare(make, 25)
    mind, _ = scenario_mind(make())
    mind.run(4)
    assert mind.codelet("timeline").steps == 4  # type: ignore[attr-defined]
    assert mind.codelet("timeline").group == "body_interface"


def test_a_binding_given_a_file_runs_its_timeline_first_in_each_cycle() -> None:
    from triune import Mind
    from triune.bn import NetworkBinding, TimelineInput

    mind = Mind(seed=0)
    binding = NetworkBinding(mind, load_network(EXAMPLE), prefix="ex")
    assert isinstance(binding.timeline, TimelineInput)
    assert mind.codelets[0] is binding.timeline and binding.timeline.prefix == "ex"
    engine = [r.to_json() for r in load_network(EXAMPLE).run(40)]
    for t in range(40):
        mind.step()
        assert dict(binding.activation.info) == engine[t]["activation"], t
    given_a_network = NetworkBinding(Mind(seed=0), load_network(EXAMPLE).network)
    assert given_a_network.timeline is None  # a network alone has no timeline to run


NETWORKS = EXAMPLE.parent


def test_a_simulated_mind_is_the_engines_simulation_step_for_step() -> None:
    from triune.bn import Simulation

    for name, seed in (("kitchen.yaml", 3), ("kitchen.yaml", 11), ("dock.yaml", 0)):
        simulation = Simulation(load_network(NETWORKS / name), seed)
        engine = [simulation.step() for _ in range(40)]
        mind, binding = scenario_mind(load_network(NETWORKS / name), seed, simulate=True)
        for t, step in enumerate(engine):
            mind.step()
            assert dict(binding.activation.info) == step.result.to_json()["activation"], (name, t)
            assert binding.mode.truth_of(binding.state.info) == binding.mode.truth_of(
                step.state_after if step.truth_after is None else dict(step.truth_after)
            ), (name, t)
    changed = [s for s in engine if s.effects]
    assert changed  # the world did answer: the loop was closed
    plain, _ = scenario_mind(load_network(NETWORKS / "kitchen.yaml"), 3)
    assert "bn:world" not in [c.name for c in plain.codelets]
