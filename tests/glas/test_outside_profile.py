"""A walk profile the package does not ship, defined here, learned with, searched and acted on.

``HASTY`` walks every stimulus (even one no node holds), sends end nodes straight back to their
start node, and lets an intermediate node with no child for a stimulus move on as an end node
does, scored by the published formula: a combination of rules none of the shipped profiles has.
"""

from __future__ import annotations

from pathlib import Path

from triune.envs import OneTwoAXEnv
from triune.glas import (
    PROFILES,
    AgentConfig,
    EndNode,
    OnlineAgent,
    UnknownStimulus,
    Unmatched,
    Walker,
    WalkProfile,
    exhaustive,
    fitness,
    learn,
    load_events,
    walk,
)

EVENTS = load_events(Path(__file__).resolve().parents[2] / "src/triune/data/table-5.3-events.csv")
HASTY = WalkProfile(
    "hasty",
    unknown=UnknownStimulus.WALK,
    end=EndNode.TO_START,
    unmatched=Unmatched.MOVES_AS_END,
)


def test_the_profile_is_new() -> None:
    assert HASTY not in PROFILES
    assert HASTY.rules() == (False, True, False, True)


def test_learning_reaches_the_exhaustive_optimum_and_it_is_the_walk_s_fitness() -> None:
    optimum = exhaustive(EVENTS, 4, n_stimuli=7, n_actions=3, profile=HASTY)
    assert fitness(optimum.tree, EVENTS, HASTY).fitness == optimum.fitness
    shipped = {exhaustive(EVENTS, 4, n_stimuli=7, n_actions=3, profile=p).fitness for p in PROFILES}
    assert optimum.fitness not in shipped  # its rules, not a shipped profile's, were searched
    best = learn(EVENTS, 4, profile=HASTY, seed=0, n_stimuli=7, n_actions=3).best
    assert round(best.fitness, 9) == round(optimum.fitness, 9)
    assert fitness(best.tree, EVENTS, HASTY).fitness == best.fitness


def test_an_agent_learns_and_acts_with_it_and_its_checkpoint_keeps_the_rules(
    tmp_path: Path,
) -> None:
    def env() -> OneTwoAXEnv:
        return OneTwoAXEnv("thesis", episode_length=10**9)

    config = AgentConfig(seed=1, every=40, profile=HASTY)
    straight = OnlineAgent(env(), config)
    straight.run(events=160)
    tree = straight.tree
    assert tree is not None
    stimuli, correct, _ = straight.evaluation_stream()
    answers = walk(tree, stimuli, HASTY).actions
    hits = sum(a == c for a, c in zip(answers, correct, strict=True))
    assert straight.accuracy(tree) == hits / len(stimuli)
    walker = Walker(tree, straight.link.n_stimuli, straight.selector.profile)
    assert [walker.step(s) for s in stimuli] == answers
    first = OnlineAgent(env(), config)
    first.run(events=80)
    first.checkpoint(tmp_path / "agent.json")
    second = OnlineAgent.resume(tmp_path / "agent.json", env=env())
    assert second.config.profile == HASTY and second.config.profile.name == "hasty"
    second.run(events=160)
    assert [i.to_json() for i in second.iterations] == [i.to_json() for i in straight.iterations]
