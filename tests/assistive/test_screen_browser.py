"""The screen in a real browser: headless Chromium driven by Playwright."""

from __future__ import annotations

import shutil
from collections.abc import Iterator

import pytest
from playwright.sync_api import Page, expect, sync_playwright

from triune.assistive import ScreenServer, ScreenSession, SuggestionAgent

CHROMIUM = shutil.which("chromium")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (CI installs it)"
)
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


@pytest.fixture
def screen() -> Iterator[tuple[ScreenServer, Page]]:
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    agent.controller.add_objectives(["COFFEE"])
    with (
        ScreenServer(ScreenSession(agent), rate=0) as server,
        sync_playwright() as playwright,
    ):
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        page = browser.new_page()
        page.goto(server.url)
        yield server, page
        browser.close()


def test_the_keys_drive_the_three_channels_and_the_page_follows_the_agent(
    screen: tuple[ScreenServer, Page],
) -> None:
    server, page = screen
    cells = page.locator("#grid .cell")
    expect(cells).to_have_count(9)
    expect(cells.nth(0)).to_have_class("cell marked")
    expect(page.locator("#room")).to_have_text("HALL1")

    server.advance(40)  # the agent deliberates and suggests (pushed over the event stream)
    suggested = server.session.suggestion()
    assert suggested is not None
    expect(page.locator("#suggestion")).to_have_text(suggested)
    expect(cells.nth(5)).to_have_text(f"Accept Suggestion: {suggested}")

    for key in ["1", "ArrowRight", "1", "1", "1"]:  # five moves: Accept Suggestion
        page.keyboard.press(key)
    expect(cells.nth(5)).to_have_class("cell suggested marked")
    page.keyboard.press("Enter")
    expect(page.locator("#interactions")).to_have_text("6")
    expect(page.locator("#events li").last).to_contain_text(
        f'do action="{suggested}" suggested=true'
    )
    assert server.session.controller.done == {suggested}


def test_the_buttons_are_the_same_channels(screen: tuple[ScreenServer, Page]) -> None:
    server, page = screen
    for _ in range(4):
        page.click("button[data-channel=move]")
    page.click("button[data-channel=select]")
    expect(page.locator("#title")).to_have_text("Do")
    expect(page.locator("#grid .cell")).to_have_text(["Water", "Coffee", "OJ"])
    page.keyboard.press("Escape")
    expect(page.locator("#title")).to_have_text("Main menu")
    expect(page.locator("#grid .cell").nth(4)).to_have_class("cell marked")
    assert server.session.screen.interactions == 6
