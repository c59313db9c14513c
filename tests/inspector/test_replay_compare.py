"""``triune replay A B``: two recordings side by side, and the first step where they part."""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import pytest

from tests.inspector.test_inspector import EXAMPLE, get, triune
from triune import Mind, codelet
from triune.inspector import ReplayServer
from triune.inspector._divergence import LISTED, StepDone, first_divergence
from triune.trace import TraceRecorder

pytest.importorskip("starlette")


def done(step: int, outcomes: dict[str, str] | None = None, **writes: object) -> StepDone:
    return StepDone(step, outcomes or {"inc": "ran"}, {m: (v, "inc") for m, v in writes.items()})


def test_runs_that_do_the_same_never_part() -> None:
    run = [done(t, x=t) for t in range(1, 6)]
    assert first_divergence(run, list(run)) is None


def test_the_first_write_that_differs_is_named_with_both_values() -> None:
    a = [done(t, x=t) for t in range(1, 6)]
    b = [*a[:2], done(3, x=30, y=1), *a[3:]]
    found = first_divergence(a, b)
    assert found is not None and found.step == 3 and found.count == 2
    assert found.differences[0] == {
        "what": "memory",
        "name": "x",
        "a": 3,
        "b": 30,
        "writers": ["inc", "inc"],
    }
    assert found.differences[1]["a"] == "not written" and found.differences[1]["b"] == 1
    assert found.sentence("a.sqlite", "b.sqlite") == (
        "a.sqlite and b.sqlite part at step 3: the write of x is 3 in a.sqlite, 30 in b.sqlite "
        "(and 1 more difference)"
    )


def test_a_turn_that_differs_comes_before_the_writes_and_many_are_counted() -> None:
    a = [done(1, x=1)]
    b = [done(1, {"inc": "skipped: below threshold"}, **{f"m{i}": i for i in range(30)})]
    found = first_divergence(a, b)
    assert found is not None and found.count == 32  # the turn, x not written, 30 written
    assert len(found.differences) == LISTED
    assert found.differences[0] == {
        "what": "codelet",
        "name": "inc",
        "a": "ran",
        "b": "skipped: below threshold",
    }


def test_a_run_that_ends_first_parts_at_the_step_after_its_last() -> None:
    a = [done(t, x=t) for t in range(1, 4)]
    b = [done(t, x=t) for t in range(1, 8)]
    found = first_divergence(a, b)
    assert found is not None and found.step == 4
    assert (
        found.sentence("a", "b") == "a and b agree up to step 3, where a ends; b goes on to step 7"
    )
    found = first_divergence(b, a)
    assert found is not None and found.sentence("a", "b") == (
        "a and b agree up to step 3, where b ends; a goes on to step 7"
    )


def counting(tmp_path: Path, name: str, jump_after: int | None) -> Path:
    """A recording of 10 steps of x + 1 (x + 2 once x reaches ``jump_after``)."""
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    step = 2 if jump_after is not None else 1
    limit = jump_after if jump_after is not None else 10**9
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + (step if x >= limit else 1))
    )
    trace = tmp_path / name
    with TraceRecorder.of_mind(trace, mind):
        mind.run(10)
    return trace


def test_two_recorded_minds_are_compared_and_the_other_run_is_charted(tmp_path: Path) -> None:
    a = counting(tmp_path, "a.sqlite", None)
    b = counting(tmp_path, "b.sqlite", jump_after=5)  # steps 1-5 as a's; step 6 writes 7
    with ReplayServer(a, compare=b) as replay:
        assert replay.divergence(10)[0]
        _, answer = get(replay.url + "compare", replay.token)
        assert answer["done"] and answer["names"] == ["a.sqlite", "b.sqlite"]
        assert answer["divergence"]["step"] == 6
        assert answer["divergence"]["differences"][0] == {
            "what": "memory",
            "name": "x",
            "a": 6,
            "b": 7,
            "writers": ["inc", "inc"],
        }
        assert answer["divergence"]["sentence"] == (
            "a.sqlite and b.sqlite part at step 6: the write of x is 6 in a.sqlite, 7 in b.sqlite"
        )
        assert get(replay.url + "status", replay.token)[1]["compare"] == ["a.sqlite", "b.sqlite"]
        other = get(replay.url + "other/history/memory/x", replay.token)[1]
        assert other["values"] == [1, 2, 3, 4, 5, 7, 9, 11, 13, 15]
        assert get(replay.url + "other/history/memory/nope", replay.token)[0] == 404
    with ReplayServer(a, compare=a) as same:
        assert same.comparison_line() == (
            f"{a} and {a} agree at every one of their 10 steps"  # one name: the whole paths
        )
    with ReplayServer(a) as alone:
        assert get(alone.url + "compare", alone.token)[0] == 404


def test_the_command_names_where_two_network_runs_part(tmp_path: Path) -> None:
    kitchen = str(EXAMPLE.with_name("kitchen.yaml"))
    runs = {}
    for seed in (1, 2):
        trace = tmp_path / f"seed{seed}.sqlite"
        argv = ["bn", "run", kitchen, "--steps", "30", "--simulate", "--seed", str(seed)]
        done = triune(*argv, "--json", "--record", str(trace))
        assert done.returncode == 0, done.stderr
        runs[seed] = (trace, [json.loads(line) for line in done.stdout.splitlines()])
    (a, lines_a), (b, lines_b) = runs[1], runs[2]
    keys = ("state", "activation", "selected", "theta")
    parts = next(
        t
        for t, (x, y) in enumerate(zip(lines_a, lines_b, strict=True), start=1)
        if any(x.get(k) != y.get(k) for k in keys)
    )
    served = triune("replay", str(a), str(b), "--port", "0", "--duration", "4")
    assert served.returncode == 0, served.stderr
    assert f"seed1.sqlite and seed2.sqlite part at step {parts}: " in served.stdout


def test_a_recording_of_a_mind_in_real_time_cannot_be_compared(tmp_path: Path) -> None:
    a = counting(tmp_path, "a.sqlite", None)
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
    timed = tmp_path / "timed.sqlite"
    with TraceRecorder.of_mind(timed, mind), mind.running():
        deadline = time.monotonic() + 10
        while mind.memory("x").info < 3 and time.monotonic() < deadline:
            time.sleep(0.01)
    served = triune("replay", str(a), str(timed), "--port", "0", "--duration", "1")
    assert served.returncode == 2
    assert served.stderr.strip().splitlines() == [
        f"triune: error: {timed}: a recording of a mind in real time has no steps to compare; "
        "compare two recordings of stepped minds"
    ]


CHROMIUM = shutil.which("chromium")


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (CI installs it)")
def test_the_page_of_two_recordings_names_where_they_part_and_draws_both(tmp_path: Path) -> None:
    from playwright.sync_api import expect, sync_playwright

    from tests import web_client

    a = counting(tmp_path, "a.sqlite", None)
    b = counting(tmp_path, "b.sqlite", jump_after=5)
    with ReplayServer(a, compare=b) as replay, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=web_client.CHROMIUM_FLAGS)
        tab = browser.new_page()
        tab.goto(replay.sign_in_url)
        line = tab.locator("#comparison")
        expect(line).to_have_attribute("data-step", "6")
        expect(line).to_contain_text("a.sqlite and b.sqlite part at step 6")
        line.locator("a").click()
        expect(tab.locator("#shown")).to_have_text("step 6")
        tab.locator("#memories tbody tr[data-memory='x']").click()
        lines = tab.locator("#memory-chart polyline")
        expect(lines).to_have_count(2)
        assert lines.evaluate_all("ls => ls.map(l => l.dataset.label)") == [
            "x (a.sqlite)",
            "x (b.sqlite)",
        ]
        browser.close()
