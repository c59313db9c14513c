"""The whole suite's plugins (the tests under tests/ and the docstring examples under src/)."""

pytest_plugins = ("tests._budget", "tests._compiled", "pytester")
