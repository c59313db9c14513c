"""The examples run and print what they promise."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run_example(name: str) -> str:
    result = subprocess.run(
        [sys.executable, str(EXAMPLES / name)], capture_output=True, text=True, check=True
    )
    return result.stdout


def test_quickstart() -> None:
    assert run_example("quickstart.py").splitlines() == [
        "1 19.5 True",
        "2 21.0 False",
        "3 22.5 False",
    ]


def test_global_workspace() -> None:
    out = run_example("global_workspace.py")
    assert "spotlight  coalition [eye, see] at activation 0.4" in out
    assert "spotlight  coalition [ear, hear] at activation 0.6" in out
    assert "speech     sound=60, alarm=False" in out


def test_the_resetting_walk_forgets_what_it_has_not_learned() -> None:
    pytest.importorskip("gymnasium")
    assert run_example("resetting_walk.py").splitlines() == [
        "stimuli   1 A Z B X",
        "published  L L I L R",
        "resetting  L L I L L",
        # seed 0, as the baselines' own tests find
        "published: 1,000 correct in a row after 250 outer loops, with a tree of 9 nodes",
        "resetting: 1,000 correct in a row after 189 outer loops, with a tree of 9 nodes",
    ]


def test_real_time() -> None:
    out = run_example("real_time.py")
    assert "ticks in 0.5 s" in out and out.rstrip().endswith("failures: none")


def test_my_mind_runs_under_triune_run() -> None:
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "triune.cli",
            "run",
            f"{EXAMPLES / 'my_mind.py'}:build",
            "--steps",
            "3",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "cycle 3" in result.stdout and result.stdout.rstrip().endswith("failures: none")


def test_the_readme_quick_start_runs_and_prints_what_it_says(
    capsys: pytest.CaptureFixture[str],
) -> None:
    readme = (EXAMPLES.parent / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Quick start", 1)[1]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    assert len([line for line in code.splitlines() if line.strip()]) <= 15
    exec(compile(code, "README.md", "exec"), {})
    assert capsys.readouterr().out == "False\n"


def test_behavior_network() -> None:
    out = run_example("behavior_network.py")
    assert "step 1: EAT selected at activation 0.3825" in out
    assert "in a mind, the selections were: [None, 'EAT', 'EAT']" in out


def test_assistive_agent() -> None:
    lines = run_example("assistive_agent.py").splitlines()
    assert lines[0] == "path ahead: COR1 → HALL1"
    # water as soon as the user reaches HALL1 (the path and the goal had fed it), lunch at ROOM2
    assert lines[3] == '{"step": 80, "suggestion": "SU_WATER", "behavior": "DO_WATER_AT_HALL1"}'
    assert lines[lines.index("user in ROOM2") + 1].startswith(
        '{"step": 120, "suggestion": "SU_LUNCH"'
    )
    assert lines[-1].startswith("suggestions made: SU_WATER")


def test_distributed_minds(redis_url: str) -> None:
    pytest.importorskip("redis")
    result = subprocess.run(
        [sys.executable, str(EXAMPLES / "distributed_minds.py"), redis_url],
        capture_output=True,
        text=True,
        check=True,
    )
    lines = result.stdout.splitlines()
    assert lines[3] == "  body: cycle 4, temperature 24.0"
    assert lines[4] == "mind: temperature 24.0 after 4 writes, too_cold False"
    assert lines[-1] == "mind: temperature 24.0 after 4 writes"  # the body obeyed: no heating


def test_assistive_screen() -> None:
    lines = run_example("assistive_screen.py").splitlines()
    assert "step 41: in HALL1, the agent suggests COFFEE" in lines
    assert "{'step': 41, 'event': 'do', 'action': 'COFFEE', 'suggested': True}" in lines
    # 4 moves and 2 selections for the trip, 5 moves and a selection to accept
    assert lines[-2] == "done: ['COFFEE']; interactions: 11"
    assert lines[-1] == "accepting the suggestion: 6 interactions; through the Do menu: 7"


def test_closed_loop() -> None:
    out = run_example("closed_loop.py")
    delivered = int(out.split("parcels delivered: ")[1].split(";")[0])
    assert delivered >= 1 and "GO_OUT, GO_OUT, GO_OUT, GO_OUT, PICK, GO_HOME" in out


@pytest.mark.over_budget(
    reason="a Python process that starts a Dask cluster of two more: start-up, not work, "
    "is most of its 4 to 8 s"
)
def test_a_sweep_on_a_cluster_is_the_sweep_made_here() -> None:
    pytest.importorskip("distributed")
    lines = run_example("cluster_sweep.py").splitlines()
    # the default learner finds Figure 5.9b's optimum, N = 7 and 43.25, from every seed
    assert lines == [f"seed {s}: best N = 7, fitness 43.2500" for s in range(3)] + [
        "the same as made here: True"
    ]
