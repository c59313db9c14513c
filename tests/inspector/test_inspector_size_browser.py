"""The inspector's page with many rows, in Chromium: only the rows in view, filter and sort."""

from __future__ import annotations

import shutil

import pytest
from playwright.sync_api import Locator, Page, expect

from tests.inspector.test_graph_layout import grouped_mind
from tests.inspector.test_inspector_steps_browser import opened
from tests.web_client import get_json
from triune import Mind, codelet

CHROMIUM = shutil.which("chromium")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (CI installs it)"
)
MEMORIES = 400


def wide_mind() -> Mind:
    """400 memories, m0 to m399, memory i holding i; a codelet that writes m7 each step."""
    mind = Mind(seed=0)
    for i in range(MEMORIES):
        mind.create_memory_object(f"m{i}", i)
    mind.insert_codelet(codelet(inputs=["m7"], outputs=["m7"], name="bump")(lambda v: v + 1000))
    return mind


def memory_rows(tab: Page) -> Locator:
    return tab.locator("#memories tbody tr[data-memory]")


def test_only_the_rows_in_view_are_in_the_page_and_scrolling_brings_the_others() -> None:
    with opened(wide_mind(), steps=1, expect_rows=False) as (_, tab):
        expect(tab.locator("#memories")).to_have_attribute("data-rows", str(MEMORIES))
        in_page = memory_rows(tab).count()
        assert 10 < in_page < 80
        expect(tab.locator("#memories tbody tr[data-memory='m399']")).to_have_count(0)
        tab.locator("#memories").evaluate("t => t.parentElement.scrollTop = 1e6")
        expect(tab.locator("#memories tbody tr[data-memory='m399']")).to_have_count(1)
        expect(tab.locator("#memories tbody tr[data-memory='m0']")).to_have_count(0)
        assert memory_rows(tab).count() < 80


def test_rows_are_filtered_by_name_and_sorted_by_a_column() -> None:
    with opened(wide_mind(), steps=2, expect_rows=False) as (_, tab):
        tab.fill("#memory-filter", "m39")
        expect(tab.locator("#memories")).to_have_attribute("data-rows", "11")  # m39, m390–m399
        names = memory_rows(tab).evaluate_all("rows => rows.map(r => r.dataset.memory)")
        assert names == ["m39", *(f"m{i}" for i in range(390, 400))]
        tab.fill("#memory-filter", "")
        value = tab.locator("#memories thead th").nth(1)
        value.click()  # ascending by value
        expect(value).to_have_attribute("aria-sort", "ascending")
        value.focus()
        tab.keyboard.press("Enter")  # and again, from the keyboard: descending
        expect(value).to_have_attribute("aria-sort", "descending")
        first = memory_rows(tab).first
        expect(first).to_have_attribute("data-memory", "m7")  # 2007, written twice
        expect(memory_rows(tab).nth(1)).to_have_attribute("data-memory", "m399")


def test_the_memories_written_in_a_scrubbed_step_are_marked() -> None:
    with opened(wide_mind(), steps=2, path="#step=1", expect_rows=False) as (_, tab):
        expect(tab.locator("#shown")).to_have_text("step 1")
        expect(tab.locator("#memories tbody tr[data-memory='m7']")).to_have_class("written")
        expect(tab.locator("#memories tbody tr[data-memory='m8']")).not_to_have_class("written")


OVERLAPS = """svg => {
  const boxes = [...svg.querySelectorAll("text")].map(t => t.getBBox())
    .filter(b => b.width > 0).map(b => [b.x, b.y, b.x + b.width, b.y + b.height]);
  let overlaps = 0;
  boxes.sort((a, b) => a[1] - b[1]);
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length && boxes[j][1] < boxes[i][3]; j++) {
      const [a, b] = [boxes[i], boxes[j]];
      if (a[0] < b[2] && b[0] < a[2]) overlaps++;
    }
  }
  return [boxes.length, overlaps];
}"""


def test_the_graph_draws_what_is_in_view_no_two_labels_overlapping_and_groups_fold() -> None:
    with opened(grouped_mind(), steps=1, expect_rows=False) as (server, tab):
        laid = get_json(f"{server.url}graph", server.token)
        graph, box = tab.locator("#graph"), tab.locator(".graph-box")
        expect(graph).to_have_attribute("data-nodes", "1200")
        expect(graph.locator("rect.codelet").first).to_be_attached()
        assert 0 < graph.locator("rect.codelet, rect.memory").count() < 200  # of 1,200
        labels, overlapping = graph.evaluate(OVERLAPS)
        assert labels > 20 and overlapping == 0
        memories = [n for n in laid["nodes"] if n["kind"] == "memory"]
        top = min(memories, key=lambda n: n["box"][1])
        bottom = max(memories, key=lambda n: n["box"][1])
        box.evaluate("(box, y) => { box.scrollTop = y; }", bottom["box"][1])
        expect(graph.locator(f"rect[data-memory='{bottom['name']}']")).to_have_count(1)
        expect(graph.locator(f"rect[data-memory='{top['name']}']")).to_have_count(0)
        assert graph.evaluate(OVERLAPS)[1] == 0
        g0 = next(g for g in laid["groups"] if g["key"] == "g0")
        box.evaluate("(box, y) => { box.scrollTop = y; }", g0["box"][1] - 20)
        header = graph.locator("text.group-header[data-group='g0']")
        expect(header).to_have_text("▾ g0 (40)")
        header.click()  # g0 folds into one node, with its codelets' reads and writes
        folded = graph.locator("rect.group[data-group='g0']")
        expect(folded).to_have_class("codelet group ran")  # its codelets ran in the step shown
        expect(graph.locator("path.edge[data-group='g0']")).to_have_count(80)
        expect(header).to_have_text("▸ g0 (40)")
        expect(graph.locator("rect.codelet[data-codelet='w0']")).to_have_count(0)
        header.focus()
        tab.keyboard.press("Enter")  # and unfolds from the keyboard
        expect(folded).to_have_count(0)
        expect(header).to_have_text("▾ g0 (40)")
        expect(header).to_be_focused()
        expect(tab.locator("#coalitions")).to_contain_text("coalitions; the largest, of")
