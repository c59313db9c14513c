"""Drawing networks."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tests.bn.test_engine import explorer
from triune.bn import Behavior, network_links, render, to_dot
from triune.errors import TriuneError


def test_links_of_table_4_2() -> None:
    """Successor: x adds what y needs; conflicter: x deletes what y needs (thesis 4.2)."""
    links = {
        (k.kind, k.source, k.target, k.proposition, k.soft)
        for k in network_links(explorer(True).behaviors)
    }
    assert links == {
        ("successor", "EXPLORE", "FORAGE", "hungry", False),
        ("successor", "EXPLORE", "EAT", "hungry", True),
        ("successor", "FORAGE", "EAT", "foundFood", False),
        ("successor", "EAT", "EXPLORE", "not_hungry", False),
        ("conflicter", "EAT", "FORAGE", "hungry", False),
    }
    maes = {
        (k.kind, k.source, k.target) for k in network_links(explorer(True).behaviors, soft=False)
    }
    assert ("successor", "EXPLORE", "EAT") not in maes


def test_dot_styles_links_by_kind() -> None:
    dot = to_dot(explorer(True).behaviors, title='explorer "4.2"')
    assert dot.startswith("digraph behavior_network {")
    assert 'label="explorer \\"4.2\\""' in dot
    assert '"EXPLORE" -> "EAT" [label="hungry", style=dashed];' in dot
    assert (
        '"EAT" -> "FORAGE" [label="hungry", color="#b22222", fontcolor="#b22222", arrowhead=box];'
        in dot
    )
    assert '"FORAGE" -> "EAT" [label="foundFood"];' in dot


def test_without_graphviz_the_dot_text_is_written_and_said(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr("triune._graphviz.shutil.which", lambda _name: None)
    rendered = render(to_dot([Behavior("A")]), tmp_path / "net.svg")
    assert not rendered.drawn and rendered.path == tmp_path / "net.dot"
    assert (
        "Graphviz's 'dot' is not installed" in rendered.message and "graphviz" in rendered.message
    )
    assert (tmp_path / "net.dot").read_text().startswith("digraph")
    assert not (tmp_path / "net.svg").exists()


@pytest.mark.skipif(
    shutil.which("dot") is None, reason="Graphviz is not installed (CI installs it)"
)
def test_with_graphviz_an_svg_is_drawn(tmp_path: Path) -> None:
    rendered = render(to_dot(explorer(True).behaviors), tmp_path / "net.svg")
    assert rendered.drawn and "<svg" in (tmp_path / "net.svg").read_text()


def test_dot_files_and_bad_suffixes(tmp_path: Path) -> None:
    assert render("digraph {}\n", tmp_path / "a.dot").path.read_text() == "digraph {}\n"
    with pytest.raises(TriuneError, match=r"cannot draw a \.jpg file"):
        render("digraph {}", tmp_path / "a.jpg")
    with pytest.raises(TriuneError, match="dot failed"):
        render("this is not dot", tmp_path / "a.svg", dot_command=shutil.which("dot") or "false")
