"""The suite's time budget: a test that takes longer than ``test_budget_seconds`` fails.

The budget (10 s, from ``pyproject.toml``) counts a test's set-up and call, the time the
test itself costs. A test that must take longer says why, and is then exempt::

    @pytest.mark.over_budget(reason="starts a cluster of four processes")

Slow tests creep in one at a time; the whole suite has to stay well under ten minutes on
two cores, so each one has to pay its way.
"""

from __future__ import annotations

from collections.abc import Generator
from typing import Any

import pytest

DEFAULT_BUDGET = 10.0
"""Seconds, when the configuration names none."""
_SETUP = pytest.StashKey[float]()
"""How long the test's set-up took."""


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addini(
        "test_budget_seconds",
        "the most seconds a test's set-up and call may take unless marked over_budget",
        default=str(DEFAULT_BUDGET),
    )


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers",
        "over_budget(reason): the test may take longer than test_budget_seconds, for the "
        "reason given",
    )


def _reason(item: pytest.Item) -> str | None:
    marker = item.get_closest_marker("over_budget")
    if marker is None:
        return None
    reason = marker.kwargs.get("reason", marker.args[0] if marker.args else "")
    if not isinstance(reason, str) or not reason.strip():
        raise pytest.UsageError(f"{item.nodeid}: over_budget needs a reason, the why in words")
    return reason


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(
    item: pytest.Item, call: pytest.CallInfo[None]
) -> Generator[None, Any, None]:
    outcome = yield
    report: pytest.TestReport = outcome.get_result()
    if report.when == "setup":
        item.stash[_SETUP] = report.duration
        return
    if report.when != "call" or not report.passed or _reason(item) is not None:
        return
    budget = float(item.config.getini("test_budget_seconds"))
    spent = item.stash.get(_SETUP, 0.0) + report.duration
    if spent > budget:
        report.outcome = "failed"
        report.longrepr = (
            f"{item.nodeid} took {spent:.1f} s, over the budget of {budget:g} s a test may "
            "take: make it faster, or mark it @pytest.mark.over_budget(reason=...)"
        )
