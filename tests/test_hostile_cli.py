"""Hostile and careless input through the command line: one line naming the file, exit 2,
nothing written, in bounded time and memory."""

from __future__ import annotations

import json
import resource
import subprocess
import sys
from pathlib import Path

import pytest

from triune.cli import main

ROOT = Path(__file__).resolve().parents[1]
EVENTS = ROOT / "src" / "triune" / "data" / "table-5.3-events.csv"
NETWORK = ROOT / "examples" / "networks" / "explorer.yaml"
MEMORY = 1 << 30
"""The address space a command may add to a fresh interpreter's (one GiB)."""
WATCHDOG = 60.0
"""Ten times the few seconds the slowest of these commands may take."""


def fails_cleanly(
    capsys: pytest.CaptureFixture[str], args: list[str], names: str, *outputs: Path
) -> str:
    """Run ``triune ARGS``; check exit status 2, one line on stderr naming ``names``."""
    code = main(args)
    out, err = capsys.readouterr()
    assert code == 2, (out, err)
    assert err.startswith(f"triune: error: {names}"), err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for output in outputs:
        assert not output.exists(), output
    return err


def bounded(args: list[str]) -> subprocess.CompletedProcess[str]:
    """Run ``triune ARGS`` in a process of its own under a memory cap and a watchdog."""

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY + (1 << 30), MEMORY + (1 << 30)))

    return subprocess.run(
        [sys.executable, "-m", "triune.cli", *args],
        capture_output=True,
        text=True,
        timeout=WATCHDOG,
        preexec_fn=cap,
        check=False,
    )


def test_billion_laughs_are_refused_without_expanding(tmp_path: Path) -> None:
    path = tmp_path / "laughs.yaml"
    lines = ["behaviors: [{name: a}]", "state: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"s{i}: &a{i} [*a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}]" for i in range(1, 12)]
    lines.append("goals: {permanent: [*a11, *a11]}")
    path.write_text("\n".join(lines) + "\n")
    result = bounded(["bn", "run", str(path), "--steps", "2"])
    assert result.returncode == 2, result.stderr
    assert result.stderr == (
        f"triune: error: {path}: not valid YAML (line 2, column 8): anchors and aliases "
        "(&name, *name) are not allowed\n"
    )


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("bad.yaml", b"behaviors: [{name: a\xff}]\n", "not UTF-8 text: byte 0xff at offset 20"),
        ("bad.json", b'{"behaviors": "\xc3"}', "not UTF-8 text: byte 0xc3 at offset 15"),
        ("deep.json", b"[" * 1000 + b"]" * 1000, "nested more than 32 levels deep"),
        ("deep.yaml", b"behaviors: " + b"[" * 1000 + b"]" * 1000, "nested more than 32"),
        (
            "big.json",
            b'{"behaviors": [{"name": "a"}], "parameters": {"phi": ' + b"9" * 401 + b"}}",
            "parameters.phi: an integer of 401 digits is out of range",
        ),
        (
            "huge.json",
            b'{"behaviors": [{"name": "a"}], "parameters": {"phi": ' + b"9" * 5000 + b"}}",
            "parameters.phi: an integer of 5000 digits is out of range",
        ),
        (
            "huge.yaml",
            b"behaviors: [{name: a}]\nparameters: {phi: " + b"9" * 5000 + b"}\n",
            "parameters.phi: an integer of 5000 digits is out of range",
        ),
        (
            "inf.json",
            b'{"behaviors": [{"name": "a"}], "parameters": {"theta": 1e400}}',
            "parameters.theta: inf is not a finite number",
        ),
        (
            "nan.json",
            b'{"behaviors": [{"name": "a"}], "parameters": {"pi": NaN}}',
            "parameters.pi: nan is not a finite number",
        ),
        (
            "nan.yaml",
            b"behaviors: [{name: a}]\nparameters: {pi: .nan}\n",
            "parameters.pi: nan is not a finite number",
        ),
        (
            "big-parameter.json",
            b'{"behaviors": [{"name": "a"}], "parameters": {"phi": 1e300}}',
            "parameters: phi must be a finite number >= 0 and <= 1e+06, got 1e+300",
        ),
        (
            "long.json",
            b'{"behaviors": [{"name": "' + b"n" * 100_000 + b'", "add": [7]}]}',
            "must hold non-empty proposition names, got 7",
        ),
    ],
)
def test_network_files(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, name: str, content: bytes, message: str
) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    err = fails_cleanly(capsys, ["bn", "run", str(path)], f"{path}: ")
    assert message in err and len(err) < 400


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("stimulus,action,reward\n", "no events after the header (line 1)"),
        ("stimulus,action,reward\n1_0,1,1\n", "line 2: stimulus must be a code"),
        ("stimulus,action,reward\n١,1,1\n", "line 2: stimulus must be a code"),
        ("stimulus,action,reward\n1,1,1_0\n", "line 2: reward must be a number"),
        ("stimulus,action,reward\n9223372036854775808,1,1\n", "line 2: stimulus must be a code"),
        ("stimulus,action,reward\n1000000000,1,1\n", "line 2: stimulus must be a code"),
        ("stimulus,action,reward\n1,4096,1\n", "line 2: action code 4096 is beyond the largest"),
        ("stimulus,action,reward\n1,1,nan\n", "line 2: reward must be a number"),
        ("stimulus,action,reward\n1,1,1e400\n", "line 2: reward must be a number"),
        ('stimulus,action,reward\n1,1,"' + "x" * 200_000 + '"\n', "field larger than field limit"),
    ],
)
def test_event_files(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, content: str, message: str
) -> None:
    path = tmp_path / "events.csv"
    path.write_text(content, encoding="utf-8")
    out = tmp_path / "best.json"
    err = fails_cleanly(
        capsys,
        ["glas", "learn", str(path), "--alphabet", "codes", "-o", str(out)],
        f"{path}: ",
        out,
    )
    assert message in err


def test_the_largest_codes_stay_within_memory(tmp_path: Path) -> None:
    path = tmp_path / "events.csv"
    path.write_text("stimulus,action,reward\n4095,4095,1\n1,2,-1\n")
    result = bounded(["glas", "learn", str(path), "--alphabet", "codes", "--nodes", "2", "--quiet"])
    assert result.returncode == 0, result.stderr


def test_trees(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    chain = tmp_path / "chain.json"
    n = 1000
    chain.write_text(
        json.dumps(
            {"parents": [0, *range(1, n)], "stimuli": [0] + [1] * (n - 1), "actions": [0] * n}
        )
    )
    assert main(["glas", "render", str(chain)]) == 0
    assert capsys.readouterr().out.count("\n") > n
    big = tmp_path / "big.json"
    big.write_text('{"parents": [0, 1], "stimuli": [0, ' + "9" * 5001 + '], "actions": [0, 1]}')
    err = fails_cleanly(capsys, ["glas", "render", str(big)], f"{big}: ")
    assert "stimuli[1]: an integer of 5001 digits is out of range" in err


def calendar(*lines: str, summary: str = "LUNCH") -> str:
    body = "\r\n".join(lines)
    return (
        "BEGIN:VCALENDAR\r\nVERSION:2.0\r\nPRODID:-//t//EN\r\nBEGIN:VEVENT\r\nUID:1\r\n"
        f"SUMMARY:{summary}\r\n{body}\r\nEND:VEVENT\r\nEND:VCALENDAR\r\n"
    )


@pytest.mark.parametrize(
    ("lines", "message"),
    [
        (("DTSTART:20261214T120000", "DURATION:P999999999D"), "outside the years 1 to 9999"),
        (("DTSTART:99991231T230000", "DURATION:PT2H"), "outside the years 1 to 9999"),
        (("DTSTART:20261214T120000", "RRULE:FREQ=DAILY;COUNT=-1"), "RRULE COUNT must be"),
        (("DTSTART:20261214T120000", "RRULE:FREQ=DAILY;INTERVAL=0"), "RRULE INTERVAL must be"),
    ],
)
def test_agendas_are_refused_when_loaded(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, lines: tuple[str, ...], message: str
) -> None:
    path = tmp_path / "agenda.ics"
    path.write_text(calendar(*lines))
    stream = tmp_path / "stream.jsonl"
    args = ["assistive", "suggest", "--at", "HALL1", "--agenda", str(path)]
    err = fails_cleanly(capsys, [*args, "--time", "2026-12-14T12:30", "--stream", str(stream)],
                        f"{path}: ", stream)  # fmt: skip
    assert message in err


def test_an_agenda_query_that_cannot_be_answered_fails_the_command(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "agenda.ics"
    path.write_text(calendar("DTSTART:99991230T230000", "DURATION:PT2H", "RRULE:FREQ=DAILY"))
    args = ["assistive", "suggest", "--at", "HALL1", "--agenda", str(path)]
    err = fails_cleanly(capsys, [*args, "--time", "9999-12-31T23:30"], f"{path}: ")
    assert "the agenda's events at 9999-12-31T23:30:00 cannot be computed" in err
    huge = tmp_path / "huge-interval.ics"
    huge.write_text(
        calendar(
            "DTSTART:20261214T120000",
            "DURATION:PT1H",
            "RRULE:FREQ=DAILY;INTERVAL=1000000000",
            summary="COFFEE",
        )
    )
    assert main(["assistive", "suggest", "--at", "HALL1", "--agenda", str(huge),
                 "--time", "2026-12-14T12:30", "--steps", "30"]) == 0  # fmt: skip
    assert "SU_COFFEE" in capsys.readouterr().out  # the agenda's event, on its first day


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["bn", "plot", str(NETWORK), "-o", "{tmp}/x.bmp"], "cannot write a .bmp file"),
        (["bn", "render", str(NETWORK), "-o", "{tmp}/nodir/x.svg"], "there is no folder"),
        (["glas", "render", "{tree}", "-o", "{tmp}"], "is a folder, not a file"),
        (["glas", "learn", str(EVENTS), "-o", "{tmp}/tree.json/x.json"], "is not a folder"),
        (["glas", "learn", str(EVENTS), "-o", "/proc/triune.json"], "cannot write in /proc"),
        (["glas", "online", "--checkpoint", "{tmp}/nodir/x.json"], "there is no folder"),
        (["assistive", "render", "-o", "{tmp}/x.gif"], "cannot write a .gif file"),
        (["assistive", "suggest", "--at", "HALL1", "--stream", "{tmp}/no/s"], "there is no folder"),
    ],
)
def test_output_paths_are_checked_before_any_work(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, args: list[str], message: str
) -> None:
    tree = tmp_path / "tree.json"
    tree.write_text(json.dumps({"parents": [0, 1], "stimuli": [0, 1], "actions": [0, 1]}))
    before = sorted(tmp_path.rglob("*"))
    filled = [a.format(tmp=tmp_path, tree=tree) for a in args]
    err = fails_cleanly(capsys, filled, "")
    assert message in err
    assert sorted(tmp_path.rglob("*")) == before  # nothing written, not even a partial file


def test_a_reversed_node_range_is_named(capsys: pytest.CaptureFixture[str]) -> None:
    err = fails_cleanly(capsys, ["glas", "learn", str(EVENTS), "--nodes", "9-2"], "")
    assert "the range 9-2 is reversed; write 2-9" in err
    err = fails_cleanly(capsys, ["glas", "learn", str(EVENTS), "--nodes", "2-1000000000"], "")
    assert "node counts look like" in err or "from 1 to 64" in err


def test_bn_run_json_is_valid_json_at_the_extremes(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "extreme.json"
    path.write_text(json.dumps({
        "parameters": {"phi": 1e6, "gamma": 1e-300, "delta": 1e6, "pi": 1e6, "theta": 1e6},
        "behaviors": [
            {"name": "a", "preconditions": ["x"], "add": ["g"], "delete": ["x"]},
            {"name": "b", "preconditions": ["g"], "add": ["x", "h"], "delete": ["g"]},
        ],
        "state": ["x", "g"],
        "goals": {"permanent": ["h", "x"], "protected": ["x", "g"]},
    }))  # fmt: skip
    code = main(["bn", "run", str(path), "--steps", "50", "--json"])
    out = capsys.readouterr().out

    def refuse(token: str) -> float:
        raise AssertionError(f"invalid JSON token {token}")

    lines = [json.loads(line, parse_constant=refuse) for line in out.splitlines()]
    assert code == 0 and len(lines) == 50


def test_a_command_that_needs_a_missing_extra_says_which() -> None:
    for module, args, extra in [
        ("starlette", ["assistive", "screen", "--at", "HALL1", "--port", "0"], "'web'"),
        ("icalendar", ["assistive", "suggest", "--at", "HALL1", "--agenda", "x.ics"], "'agenda'"),
        ("gymnasium", ["glas", "online", "--events", "10"], "'gym'"),
    ]:
        script = (
            f"import sys; sys.modules[{module!r}] = None\n"
            "from triune.cli import main\n"
            f"sys.exit(main({args!r}))\n"
        )
        result = subprocess.run(
            [sys.executable, "-c", script], capture_output=True, text=True, timeout=WATCHDOG
        )
        assert result.returncode == 2, result.stderr
        assert result.stderr.count("\n") == 1 and f"needs the extra {extra}" in result.stderr
