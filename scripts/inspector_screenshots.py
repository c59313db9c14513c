"""Take the inspector's screenshots for docs/inspector.md (headless Chromium, through Playwright).

Usage: ``python scripts/inspector_screenshots.py`` (from the repository's root; needs the
extras ``web`` and ``gym``, and Chromium at /usr/bin/chromium). Writes four PNG files to
``docs/images/``: a mind stepped with a codelet's chart open, the same mind scrubbed back to
a step with what happened in it, a network file with a behavior explained, and an on-line
GLAS agent's learning and tree.
"""

from __future__ import annotations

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


def main() -> None:
    """Take the four screenshots."""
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


if __name__ == "__main__":
    main()
