"""Take the inspector's screenshots for docs/inspector.md (headless Chromium, through Playwright).

Usage: ``python scripts/inspector_screenshots.py`` (from the repository's root; needs the
extras ``web`` and ``gym``, and Chromium at /usr/bin/chromium). Writes five PNG files to
``docs/images/``: a mind stepped with a codelet's chart open, the same mind scrubbed back to
a step with what happened in it, a network file with a behavior explained, an on-line
GLAS agent's learning and tree, and two recordings of a network compared.
"""

from __future__ import annotations

import re
from pathlib import Path

from playwright.sync_api import Page, expect, sync_playwright

from triune.bn import load_network, scenario_mind
from triune.cli import load_mind
from triune.inspector import InspectorServer

ROOT = Path(__file__).resolve().parent.parent
IMAGES = ROOT / "docs" / "images"
NETWORK = ROOT / "examples" / "networks" / "explorer.yaml"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu"]


def shoot(
    server: InspectorServer, steps: int, act: str, name: str, part: str, scrub: int = 0
) -> None:
    """Step ``server``'s mind, click ``act``, show step ``scrub`` if given, save ``part``."""
    with server, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
        page: Page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(server.sign_in_url)
        expect(page.locator("#graph rect.codelet").first).to_be_attached()  # laid out
        for _ in range(steps):
            server.runner.step()
        page.click("#one")
        expect(page.locator("#step")).to_have_text(str(server.mind.step_count))
        page.click(act)
        if scrub:
            page.evaluate(f"showStep({scrub})")
            expect(page.locator("#shown")).to_have_text(f"step {scrub}")
        page.wait_for_timeout(1500)  # the charts refresh at most once a second
        page.locator(part).screenshot(path=str(IMAGES / name))
        browser.close()
        print(f"wrote {IMAGES / name}")


def shoot_comparison(name: str) -> None:
    """Two runs of the kitchen network (two seeds of its world) replayed side by side."""
    import tempfile

    from triune.cli import main as triune
    from triune.inspector import ReplayServer

    kitchen = str(NETWORK.with_name("kitchen.yaml"))
    with tempfile.TemporaryDirectory() as folder:
        runs = [Path(folder) / f"seed{seed}.sqlite" for seed in (1, 2)]
        for seed, run in zip((1, 2), runs, strict=True):
            argv = ["bn", "run", kitchen, "--steps", "40", "--simulate", "--seed", str(seed)]
            triune([*argv, "--record", str(run)])
        with ReplayServer(runs[0], compare=runs[1]) as server, sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=FLAGS)
            page: Page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(server.sign_in_url)
            expect(page.locator("#comparison")).to_have_attribute("data-step", re.compile(r"\d"))
            page.click('#codelets tr[data-codelet="bn:SERVE"]')
            expect(page.locator("#codelet-chart polyline")).to_have_count(4)
            page.wait_for_timeout(500)
            page.locator("body").screenshot(path=str(IMAGES / name))
            browser.close()
    print(f"wrote {IMAGES / name}")


def main() -> None:
    """Take the five screenshots."""
    IMAGES.mkdir(parents=True, exist_ok=True)
    mind = load_mind(f"{ROOT / 'examples' / 'my_mind.py'}:build", 0)
    shoot(
        InspectorServer(mind),
        19,
        '#codelets tr[data-codelet="brightness"]',
        "inspector-mind.png",
        "body",
    )
    mind = load_mind(f"{ROOT / 'examples' / 'my_mind.py'}:build", 0)
    shoot(
        InspectorServer(mind),
        19,
        '#memories tr[data-memory="light"]',
        "inspector-step.png",
        "body",
        scrub=12,
    )
    network_mind, _ = scenario_mind(load_network(NETWORK))
    server = InspectorServer(network_mind, scenario=lambda: load_network(NETWORK))
    first = load_network(NETWORK).network.names[0]
    shoot(
        server, 29, f'#behaviors tr[data-behavior="{first}"]', "inspector-network.png", "#network"
    )
    import triune.envs  # noqa: F401  # registers triune/OneTwoAX-v0
    from triune.glas import AgentConfig, OnlineAgent

    agent = OnlineAgent("triune/OneTwoAX-v0", AgentConfig(seed=0, every=100, first_nodes=(2, 4)))
    shoot(InspectorServer(agent.mind), 600, "#glas h2", "inspector-glas.png", "#glas")
    shoot_comparison("inspector-compare.png")


if __name__ == "__main__":
    main()
