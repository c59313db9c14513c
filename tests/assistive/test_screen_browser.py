"""The screen in a real browser: headless Chromium driven by Playwright."""

from __future__ import annotations

import contextlib
import http.server
import shutil
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from playwright.sync_api import Page, expect, sync_playwright

from tests.web_client import CHROMIUM_FLAGS, open_stream
from triune.assistive.agent import EngineSuggestionAgent, MindSuggestionAgent
from triune.assistive.screen import ScreenServer, ScreenSession

CHROMIUM = shutil.which("chromium")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (CI installs it)"
)


@contextlib.contextmanager
def served(session: ScreenSession, **options: Any) -> Iterator[tuple[ScreenServer, Page]]:
    """The session served, and a page of headless Chromium open on it."""
    with ScreenServer(session, rate=0, **options) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
        page = browser.new_context().new_page()
        page.goto(server.sign_in_url)  # the sign-in sets the cookie and opens the screen
        page.wait_for_url(server.url)
        expect(page.locator("body")).not_to_have_class("stale")  # the page follows the server
        yield server, page
        browser.close()


def coffee_agent() -> MindSuggestionAgent:
    agent = MindSuggestionAgent()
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

    # five moves to Accept Suggestion, each once the screen shows the one before (a key
    # pressed on a view the server has left behind would be refused)
    for box, key in enumerate(["1", "ArrowRight", "1", "1", "1"], start=1):
        page.keyboard.press(key)
        expect(cells.nth(box)).to_contain_class("marked")
    expect(cells.nth(5)).to_have_class("cell suggested marked")
    page.keyboard.press("Enter")
    expect(page.locator("#interactions")).to_have_text("6")
    expect(page.locator("#events li").last).to_contain_text(
        f'do action="{suggested}" suggested=true'
    )
    assert server.session.controller.done == {suggested}


def test_the_buttons_are_the_same_channels(screen: tuple[ScreenServer, Page]) -> None:
    server, page = screen
    for box in range(1, 5):
        page.click("button[data-channel=move]")
        expect(page.locator("#grid .cell").nth(box)).to_contain_class("marked")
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
    attack_page = page.context.new_page()  # in the user's browser, signed in to the screen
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


# -- the page never shows what the server does not have --------------------------------------

MARKED = "() => [...document.querySelectorAll('#grid .cell')].findIndex(c => c.matches('.marked'))"


def marked(page: Page) -> int | None:
    """The box the page shows (``None`` when it shows none, as while reconnecting)."""
    index = int(page.evaluate(MARKED))
    return None if index < 0 else index


CHANGED = "The screen changed before your command arrived: nothing was done."
ANSWERED = """([box, changed]) => {
  const cells = [...document.querySelectorAll('#grid .cell')];
  return cells.findIndex(c => c.matches('.marked')) === box
    || document.getElementById('message').textContent === changed;
}"""


def press_and_look(page: Page, key: str, box_after: int) -> bool:
    """Press ``key`` and wait for the screen's answer: whether the box is at ``box_after``."""
    page.keyboard.press(key)
    page.wait_for_function(ANSWERED, arg=[box_after, CHANGED])
    return marked(page) == box_after


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_user_reading_the_page_gets_what_it_read(seed: int) -> None:
    rng = np.random.default_rng(seed)
    agent = EngineSuggestionAgent()
    wants = [str(w) for w in rng.choice(["COFFEE", "WATER", "OJ", "TV", "LUNCH"], 2, False)]
    agent.controller.at(str(rng.choice(agent.controller.building.rooms_offering(wants[0]))))
    agent.controller.add_objectives(wants)
    session = ScreenSession(agent, hold=float(rng.choice([0.0, 1.0])))
    with ScreenServer(session, rate=20) as server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
        page = browser.new_context().new_page()
        page.goto(server.sign_in_url)
        cells = page.locator("#grid .cell")
        expect(cells.nth(5)).to_have_class("cell suggested", timeout=20_000)  # the agent's turn
        while True:
            expect(page.locator("body")).not_to_have_class("stale")  # the page follows
            read = page.locator("#suggestion").inner_text()  # what the user reads, acts on
            box = marked(page)
            assert box is not None
            page.wait_for_timeout(float(rng.uniform(0, 400)))  # the agent goes on meanwhile
            if box != 5:
                press_and_look(page, "1", box + 1)  # refused when the screen changed
                continue
            before = page.locator("#interactions").inner_text()
            page.keyboard.press("Enter")
            page.wait_for_function(
                "([n, changed]) => document.getElementById('interactions').textContent != n"
                " || document.getElementById('message').textContent === changed",
                arg=[before, CHANGED],
            )
            if page.locator("#message").inner_text() != CHANGED:
                break
        # the agent goes on: its next suggestion may already follow the action in the list
        shown = page.locator("#events li", has_text=f'do action="{read}" suggested=true')
        expect(shown).to_have_count(1)
        expect(page.locator("#events li", has_text=": do action=")).to_have_count(1)
        done = [e for e in server.session.events if e["event"] == "do"]
        assert done == [{"step": done[0]["step"], "event": "do", "action": read, "suggested": True}]
        browser.close()


def test_a_ninth_viewer_waits_and_follows_once_a_stream_is_free(
    screen: tuple[ScreenServer, Page],
) -> None:
    server, page = screen  # the first viewer
    streams = [open_stream(server.url + "events", server.token) for _ in range(7)]
    try:
        assert server.web.streams == 8
        assert page.context.browser is not None
        ninth = page.context.new_page()
        ninth.goto(server.url)
        expect(ninth.locator("body")).to_have_class("stale")
        expect(ninth.locator("#connection")).to_contain_text("Reconnecting")
        expect(ninth.locator("#grid .cell")).to_have_count(9)  # the menu, from /state
        assert marked(ninth) is None  # but no box: it may be moving
        ninth.keyboard.press("1")
        assert server.session.screen.interactions == 0  # nothing sent while stale
        streams.pop().close()
        expect(ninth.locator("body")).not_to_have_class("stale", timeout=10_000)
        assert marked(ninth) == 0
        ninth.keyboard.press("1")
        expect(ninth.locator("#grid .cell").nth(1)).to_contain_class("marked")
        expect(page.locator("#grid .cell").nth(1)).to_contain_class("marked")
    finally:
        for stream in streams:
            stream.close()


SEND_IF_STALE = """() => {
  const stale = document.body.classList.contains("stale");
  if (stale) document.dispatchEvent(new KeyboardEvent("keydown", { key: "Enter" }));
  return stale;
}"""


def test_with_its_stream_cut_the_page_never_shows_a_box_the_server_left(
    tmp_path: Path,
) -> None:
    period = 0.4
    session = ScreenSession(coffee_agent(), sweep=True)
    with ScreenServer(session, rate=0, sweep_period=period) as server, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS)
        page = browser.new_context().new_page()
        posted: list[str] = []
        page.on("request", lambda r: posted.append(r.url) if r.method == "POST" else None)
        page.goto(server.sign_in_url)
        expect(page.locator("body")).not_to_have_class("stale")
        wrong_since: float | None = None
        longest = 0.0
        cuts = sent_stale = 0
        end = time.monotonic() + 3.5
        while time.monotonic() < end:
            if cuts < 3 and time.monotonic() > end - (3 - cuts) * 1.0:
                server.web.end_streams()  # the stream dies mid-session
                cuts += 1
            if page.evaluate(SEND_IF_STALE):
                sent_stale += 1
            shown, now = marked(page), time.monotonic()
            if shown is not None and shown != server.session.screen.box:
                wrong_since = now if wrong_since is None else wrong_since
                longest = max(longest, now - wrong_since)
            else:
                wrong_since = None
        assert cuts == 3 and sent_stale > 0  # the page was stale, and keys were pressed then
        assert longest < period, longest
        assert posted == [] and server.session.screen.interactions == 0
        browser.close()
