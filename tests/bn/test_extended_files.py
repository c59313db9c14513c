"""Extended networks in files: what mode: extended allows, the errors without it, the commands."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from triune.bn import EXTENDED, Recorder, Simulation, check_network, load_network, save_network
from triune.cli import main
from triune.errors import FileFormatError

ROOT = Path(__file__).resolve().parents[2]
KITCHEN = ROOT / "examples" / "networks" / "kitchen.yaml"

EATER = """
mode: extended
parameters: {phi: 0.2, gamma: 0.5, delta: 0.1, pi: 10, theta: 1}
resources: {hands: 1}
behaviors:
  - {name: EAT, preconditions: [food], add: {fed: 0.9}, delete: [food], uses: {hands: 1}}
state: {food: 0.5, hungry: 0.8, fed: 0.2}
goals: {permanent: [fed], importance: {fed: 2}, relevance: {fed: hungry}}
timeline:
  - {step: 2, set: {food: 1.0}}
"""


def write(tmp_path: Path, text: str, name: str = "net.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_an_extended_file_loads_steps_and_round_trips(tmp_path: Path) -> None:
    scenario = load_network(write(tmp_path, EATER))
    net = scenario.network
    assert net.mode is EXTENDED and net.resources == {"hands": 1}
    assert net.truth == {"food": 0.5, "hungry": 0.8, "fed": 0.2}
    assert net.behavior("EAT").expectation("fed") == 0.9
    assert net.goals.importance == {"fed": 2.0} and net.goals.relevance == {"fed": "hungry"}
    first = scenario.step()
    # state φ·0.5 = 0.1; goals γ·(2·0.8)·0.9·(1 − 0.2) = 0.576; execution value 0.676·0.5 < 1
    assert first.activation_of("EAT") == pytest.approx(0.676) and first.ran == ()
    scenario.step()
    third = scenario.step()  # the timeline made food 1: executability 1
    assert third.ran == ("EAT",) and third.truth == {"food": 1.0, "hungry": 0.8, "fed": 0.2}
    for suffix in (".yaml", ".json"):
        out = tmp_path / f"again{suffix}"
        save_network(load_network(write(tmp_path, EATER)), out)
        assert load_network(out).to_json() == load_network(write(tmp_path, EATER)).to_json()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("mode: fuzzy\nbehaviors: []\n", "field 'mode': must be one of spbn, maes, extended"),
        (
            "resources: {hands: 1}\nbehaviors: []\n",
            "field 'resources': is for extended or dorer networks",
        ),
        (
            "behaviors: [{name: A, add: {p: 0.5}}]\n",
            "behaviors[0] (A): field 'add': expectations are for extended or dorer networks only "
            "(add 'mode: extended' to the file)",
        ),
        (
            "behaviors: []\nstate: {p: 0.5}\n",
            "state: truth values are for extended or dorer networks",
        ),
        (
            "mode: extended\nbehaviors: [{name: A, uses: {legs: 1}}]\n",
            "behaviors[0] (A): field 'uses': names the resource 'legs', which 'resources' does "
            "not declare (declared: none)",
        ),
        (
            "mode: extended\nresources: {hands: 2}\nbehaviors: [{name: A, uses: {hands: 3}}]\n",
            "field 'uses': needs 3 of 'hands'; the network has 2, so it could never run",
        ),
        (
            "mode: extended\nresources: {hands: 0}\nbehaviors: []\n",
            "field 'resources': the amount of 'hands' must be a whole number from 1",
        ),
        (
            "mode: extended\nbehaviors: [{name: A, add: {p: 1.5}}]\n",
            "field 'add': the expectation of 'p' must be in [0, 1], got the number 1.5",
        ),
        (
            "mode: extended\nbehaviors: []\nstate: {p: -1}\n",
            "state: the truth of 'p' must be in [0, 1], got the number -1",
        ),
        (
            "mode: extended\nbehaviors: []\ngoals: {permanent: [g], importance: {h: 2}}\n",
            "goals: field 'importance': unknown key 'h'; allowed: g",
        ),
        (
            "mode: extended\nbehaviors: []\ngoals: {permanent: [g], relevance: {g: 3}}\n",
            "goals: field 'relevance': 'g' must be a proposition name, got the number 3",
        ),
    ],
)
def test_each_bad_extended_file_names_the_file_and_the_field(
    tmp_path: Path, text: str, message: str
) -> None:
    path = write(tmp_path, text)
    with pytest.raises(FileFormatError) as caught:
        load_network(path)
    assert str(caught.value).startswith(f"{path}: ") and message in str(caught.value)
    assert any(message in e for e in check_network(path).errors)


def test_check_reads_every_part_with_the_files_mode(tmp_path: Path) -> None:
    assert check_network(KITCHEN).errors == () and check_network(KITCHEN).warnings == ()
    plain = write(tmp_path, KITCHEN.read_text().replace("mode: extended\n", ""))
    errors = check_network(plain).errors
    assert len(errors) == 6  # resources; BOIL's and CHOP's expectations and uses; SERVE's uses
    assert all("extended or dorer networks only" in e for e in errors)


def test_run_prints_every_behavior_that_ran_and_truth_values(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["bn", "run", str(KITCHEN), "--steps", "3", "--json", "--simulate"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    # SERVE gets γ = 0.2 from its goal, spreads it back; at step 2 BOIL and CHOP both run
    assert lines[2]["selected"] == ["BOIL", "CHOP"]
    assert lines[2]["selected_activation"] == pytest.approx([0.15, 0.12])
    assert lines[0]["state"] == {} and isinstance(lines[2]["state_after"], dict)
    assert main(["bn", "run", str(KITCHEN), "--steps", "3"]) == 0
    assert "BOIL (0.1500), CHOP (0.1200)" in capsys.readouterr().out


def test_explain_says_whose_resources_were_taken(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = KITCHEN.read_text().replace("uses: {stove: 1}", "uses: {hands: 1}")
    path = write(tmp_path, text)
    assert main(["bn", "explain", str(path), "--step", "2", "--behavior", "CHOP", "--json"]) == 0
    explanation = json.loads(capsys.readouterr().out)
    assert explanation["ran"] == ["BOIL"] and explanation["executability"] == 1.0
    assert explanation["reason"] == (
        "did not run: the resources it uses were taken (hands: needs 1, 0 of 1 left after BOIL)"
    )


def test_a_simulation_applies_every_behavior_that_ran_and_a_recorder_keeps_each() -> None:
    scenario = load_network(KITCHEN)
    recorder = Recorder(scenario.network, follow=True)
    steps = list(Simulation(scenario, seed=1).run(20))
    recorder.close()
    both = next(s for s in steps if len(s.result.ran) == 2)
    assert set(both.effects) <= {"BOIL", "CHOP"}
    served = next(s for s in steps if "SERVE" in s.effects)
    assert served.truth_after == {"served": 1.0}  # SERVE deleted boiled and chopped
    ran = [(s.result.step, name) for s in steps for name in s.result.ran]
    assert [(step, name) for step, name, _ in recorder.selections()] == ran


def test_a_file_with_truth_values_in_its_timeline_runs_alike_in_a_mind(tmp_path: Path) -> None:
    from triune.bn import scenario_mind

    text = EATER.replace("  - {step: 2, set: {food: 1.0}}", (
        "  - {step: 2, set: {food: 1.0}}\n"
        "  - {step: 4, set: [hungry], unset: [fed]}\n"
        "  - {step: 6, set: {food: 0.25, fed: 0.5}}"
    ))  # fmt: skip
    path = write(tmp_path, text)
    engine = [r.to_json() for r in load_network(path).run(10)]
    mind, binding = scenario_mind(load_network(path))
    for step in engine:
        mind.step()
        assert binding.activation.info == step["activation"]
        assert list(binding.selected.info) == step["selected"]
        assert binding.state.info == step["state"]
    assert any(step["selected"] for step in engine)


def test_check_warns_of_a_resource_no_behavior_uses(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        KITCHEN.read_text().replace("{stove: 1, hands: 1}", "{stove: 1, hands: 1, oven: 2}"),
    )
    (warning,) = check_network(path).warnings
    assert (warning.kind, warning.message) == (
        "unused_resource",
        "oven: a resource that no behavior uses",
    )
