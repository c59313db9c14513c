"""Run triune's ``mode: dorer`` and Dorer's own kdo.ebn side by side on random networks.

Usage::

    python scripts/kdo_compare.py KDOLIB [--networks 200] [--decisions 6] [--seed 7]

``KDOLIB`` is a checkout of kdolib (magmaOffenburg/magmaRelease's ``kdolib`` directory). The
script compiles kdo's ``kdo.ebn`` core and ``tests/bn/kdo/KdoReplay.java`` with ``javac`` (it
needs Java 17 and Gson: ``apt-get install libgoogle-gson-java``), writes seeded random network
files (negated propositions, expectations, goal importance and relevance, resources, truth
values), runs each through both, and prints how many networks differ in any spreading's
activations, in who ran, or in a resource's threshold, and the largest relative difference.
With ``--record DIR`` it also runs every ``*.json`` of ``tests/bn/kdo`` and writes kdo's
numbers to DIR (how ``tests/bn/kdo/recorded`` was made).
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from triune.bn import load_network

ROOT = Path(__file__).resolve().parent.parent
REPLAY = ROOT / "tests" / "bn" / "kdo" / "KdoReplay.java"
GSON = "/usr/share/java/gson.jar"
PROVENANCE = (
    "computed by kdo.ebn (kdolib of magmaOffenburg/magmaRelease, commit 98aedca) through "
    "tests/bn/kdo/KdoReplay.java"
)


def compile_kdo(kdolib: Path, into: Path) -> None:
    """Compile kdo's ``kdo.ebn`` (not its XML part) and the replay program into ``into``."""
    sources = [
        str(p)
        for p in (kdolib / "src" / "main" / "java" / "kdo" / "ebn").rglob("*.java")
        if "xml" not in p.parts
    ]
    subprocess.run(["javac", "-d", str(into), *sources], check=True)
    subprocess.run(["javac", "-cp", f"{into}:{GSON}", "-d", str(into), str(REPLAY)], check=True)


def replay(classes: Path, network: Path, decisions: int) -> list[dict[str, Any]]:
    """The decisions kdo makes on ``network``: each spreading's activations, who ran."""
    done = subprocess.run(
        ["java", "-cp", f"{classes}:{GSON}", "kdo.ebn.KdoReplay", str(network), str(decisions)],
        check=True,
        capture_output=True,
        text=True,
    )
    result: list[dict[str, Any]] = json.loads(done.stdout)
    return result


def random_network(rng: random.Random) -> dict[str, Any]:
    """A network file of mode dorer, drawn from ``rng``."""
    props = [f"p{i}" for i in range(rng.randint(2, 6))]

    def literal() -> str:
        return ("not " if rng.random() < 0.3 else "") + rng.choice(props)

    def base(name: str) -> str:
        return name.removeprefix("not ")

    resources = {"hands": rng.randint(1, 2), "legs": 1} if rng.random() < 0.6 else {}
    behaviors = []
    for b in range(rng.randint(1, 6)):
        pre: list[str] = []
        for p in (literal() for _ in range(rng.randint(0, 2))):
            if base(p) not in map(base, pre):
                pre.append(p)
        add: dict[str, float] = {}
        for p in (literal() for _ in range(rng.randint(0, 2))):
            if base(p) not in map(base, add):
                add[p] = rng.choice([1.0, 0.5, 0.75])
        delete = {}
        p = rng.choice(props)
        if rng.random() < 0.5 and p not in map(base, add):
            delete[p] = rng.choice([1.0, 0.5])
        entry: dict[str, Any] = {"name": f"B{b}", "preconditions": pre, "add": add}
        entry["delete"] = delete
        if resources and rng.random() < 0.6:
            r = rng.choice(list(resources))
            entry["uses"] = {r: rng.randint(1, resources[r])}
        behaviors.append(entry)
    goals = sorted({literal() for _ in range(rng.randint(1, 3))})
    return {
        "mode": "dorer",
        "parameters": {"theta": rng.choice([0.3, 0.8, 1.5]), "beta": rng.choice([0.0, 0.5, 0.9])},
        "resources": resources,
        "behaviors": behaviors,
        "state": {p: rng.choice([0.0, 0.25, 0.5, 0.75, 1.0]) for p in props},
        "goals": {
            "permanent": goals,
            "importance": {g: rng.choice([0.3, 0.5, 0.8]) for g in goals if rng.random() < 0.5},
            "relevance": {g: rng.choice(props) for g in goals if rng.random() < 0.3},
        },
    }


def differences(network: Path, kdo: list[dict[str, Any]]) -> tuple[list[str], float]:
    """Where triune's decisions on ``network`` differ from kdo's, and the largest difference."""
    net = load_network(network).network
    out: list[str] = []
    worst = 0.0
    for step, decision in enumerate(kdo):
        result = net.step()
        spreads = result.carry.spreads
        if len(spreads) != len(decision["spreads"]):
            count = len(decision["spreads"])
            return [f"decision {step}: {len(spreads)} spreadings, kdo {count}"], 0.0
        pairs = zip(spreads, decision["spreads"], strict=True)
        for k, ((activation, ran), theirs) in enumerate(pairs):
            for x, name in enumerate(result.names):
                gap = abs(activation[x] - theirs["activation"][name])
                worst = max(worst, gap / max(1.0, abs(theirs["activation"][name])))
            if sorted(result.names[x] for x in ran) != sorted(theirs["ran"]):
                out.append(f"decision {step}, spreading {k}: ran {ran}, kdo {theirs['ran']}")
        thresholds = dict(zip(net.resources, result.carry.thresholds, strict=True))
        for r, value in decision["spreads"][-1]["thresholds"].items():
            worst = max(worst, abs(thresholds[r] - value))
    if worst > 1e-9:
        out.append(f"largest relative difference {worst:.3g}")
    return out, worst


def main() -> int:
    """Compare, print what differs; exit status 1 when anything does."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("kdolib", type=Path)
    parser.add_argument("--networks", type=int, default=200)
    parser.add_argument("--decisions", type=int, default=6)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--record", type=Path, help="write kdo's numbers on tests/bn/kdo here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        classes = Path(work) / "classes"
        compile_kdo(args.kdolib, classes)
        if args.record:
            args.record.mkdir(parents=True, exist_ok=True)
            for network in sorted((ROOT / "tests" / "bn" / "kdo").glob("*.json")):
                recorded = {
                    "provenance": f"{PROVENANCE}, 3 decisions",
                    "network": network.name,
                    "decisions": replay(classes, network, 3),
                }
                (args.record / network.name).write_text(json.dumps(recorded, indent=1) + "\n")
        rng = random.Random(args.seed)
        differ, worst, spreads = 0, 0.0, 0
        for i in range(args.networks):
            path = Path(work) / f"network{i}.json"
            path.write_text(json.dumps(random_network(rng)))
            kdo = replay(classes, path, args.decisions)
            spreads += sum(len(d["spreads"]) > 1 for d in kdo)
            found, gap = differences(path, kdo)
            worst = max(worst, gap)
            if found:
                differ += 1
                print(f"network {i}: {'; '.join(found)}")
    print(
        f"{args.networks} networks, {args.decisions} decisions each ({spreads} spread more than "
        f"once): {differ} differ; largest relative difference {worst:.3g}"
    )
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
