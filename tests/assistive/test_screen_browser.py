"""The screen in a real browser: headless Chromium driven by Playwright."""

from __future__ import annotations

import contextlib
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


@contextlib.contextmanager
def served(session: ScreenSession, **options: Any) -> Iterator[tuple[ScreenServer, Page]]:
    """The session served, and a page of headless Chromium open on it."""
    with ScreenServer(session, rate=0, **options) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        page = browser.new_page()
        page.goto(server.url)
        yield server, page
        browser.close()


def coffee_agent() -> SuggestionAgent:
    agent = SuggestionAgent()
    agent.controller.at("HALL1")
    agent.controller.add_objectives(["COFFEE"])
    return agent


@pytest.fixture
def screen() -> Iterator[tuple[ScreenServer, Page]]:
    with served(ScreenSession(coffee_agent())) as both:
        yield both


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


@pytest.fixture
def sweeping() -> Iterator[tuple[ScreenServer, Page]]:
    with served(ScreenSession(coffee_agent(), sweep=True), sweep_period=0) as both:
        yield both


def test_the_sweep_moves_the_box_and_lock_screen_stops_it(
    sweeping: tuple[ScreenServer, Page],
) -> None:
    server, page = sweeping
    cells = page.locator("#grid .cell")
    expect(page.locator("#sweep")).to_have_text("on")
    server.sweep(4)  # four periods: the box is on Do
    expect(cells.nth(4)).to_have_class("cell marked")
    page.keyboard.press("Enter")
    expect(page.locator("#title")).to_have_text("Do")
    page.keyboard.press("Escape")
    expect(page.locator("#title")).to_have_text("Main menu")  # the cancel has arrived
    server.sweep(4)  # from Do (the box stayed there) to Lock Screen
    expect(cells.nth(8)).to_have_class("cell marked")
    page.keyboard.press("Enter")
    expect(page.locator("#sweep")).to_have_text("locked")
    server.sweep(3)  # locked: the box stays
    expect(cells.nth(8)).to_have_class("cell marked")
    page.keyboard.press("Enter")  # a select while locked starts the sweep again
    expect(page.locator("#sweep")).to_have_text("on")
    server.sweep(1)
    expect(cells.nth(0)).to_have_class("cell marked")
    assert server.session.screen.interactions == 4 and server.session.screen.periods == 9


def test_the_page_gives_the_suggestion_s_reason(screen: tuple[ScreenServer, Page]) -> None:
    server, page = screen
    expect(page.locator("#reason")).to_have_text("")
    server.advance(60)
    suggested = server.session.suggestion()
    assert suggested is not None
    reason = server.session.view()["reason"]
    assert reason and "\n" not in reason and len(reason) <= 80
    expect(page.locator("#reason")).to_have_text(f"Why: {reason}")


CONTRAST = """() => {
  const channel = c => {
    c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  const lum = rgb => { const [r, g, b] = rgb.match(/[\\d.]+/g).map(Number);
                       return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b); };
  const opaque = rgb => !/rgba\\(.*, 0\\)$/.test(rgb) && rgb !== "transparent";
  const background = el => { for (let e = el; e; e = e.parentElement) {
      const bg = getComputedStyle(e).backgroundColor; if (opaque(bg)) return bg; }
    return "rgb(255, 255, 255)"; };
  const out = [];
  for (const el of document.querySelectorAll("body *")) {
    const own = [...el.childNodes].some(n => n.nodeType === 3 && n.textContent.trim());
    if (!own) continue;
    const style = getComputedStyle(el);
    const [a, b] = [lum(style.color), lum(background(el))];
    const ratio = (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
    const size = parseFloat(style.fontSize);
    const large = size >= 24 || (size >= 18.66 && Number(style.fontWeight) >= 700);
    out.push({ text: el.textContent.trim().slice(0, 30), ratio, size, large });
  }
  return out;
}"""


def test_the_screen_reads_from_across_a_room(screen: tuple[ScreenServer, Page]) -> None:
    server, page = screen
    server.advance(60)  # a suggestion and its reason on the page
    expect(page.locator("#reason")).not_to_have_text("")
    texts = page.evaluate(CONTRAST)
    assert len(texts) > 20  # the header, the reason, the nine options, the buttons, ...
    for text in texts:  # WCAG AA: 4.5 to 1 for text, 3 to 1 for large text
        assert text["ratio"] >= (3.0 if text["large"] else 4.5), text
        assert text["size"] >= 18, text  # nothing small
    cell = page.locator("#grid .cell").nth(0)
    style = cell.evaluate(
        "e => { const s = getComputedStyle(e); return { size: parseFloat(s.fontSize),"
        " outline: parseFloat(s.outlineWidth), style: s.outlineStyle,"
        " marker: getComputedStyle(e, '::before').content }; }"
    )
    assert style["size"] >= 24  # the options in large type
    # the marked option stands out without colour: a thick outline and an arrow before it
    assert style["outline"] >= 6 and style["style"] == "solid" and "▶" in style["marker"]
    other = page.locator("#grid .cell").nth(1)
    assert other.evaluate("e => getComputedStyle(e, '::before').content") in ("none", "normal")
    suggested = page.locator("#grid .cell.suggested")
    assert "★" in suggested.evaluate("e => getComputedStyle(e, '::after').content")
    page.keyboard.press("Tab")  # a keyboard focus seen from afar
    focused = page.evaluate(
        "() => { const s = getComputedStyle(document.activeElement);"
        " return [document.activeElement.tagName, parseFloat(s.outlineWidth)]; }"
    )
    assert focused[0] == "BUTTON" and focused[1] >= 6
