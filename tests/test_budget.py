"""The suite's time budget, run on a small suite of its own with a budget of 0.2 s."""

from __future__ import annotations

import pytest

SUITE = """
import time
import pytest

def test_quick():
    pass

def test_slow():
    time.sleep(0.3)

@pytest.mark.over_budget(reason="sleeps on purpose")
def test_slow_for_a_reason():
    time.sleep(0.3)

def test_slow_and_failing():
    time.sleep(0.3)
    assert False, "its own failure"
"""


def _run(pytester: pytest.Pytester, suite: str) -> pytest.RunResult:
    pytester.makeini("[pytest]\ntest_budget_seconds = 0.2\n")
    pytester.makepyfile(suite)
    return pytester.runpytest("-p", "tests._budget", "-p", "no:cacheprovider")


def test_a_test_over_the_budget_fails_unless_marked_with_its_reason(
    pytester: pytest.Pytester,
) -> None:
    result = _run(pytester, SUITE)
    result.assert_outcomes(passed=2, failed=2)
    result.stdout.fnmatch_lines(["*test_slow took 0.3 s, over the budget of 0.2 s*"])
    assert "test_slow_and_failing took" not in result.stdout.str()  # its own failure is shown
    result.stdout.fnmatch_lines(["*its own failure*"])


def test_the_mark_needs_a_reason(pytester: pytest.Pytester) -> None:
    result = _run(
        pytester,
        "import pytest\n\n@pytest.mark.over_budget\ndef test_unexplained():\n    pass\n",
    )
    assert result.ret != 0
    result.stderr.fnmatch_lines(["*over_budget needs a reason*"])
