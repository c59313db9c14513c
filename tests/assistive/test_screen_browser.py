"""The screen in a real browser: headless Chromium driven by Playwright."""

from __future__ import annotations

import http.server
import shutil
import threading
from collections.abc import Iterator
from typing import Any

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


ATTACK = """<!doctype html><html><body>
<form id="form" method="POST" action="{screen}channel/select"></form>
<script>
(async () => {{
  await fetch("{screen}channel/move", {{ method: "POST", mode: "no-cors" }}).catch(() => null);
  await fetch("{screen}channel/move", {{
    method: "POST", mode: "no-cors", headers: {{ "Content-Type": "text/plain" }}, body: "x",
  }}).catch(() => null);
  document.getElementById("form").submit();
}})();
</script></body></html>"""


class Attacker(http.server.ThreadingHTTPServer):
    """A web server of another origin (another port) serving one page."""

    page = ""
    asked: list[str]


class AttackHandler(http.server.BaseHTTPRequestHandler):
    server: Attacker

    def do_GET(self) -> None:
        self.server.asked.append(self.path)
        body = self.server.page.encode("utf-8")
        self.send_response(200)
        self.send_header("Content-Type", "text/html; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, format: str, *args: Any) -> None:
        """Quiet."""


@pytest.fixture
def attacker() -> Iterator[Attacker]:
    evil = Attacker(("127.0.0.1", 0), AttackHandler)
    evil.asked = []
    thread = threading.Thread(target=evil.serve_forever)
    thread.start()
    yield evil
    evil.shutdown()
    thread.join()
    evil.server_close()


def test_a_page_of_another_origin_cannot_drive_the_screen(
    screen: tuple[ScreenServer, Page], attacker: Attacker
) -> None:
    server, page = screen
    attacker.page = ATTACK.format(screen=server.url)
    assert page.context.browser is not None
    attack_page = page.context.browser.new_page()
    with attack_page.expect_navigation(url=f"{server.url}channel/select"):
        attack_page.goto(f"http://127.0.0.1:{attacker.server_address[1]}/")
    assert attacker.asked[0] == "/"
    assert "refused" in attack_page.content()  # the form's post reached the screen: 403
    view = server.view()
    assert view["interactions"] == 0 and view["menu"] == "main" and view["box"] == 0
    page.keyboard.press("1")  # the screen's own page still drives it
    expect(page.locator("#interactions")).to_have_text("1")
