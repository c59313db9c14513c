"""The inspector's page in Chromium: the step shown everywhere, the keyboard, names and numbers."""

from __future__ import annotations

import re
import shutil
import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest
from playwright.sync_api import Page, Route, expect, sync_playwright

from tests import web_client
from triune import Mind, codelet
from triune.inspector import InspectorServer, Running

CHROMIUM = shutil.which("chromium")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (CI installs it)"
)


def odd_mind() -> Mind:
    """A counter ``x``, a memory never written, and names holding a slash."""
    mind = Mind(seed=0)
    mind.create_memory_object("x", 0)
    mind.create_memory_object("idle", 7)
    mind.create_memory_object("arm/left", 0.0)
    mind.insert_codelet(codelet(inputs=["x"], outputs=["x"], name="inc")(lambda x: x + 1))
    mind.insert_codelet(
        codelet(inputs=["x"], outputs=["arm/left"], name="arm/move")(lambda x: x * 0.1)
    )
    return mind


WRITTEN = re.compile(r"\bwritten\b")  # a row's class: written in the step shown


@contextmanager
def opened(
    mind: Mind, steps: int = 0, path: str = "", speed: float = 10.0, expect_rows: bool = True
) -> Iterator[tuple[InspectorServer, Page]]:
    """The page signed in on ``mind`` after ``steps`` steps (at ``path``), and its server.

    With ``expect_rows``, it waits until every memory has its row (a small mind's all fit).
    """
    with InspectorServer(mind, running=Running(speed=speed)) as server, sync_playwright() as p:
        for _ in range(steps):
            server.runner.step()
        browser = p.chromium.launch(executable_path=CHROMIUM, args=web_client.CHROMIUM_FLAGS)
        tab = browser.new_page()
        errors: list[str] = []
        tab.on("pageerror", lambda error: errors.append(str(error)))
        rows = tab.locator("#memories tbody tr[data-memory]")
        tab.goto(server.sign_in_url)
        expect(rows.first).to_be_visible()
        if expect_rows:
            expect(rows).to_have_count(len(mind.memories))
        if path:
            tab.goto(server.url + path)
        yield server, tab
        browser.close()
        assert errors == []


def test_the_speed_field_shows_the_speed_the_server_runs_at() -> None:
    with opened(odd_mind(), speed=3.0) as (_, tab):
        expect(tab.locator("#speed")).to_have_value("3")


def test_a_step_in_the_address_is_shown_and_the_arrow_keys_move_by_one() -> None:
    with opened(odd_mind(), steps=3, path="#step=2") as (_, tab):
        expect(tab.locator("#shown")).to_have_text("step 2")
        expect(tab.locator("body")).to_have_attribute("data-shown-step", "2")
        expect(tab.locator("#step")).to_have_text("3")  # the steps kept are known
        expect(tab.locator("#scrubber")).to_have_value("2")
        tab.keyboard.press("ArrowRight")
        expect(tab.locator("#shown")).to_have_text("step 3")
        tab.keyboard.press("ArrowLeft")
        tab.keyboard.press("ArrowLeft")
        expect(tab.locator("#shown")).to_have_text("step 1")
        assert tab.evaluate("location.hash") == "#step=1"
        expect(tab.locator("#scrubber")).to_have_value("1")
        tab.click("#live")
        expect(tab.locator("#shown")).to_have_text("live")
        assert tab.evaluate("location.hash") == ""


def test_an_answer_overtaken_by_a_later_step_is_dropped() -> None:
    def late(route: Route) -> None:
        time.sleep(0.8)  # the first step's answer arrives after the second's
        route.continue_()

    with opened(odd_mind(), steps=3) as (_, tab):
        tab.route("**/steps/1", late)
        tab.evaluate("showStep(1); setTimeout(() => showStep(2), 100)")
        expect(tab.locator("#shown")).to_have_text("step 2")
        tab.wait_for_timeout(1200)  # the late answer has come and gone
        expect(tab.locator("#shown")).to_have_text("step 2")
        expect(tab.locator("body")).to_have_attribute("data-shown-step", "2")


SLOW_STEP_3 = """() => {
  const fetched = window.fetch;  // the answer for step 3 comes 1.5 s late
  window.fetch = (url, ...rest) => /\\/steps\\/3$/.test(String(url))
    ? new Promise(done => setTimeout(done, 1500)).then(() => fetched(url, ...rest))
    : fetched(url, ...rest);
}"""


def test_while_a_later_step_is_on_its_way_an_earlier_answer_is_shown() -> None:
    with opened(odd_mind(), steps=3) as (_, tab):
        tab.evaluate(SLOW_STEP_3)
        tab.evaluate("() => { showStep(2); showStep(3); }")  # a drag: 3 asked before 2 answers
        expect(tab.locator("#shown")).to_have_text("step 2", timeout=1200)
        expect(tab.locator("#shown")).to_have_text("step 3")


def test_a_memory_never_written_shows_its_first_value_at_any_step() -> None:
    with opened(odd_mind(), steps=2, path="#step=1") as (_, tab):
        expect(tab.locator("#shown")).to_have_text("step 1")
        idle = tab.locator("#memories tbody tr[data-memory='idle'] td")
        expect(idle.nth(1)).to_have_text("7")
        expect(idle.nth(2)).to_have_text("0")  # its version: never written


def test_values_are_shown_to_six_significant_digits() -> None:
    with opened(odd_mind(), steps=3) as (_, tab):
        # 3 × 0.1 is 0.30000000000000004 in binary floating point
        arm = tab.locator("#memories tbody tr[data-memory='arm/left'] td")
        expect(arm.nth(1)).to_have_text("0.3")


def test_rows_open_from_the_keyboard_and_names_with_a_slash_are_charted() -> None:
    with opened(odd_mind(), steps=3) as (_, tab):
        memory = tab.locator("#memories tbody tr[data-memory='arm/left']")
        memory.focus()
        tab.keyboard.press("Enter")
        chart = tab.locator("#memory-chart")
        expect(chart).to_be_visible()
        expect(chart.locator("figcaption")).to_have_text("arm/left: 3 writes over the steps kept")
        codelet_row = tab.locator("#codelets tbody tr[data-codelet='arm/move']")
        codelet_row.focus()
        tab.keyboard.press(" ")
        expect(tab.locator("#codelet-chart")).to_be_visible()
        expect(tab.locator("#codelet-chart figcaption")).to_contain_text("arm/move")


def test_scrubbed_the_last_writes_end_at_the_step_shown_and_charts_mark_it() -> None:
    with opened(odd_mind(), steps=4) as (_, tab):
        tab.locator("#memories tbody tr[data-memory='x']").click()
        expect(tab.locator("#memory-chart pre")).to_contain_text("step 4: 4")
        tab.evaluate("showStep(2)")
        expect(tab.locator("#shown")).to_have_text("step 2")
        last = tab.locator("#memory-chart pre")
        expect(last).not_to_contain_text("step 3")
        assert last.inner_text().splitlines()[-1].startswith("step 2: 2 ")
        expect(tab.locator("#memory-chart line.cursor")).to_have_attribute("data-step", "2")


def test_a_scrubbed_step_lists_its_turns_and_writes_old_to_new_and_downloads() -> None:
    import csv
    import io
    import json
    from pathlib import Path

    with opened(odd_mind(), steps=3, path="#step=3") as (_, tab):
        expect(tab.locator("#shown")).to_have_text("step 3")
        expect(tab.locator("#changes-caption")).to_have_text(
            "Step 3: 2 turns, 2 memories written, in the order taken"
        )
        turns = tab.locator("#change-list > li")
        expect(turns).to_have_count(2)
        expect(turns.nth(0)).to_have_attribute("data-codelet", "inc")
        expect(turns.nth(0).locator("li.write")).to_have_text("x: 2 → 3 (version 3)")
        expect(turns.nth(1).locator("li.write")).to_have_text("arm/left: 0.2 → 0.3 (version 3)")
        with tab.expect_download() as got:
            tab.click("#export-csv")
        rows = list(csv.reader(io.StringIO(Path(got.value.path()).read_text())))
        assert rows[0] == ["memory", "value", "version", "writer", "written in this step"]
        assert ["x", "3", "3", "inc", "true"] in rows
        with tab.expect_download() as got:
            tab.click("#export-json")
        saved = json.loads(Path(got.value.path()).read_text())
        assert saved["step"] == 3 and saved["before"]["x"]["value"] == 2
        assert saved["values"]["arm/left"]["value"] == 0.30000000000000004  # every digit
        tab.locator("#memories tbody tr[data-memory='x']").click()
        expect(tab.locator("#memory-chart")).to_be_visible()
        with tab.expect_download() as got:
            tab.locator("#memory-chart .chart-export button[data-format='csv']").click()
        chart = list(csv.reader(io.StringIO(Path(got.value.path()).read_text())))
        assert chart == [["series", "step", "value"], *(["x", str(t), str(t)] for t in (1, 2, 3))]
        tab.click("#live")  # live, the list is the latest step's, and follows the mind
        caption = tab.locator("#changes-caption")
        expect(caption).to_have_text(
            "Latest: Step 3: 2 turns, 2 memories written, in the order taken"
        )
        tab.click("#one")
        expect(caption).to_have_attribute("data-step", "4")
        expect(turns.nth(0).locator("li.write")).to_have_text("x: 3 → 4 (version 4)")
        expect(tab.locator("#memories tbody tr[data-memory='x']")).to_have_class(WRITTEN)


def test_a_long_chart_draws_at_most_a_point_a_pixel_and_tells_values_on_hover() -> None:
    with opened(odd_mind(), steps=1500) as (_, tab):
        expect(tab.locator("#changes-caption")).to_have_attribute("data-step", "1500")
        tab.locator("#memories tbody tr[data-memory='x']").click()
        line = tab.locator("#memory-chart polyline").first
        expect(line).to_have_attribute("data-label", "x")
        width = tab.locator("#memory-chart svg").evaluate("svg => svg.clientWidth")
        drawn = int(line.get_attribute("data-points") or 0)
        assert 0 < drawn <= width < 1500
        tab.locator("#memory-chart svg").scroll_into_view_if_needed()
        box = tab.locator("#memory-chart svg").bounding_box()
        assert box is not None
        tab.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        hover = tab.locator("#memory-chart text.hover")
        expect(hover).to_contain_text("step ")
        step = int(hover.get_attribute("data-step") or 0)
        assert 500 < step < 1000 and hover.text_content() == f"step {step}: x {step}"
