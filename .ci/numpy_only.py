"""Check a numpy-only install: what needs no extra runs, what needs one says which.

Usage: python .ci/numpy_only.py PATH/TO/triune   (the command of an environment made with
``pip install .`` and nothing else). Exits 1 naming each command that misbehaved.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EVENTS = str(ROOT / "src" / "triune" / "data" / "table-5.3-events.csv")
NETWORK_YAML = str(ROOT / "examples" / "networks" / "explorer.yaml")
AGENDA = str(ROOT / "examples" / "assistive" / "agenda.ics")
ANA = str(ROOT / "examples" / "assistive" / "ana.json")
NETWORK_JSON = (
    '{"behaviors": [{"name": "EAT", "preconditions": ["food"], "add": ["fed"]}],'
    ' "state": ["food"], "goals": {"permanent": ["fed"]}}'
)
TREE_JSON = '{"parents": [0, 1, 1], "stimuli": [0, 5, 6], "actions": [0, 1, 2]}'


def main() -> int:
    triune = sys.argv[1]
    folder = Path(tempfile.mkdtemp())
    network = folder / "net.json"
    network.write_text(NETWORK_JSON)
    tree = folder / "tree.json"
    tree.write_text(TREE_JSON)
    works = [
        ["demo", "--steps", "3"],
        ["run", f"{ROOT / 'examples' / 'my_mind.py'}:build", "--steps", "3"],
        ["bn", "run", str(network), "--steps", "3"],
        ["bn", "explain", str(network), "--step", "1", "--behavior", "EAT"],
        ["bn", "render", str(network)],
        ["glas", "fitness", "--tree", str(tree), "--events", EVENTS],
        ["glas", "learn", EVENTS, "--nodes", "2-3", "--quiet"],
        ["glas", "run", str(tree), "--stimuli", "5,6"],
        ["glas", "render", str(tree)],
        ["glas", "exhaustive", EVENTS, "--nodes", "3", "--quiet"],
        ["assistive", "suggest", "--at", "HALL1", "--steps", "30"],
        ["assistive", "render"],
        ["assistive", "simulate", "--user", ANA, "--agent", "markov1", "--days", "7"],
        ["reproduce", "--list"],
        ["reproduce", "cognitive-cycle", "--quick", "--quiet", "-o", str(folder / "report")],
    ]
    needs = [
        (["bn", "run", NETWORK_YAML], "yaml"),
        (["bn", "plot", str(network), "-o", str(folder / "plot.png")], "plot"),
        (["glas", "online", "--events", "10"], "gym"),
        (["assistive", "suggest", "--at", "HALL1", "--agenda", AGENDA], "agenda"),
        (["assistive", "screen", "--at", "HALL1", "--port", "0"], "web"),
        (["inspect", "triune.demo:build", "--port", "0"], "web"),
        (["reproduce", "--quick", "--quiet", "-o", str(folder / "all")], "gym"),
    ]
    wrong = []
    python = str(Path(triune).with_name("python"))
    packaged = (
        "from importlib import resources; "
        "a = resources.files('triune.assistive').joinpath('screen'); "
        "d = resources.files('triune.data'); "
        "assert all(a.joinpath(n).is_file() for n in ('screen.html', 'screen.js', 'screen.css')); "
        "i = resources.files('triune.inspector').joinpath('page'); "
        "assert all(i.joinpath(n).is_file() for n in "
        "('inspector.html', 'inspector.js', 'inspector.css')); "
        "assert d.joinpath('table-5.3-events.csv').is_file(); "
        "assert d.joinpath('building-figure-4.4.json').is_file(); "
        "assert resources.files('triune').joinpath('py.typed').is_file()"
    )
    if subprocess.run([python, "-c", packaged], capture_output=True).returncode != 0:
        wrong.append("the wheel lacks a package file (the pages', the data, py.typed)")
    same_names = (
        "import triune.envs as e; from triune.errors import MissingExtraError\n"
        "assert {'OneTwoAXEnv', 'TaskEnv', 'register', 'ENV_ID'} <= set(e.__all__)\n"
        "assert all(hasattr(e, n) for n in e.__all__)\n"
        "try:\n    e.OneTwoAXEnv()\nexcept MissingExtraError as x:\n"
        "    assert \"'gym'\" in str(x), x\nelse:\n    raise AssertionError('made')"
    )
    if subprocess.run([python, "-c", same_names], capture_output=True).returncode != 0:
        wrong.append("triune.envs: a name is missing without Gymnasium, or works without it")
    for args in works:
        result = subprocess.run([triune, *args], capture_output=True, text=True, timeout=600)
        if result.returncode != 0:
            wrong.append(f"triune {' '.join(args)}: exit {result.returncode}: {result.stderr}")
    for args, extra in needs:
        result = subprocess.run([triune, *args], capture_output=True, text=True, timeout=600)
        line = result.stderr
        if not (
            result.returncode == 2
            and line.count("\n") == 1
            and f"'{extra}'" in line
            and "pip install 'triune[" in line
        ):
            wrong.append(f"triune {' '.join(args)}: exit {result.returncode}: {line!r}")
    for problem in wrong:
        print(problem, file=sys.stderr)
    print(f"numpy-only install: {len(works)} commands run, {len(needs)} name their extra; "
          f"{len(wrong)} wrong")  # fmt: skip
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
