"""MindJson for CST's tools: values as JSON, containers as CST gives them, `/` and other origins."""

from __future__ import annotations

import dataclasses
import http.server
import json
import shutil
import subprocess
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tests import web_client
from tests.inspector.test_inspector import counting_mind, triune
from triune import Mind, codelet
from triune.bn import Goals
from triune.core import MemoryObject
from triune.errors import ValidationError
from triune.inspector import Endpoint, InspectorServer, memory_json, mind_json
from triune.inspector._mind_json import REPR_CHARACTERS, view_value

pytest.importorskip("starlette")

VIEWER = "http://localhost:4555"


@dataclasses.dataclass
class Pose:
    x: int
    heading: str


class Opaque:
    def __repr__(self) -> str:
        return "Opaque()"


def test_a_value_is_json_never_a_bare_repr() -> None:
    goals = Goals(once_only=["served"])
    assert view_value(goals) == goals.to_json()  # a value's own JSON form
    assert view_value(Pose(3, "north")) == {"x": 3, "heading": "north"}
    assert view_value(Opaque()) == {"type": f"{__name__}.Opaque", "repr": "Opaque()"}
    assert view_value({"at": (1, np.int64(2)), "what": [Opaque()]}) == {
        "at": [1, 2],
        "what": [{"type": f"{__name__}.Opaque", "repr": "Opaque()"}],
    }
    long = view_value(type("Long", (), {"__repr__": lambda self: "x" * 5000})())
    assert isinstance(long, dict) and long["repr"] == "x" * REPR_CHARACTERS


def test_a_container_shows_the_member_its_policy_picked_last_and_reading_picks_none() -> None:
    mind = Mind(seed=0)
    turns = mind.create_memory_container("turns", "iterate")
    turns.set("a", 1)
    turns.set("b", 2)
    assert mind_json(mind)["memories"][0]["I"] is None  # nothing picked yet
    assert turns.info == 1  # the iteration's first pick: member a
    for _ in range(3):  # reading the view neither picks nor moves the iteration on
        view = mind_json(mind)["memories"][0]
        assert (view["I"], view["evaluation"]) == (1, 0.0)
    assert [m["I"] for m in view["memories"]] == [1, 2]
    assert turns.info == 2  # the iteration goes on from where it was


def test_timestamps_are_milliseconds_since_the_epoch_in_either_mode() -> None:
    before = int(time.time() * 1000)
    real = memory_json(MemoryObject("seen", 1), {})  # stamped by the clock, in seconds
    assert before - 1 <= real["timestamp"] <= time.time() * 1000 + 1 and real["step"] is None
    mind = counting_mind()
    mind.run(3)
    x = mind_json(mind)["memories"][0]
    assert x["timestamp"] >= before and x["step"] == 3


@pytest.fixture
def viewable() -> Iterator[InspectorServer]:
    mind = counting_mind()
    mind.run(2)
    with InspectorServer(mind, endpoint=Endpoint(allow_origins=(VIEWER,))) as server:
        yield server


def test_the_root_is_mind_json_unless_a_browser_navigates_to_it(viewable: Any) -> None:
    url, token = viewable.url, viewable.token
    code, body = web_client.get(url, token)  # a bare request, as CST's tools make one
    assert code == 200 and json.loads(body)["memories"][0]["name"] == "x"
    navigation = {"Accept": "text/html,application/xhtml+xml,*/*;q=0.8"}
    assert web_client.get(url, token, **navigation)[1].startswith(b"<!doctype html>")
    document = {"Sec-Fetch-Dest": "document", "Accept": "*/*"}
    assert web_client.get(url, token, **document)[1].startswith(b"<!doctype html>")
    fetched = {"Sec-Fetch-Dest": "empty", "Accept": "text/html"}  # a script's fetch
    assert json.loads(web_client.get(url, token, **fetched)[1])["codelets"]
    json_first = {"Accept": "application/json, text/html;q=0.5"}
    assert json.loads(web_client.get(url, token, **json_first)[1])["codelets"]


def cors(server: InspectorServer, path: str, origin: str, **headers: str) -> tuple[int, Any]:
    """Ask ``path`` as a page at ``origin`` would, and the answer's status and headers."""
    import urllib.error
    import urllib.request

    request = urllib.request.Request(
        server.url.rstrip("/") + path,
        method=headers.pop("method", "GET"),
        headers={"Origin": origin, **headers},
    )
    try:
        with urllib.request.urlopen(request, timeout=5) as answer:
            return answer.status, answer.headers
    except urllib.error.HTTPError as error:
        return error.code, error.headers


def test_an_allowed_origin_reads_the_json_routes_and_nothing_more(viewable: Any) -> None:
    token = viewable.token
    preflight = {"method": "OPTIONS", "Access-Control-Request-Method": "GET"}
    code, headers = cors(viewable, "/mind", VIEWER, **preflight)
    assert code == 204 and headers["Access-Control-Allow-Origin"] == VIEWER
    assert "GET" in headers["Access-Control-Allow-Methods"]
    assert cors(viewable, "/mind", "http://elsewhere:1", **preflight)[0] == 403
    assert (
        cors(
            viewable,
            "/control/step",
            VIEWER,
            method="OPTIONS",
            **{"Access-Control-Request-Method": "POST"},
        )[0]
        == 403
    )
    code, headers = cors(viewable, f"/mind?token={token}", VIEWER)
    assert code == 200 and headers["Access-Control-Allow-Origin"] == VIEWER
    assert cors(viewable, f"/?token={token}", VIEWER)[0] == 200
    assert cors(viewable, f"/status?token={token}", VIEWER)[0] == 200
    # the token in the address signs in only a read of a JSON route from an allowed origin
    assert cors(viewable, f"/mind?token={token}", "http://elsewhere:1")[0] == 401
    assert cors(viewable, "/mind?token=wrong", VIEWER)[0] == 401
    code, headers = cors(viewable, f"/control/step?token={token}", VIEWER, method="POST")
    assert code == 401 and "Access-Control-Allow-Origin" not in headers
    code, headers = cors(viewable, "/mind", "http://elsewhere:1", Authorization=f"Bearer {token}")
    assert code == 200 and "Access-Control-Allow-Origin" not in headers  # read, not shared


def test_origins_are_checked_and_never_a_wildcard() -> None:
    for bad in ("*", "localhost:3000", "http://host/path", "ftp://host", "null"):
        with pytest.raises(ValidationError, match="--allow-origin"):
            InspectorServer(counting_mind(), endpoint=Endpoint(allow_origins=(bad,)))
    done = triune("inspect", "tests.inspector.test_inspector:counting_mind", "--allow-origin", "*")
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "--allow-origin" in done.stderr
    from triune._web import WebServer

    with pytest.raises(ValidationError, match="other origins"):  # a server with no JSON to read
        WebServer([], Endpoint(allow_origins=(VIEWER,)))


JAVA = Path(__file__).parent / "java" / "MindJsonReader.java"
GSON = Path("/usr/share/java/gson.jar")


@pytest.mark.skipif(shutil.which("javac") is None, reason="no javac (CI installs a JDK)")
@pytest.mark.skipif(not GSON.is_file(), reason="no Gson (Debian's libgoogle-gson-java)")
def test_csts_own_classes_read_the_root_with_gson(tmp_path: Path) -> None:
    subprocess.run(
        ["javac", "-cp", str(GSON), "-d", str(tmp_path), str(JAVA)], check=True, timeout=120
    )
    mind = counting_mind()
    pool = mind.memory("pool")
    mind.insert_codelet(codelet(outputs=["pool"], name="proposer")(lambda: 5))
    mind.run(2)
    assert pool.info == 5  # picked: the view shows that member
    with InspectorServer(mind) as server:
        done = subprocess.run(
            ["java", "-cp", f"{GSON}:{tmp_path}", "MindJsonReader", server.url, server.token],
            capture_output=True,
            text=True,
            timeout=60,
        )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    memories = [line.split()[1] for line in lines if line.startswith("memory ")]
    assert memories == [m.name for m in mind.memories]
    assert [line.split()[2] for line in lines if line.startswith("member pool ")] == ["proposer"]
    assert "memory pool I=5.0" in done.stdout  # Gson reads a JSON number as a Double
    codelets = [line.split()[1] for line in lines if line.startswith("codelet ")]
    assert codelets == [c.name for c in mind.codelets]
    assert "codelet inc activation=0.0 inputs=x outputs=x broadcast=" in done.stdout
    stamps = [int(line.split("timestamp=")[1].split()[0]) for line in lines if "timestamp=" in line]
    assert all(stamp > 1.7e12 for stamp in stamps)  # milliseconds since the epoch, as CST's


CHROMIUM = shutil.which("chromium")


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (CI installs it)")
@pytest.mark.parametrize("allowed", [True, False])
def test_a_viewer_at_another_origin_reads_the_mind_only_when_allowed(allowed: bool) -> None:
    from playwright.sync_api import sync_playwright

    class Viewer(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:
            body = b"<!doctype html><title>viewer</title>"
            self.send_response(200)
            self.send_header("Content-Type", "text/html")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args: object) -> None:
            pass

    viewer = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Viewer)
    threading.Thread(target=viewer.serve_forever, daemon=True).start()
    origin = f"http://127.0.0.1:{viewer.server_address[1]}"
    endpoint = Endpoint(allow_origins=(origin,) if allowed else ())
    try:
        with InspectorServer(counting_mind(), endpoint=endpoint) as server, sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=web_client.CHROMIUM_FLAGS)
            page = browser.new_page()
            page.goto(origin + "/")
            read = page.evaluate(
                """async url => {
                    try {
                        const r = await fetch(url);
                        return [r.status, (await r.json()).memories.length];
                    } catch (e) { return ["refused", 0]; }
                }""",
                f"{server.url}mind?token={server.token}",
            )
            browser.close()
    finally:
        viewer.shutdown()
    assert read == ([200, 2] if allowed else ["refused", 0])
