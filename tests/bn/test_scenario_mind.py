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
