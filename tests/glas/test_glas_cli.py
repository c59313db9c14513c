"""triune glas fitness, learn, run, render and exhaustive."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from triune.cli import main
from triune.glas import RESETTING
from triune.trace import TraceReader

TABLE_5_3 = str(
    Path(__file__).resolve().parents[2] / "src" / "triune" / "data" / "table-5.3-events.csv"
)
TREE = {
    "parents": [0, 1, 1, 2, 3, 4, 5],
    "stimuli": [0, 1, 2, 3, 4, 5, 6],
    "actions": [0, 1, 1, 1, 1, 2, 2],
}


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def tree(tmp_path: Path) -> str:
    path = tmp_path / "tree.json"
    path.write_text(
        json.dumps({**TREE, "stimulus_names": list("U12ABXY"), "action_names": ["I", "L", "R"]})
    )
    return str(path)


def test_fitness_json_contract(capsys: pytest.CaptureFixture[str], tree: str) -> None:
    code, out, _ = run(capsys, "glas", "fitness", "--tree", tree, "--events", TABLE_5_3, "--json")
    data = json.loads(out)
    assert code == 0 and set(data) == {"fitness", "reward", "actions", "nodes"}
    assert (data["fitness"], data["reward"]) == (43.25, 51.0)
    assert data["actions"][:4] == [1, 1, 1, 2] and data["nodes"][:4] == [2, 2, 4, 6]
    code, out, _ = run(
        capsys,
        "glas",
        "fitness",
        "--tree",
        tree,
        "--events",
        TABLE_5_3,
        "--profile",
        "thesis",
        "--json",
    )
    assert json.loads(out)["fitness"] == 44.75
    code, out, _ = run(capsys, "glas", "fitness", "--tree", tree, "--events", TABLE_5_3)
    assert out.startswith("fitness 43.2500 (published profile)")


def test_learn_json_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    best = tmp_path / "best.json"
    code, out, err = run(
        capsys,
        "glas",
        "learn",
        TABLE_5_3,
        "--nodes",
        "6-7",
        "--seed",
        "1",
        "--json",
        "-o",
        str(best),
    )
    data = json.loads(out)
    assert code == 0 and [r["nodes"] for r in data["results"]] == [6, 7]
    assert [round(r["fitness"], 4) for r in data["results"]] == [40.2857, 43.25]
    assert data["best"]["nodes"] == 7 and data["best"]["tree"]["stimulus_names"][1] == "1"
    assert json.loads(best.read_text())["parents"] == data["best"]["tree"]["parents"]
    assert "learning N=6-7" in err


def test_learn_table_and_options(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(
        capsys, "glas", "learn", TABLE_5_3, "--nodes", "3", "--optimizer", "ga-thesis", "--quiet"
    )
    assert code == 0 and "best: N = 3" in out and "ga-thesis" in out
    code, _, err = run(capsys, "glas", "learn", TABLE_5_3, "--nodes", "x")
    assert code == 2 and "node counts look like" in err


def test_run_and_render(capsys: pytest.CaptureFixture[str], tree: str, tmp_path: Path) -> None:
    code, out, _ = run(capsys, "glas", "run", tree, "--stimuli", "1,B,A,X,2,Y,B,Y")
    assert code == 0 and [line.split()[-1] for line in out.splitlines()] == list("LLLRLLLR")
    code, out, _ = run(capsys, "glas", "run", tree, "--stimuli", "1,4,3,5", "--json")
    assert json.loads(out)["actions"] == [1, 1, 1, 2]
    code, _, err = run(capsys, "glas", "run", tree, "--stimuli", "1,Q")
    assert code == 2 and "unknown stimulus 'Q'" in err
    code, out, _ = run(capsys, "glas", "render", tree, "--title", "1-2-AX")
    assert out.startswith("1-2-AX\nnode  tree") and "end           X         R" in out
    code, out, _ = run(capsys, "glas", "render", tree, "-o", str(tmp_path / "t.dot"))
    assert (tmp_path / "t.dot").read_text().startswith("digraph solution_tree")


def test_exhaustive(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "glas", "exhaustive", TABLE_5_3, "--nodes", "4", "--json", "--quiet")
    data = json.loads(out)
    assert code == 0 and data["fitness"] == pytest.approx(27.4) and data["searched"] == 6 * 7**3


def test_bad_inputs(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    bad = tmp_path / "bad.csv"
    bad.write_text("stimulus,action,reward\n1,1,1\n9,1,1\n")
    code, _, err = run(capsys, "glas", "learn", str(bad), "--nodes", "3")
    assert code == 2 and "stimulus code 9, beyond the 1-2-AX alphabet" in err
    code, out, _ = run(
        capsys,
        "glas",
        "learn",
        str(bad),
        "--nodes",
        "2",
        "--alphabet",
        "codes",
        "--json",
        "--quiet",
    )
    assert code == 0 and json.loads(out)["best"]["nodes"] == 2
    assert run(capsys, "glas")[0] == 2


def test_online_json_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    checkpoint = tmp_path / "agent.json"
    code, out, _ = run(
        capsys,
        "glas",
        "online",
        "--events",
        "200",
        "--every",
        "100",
        "--json",
        "--checkpoint",
        str(checkpoint),
    )
    lines = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and [line["iteration"] for line in lines] == [1, 2]
    assert set(lines[0]) == {
        "iteration",
        "events",
        "normalized_fitness",
        "nodes",
        "exploration",
        "accuracy",
        "target_accuracy",
        "tree",
    }
    assert lines[1]["events"] == 200 and lines[0]["exploration"] == 1.0
    trace = tmp_path / "run.sqlite"
    code, out, _ = run(
        capsys,
        "glas",
        "online",
        "--resume",
        str(checkpoint),
        "--events",
        "300",
        "--json",
        "--record",
        str(trace),
    )
    assert code == 0 and [json.loads(line)["iteration"] for line in out.splitlines()] == [3]
    with TraceReader(trace) as reader:
        (learned,) = reader.events(kind="tree_learned")
        assert learned.data["iteration"]["events"] == 300
        assert learned.data["iteration"]["tree"] == json.loads(out)["tree"]
        steps = reader.events(kind="environment_stepped")
        assert len(steps) == 100 and {"stimulus", "action", "greedy", "reward"} <= set(
            steps[0].data
        )
    code, out, _ = run(capsys, "glas", "online", "--events", "100", "--generator", "standard")
    assert code == 0 and "the tree in use after 100 events" in out


def test_online_learns_with_the_walk_it_is_given(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    checkpoint = tmp_path / "agent.json"
    common = ["glas", "online", "--generator", "standard", "--events", "100", "--json"]
    code, out, _ = run(capsys, *common, "--profile", "resetting", "--checkpoint", str(checkpoint))
    saved = json.loads(checkpoint.read_text())["config"]["profile"]
    assert code == 0 and saved == RESETTING.to_json()
    code_default, default, _ = run(capsys, *common)
    assert code_default == 0
    # the first tree learned from the same 100 random events differs with the walk
    assert json.loads(out)["tree"] != json.loads(default)["tree"]
    with pytest.raises(SystemExit) as stopped:  # argparse's own refusal, status 2
        main([*common, "--profile", "greedy"])
    assert stopped.value.code == 2 and "invalid choice: 'greedy'" in capsys.readouterr().err


def test_learn_sweeps_seeds_and_optimizers_a_line_a_run(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, out, _ = run(
        capsys, "glas", "learn", TABLE_5_3, "--nodes", "6-7", "--seeds", "0,2", "--quiet"
    )
    lines = out.splitlines()
    assert code == 0 and lines[0].split() == [
        "optimizer",
        "seed",
        "best",
        "N",
        "fitness",
        "seconds",
    ]
    # the default learner finds Figure 5.9b's optimum, N = 7 and 43.25, from both seeds
    assert [line.split()[:4] for line in lines[1:]] == [
        ["default", "0", "7", "43.2500"],
        ["default", "2", "7", "43.2500"],
    ]
    jobs = ["glas", "learn", TABLE_5_3, "--nodes", "6", "--seeds", "0-3", "--json", "--quiet"]
    code, serial, _ = run(capsys, *jobs)
    code_spread, spread_out, _ = run(capsys, *jobs, "--jobs", "2")
    assert code == code_spread == 0 and json.loads(serial) == json.loads(spread_out)
    output = str(tmp_path / "best.json")
    for args, message in [
        (["--seeds", "0-1", "-o", output], "-o writes one tree"),
        (["--optimizer", "default,nope"], "--optimizer: unknown 'nope'; choose from default"),
        (["--seeds", "5-3"], "the range 5-3 is reversed; write 3-5"),
        (["--seeds", "a"], "seeds look like 3, 0-19 or 0,5,7"),
        (["--seeds", "0-20000"], "holds more than 10,000 seeds"),
    ]:
        code, out, err = run(capsys, "glas", "learn", TABLE_5_3, "--nodes", "3", *args)
        assert code == 2 and message in err and out == "", args
    assert not Path(output).exists()
    with pytest.raises(SystemExit) as stopped:  # argparse's own refusal, status 2
        main(["glas", "learn", TABLE_5_3, "--jobs", "0"])
    assert stopped.value.code == 2 and "expected a number >= 1, got 0" in capsys.readouterr().err


def test_online_sweeps_seeds_each_as_its_own_run(capsys: pytest.CaptureFixture[str]) -> None:
    sweep = ["glas", "online", "--events", "200", "--seeds", "3-4", "--json"]
    code, out, _ = run(capsys, *sweep)
    runs = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and [(r["seed"], r["events"]) for r in runs] == [(3, 200), (4, 200)]
    for seed, swept in zip((3, 4), runs, strict=True):
        code, alone, _ = run(
            capsys, "glas", "online", "--events", "200", "--seed", str(seed), "--json"
        )
        assert code == 0 and swept["iterations"] == [
            json.loads(line) for line in alone.splitlines()
        ]
    code, spread_out, _ = run(capsys, *sweep, "--jobs", "2")
    assert code == 0 and [json.loads(line) for line in spread_out.splitlines()] == runs
    code, table, _ = run(capsys, "glas", "online", "--events", "200", "--seeds", "3")
    assert code == 0 and table.splitlines()[1].split()[:3] == ["3", "200", "2"]
    for args, message in [
        (["--seeds", "0-1", "--record", "x.sqlite"], "--record is for one agent"),
        (["--seeds", "0-1", "--checkpoint", "x.json"], "--checkpoint is for one agent"),
        (["--jobs", "2"], "--jobs and --dask spread a sweep: give --seeds too"),
        (["--seeds", "0", "--env", "nope/Nope-v0"], "--env nope/Nope-v0:"),
    ]:
        code, out, err = run(capsys, "glas", "online", "--events", "100", *args)
        assert code == 2 and message in err and out.strip() == "", args
