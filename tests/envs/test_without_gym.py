"""Without Gymnasium, triune.envs has the same names; those that need it say so when used."""

from __future__ import annotations

import subprocess
import sys

import triune.envs

HIDE_GYMNASIUM = """
import sys
sys.modules["gymnasium"] = None  # as if the extra 'gym' were not installed
import triune.envs as envs
from triune.errors import MissingExtraError
print(sorted(envs.__all__))
for name in ("OneTwoAXEnv", "TaskEnv", "AXCPTEnv", "register", "register_variants"):
    try:
        getattr(envs, name)()
    except MissingExtraError as error:
        print(error)
print(envs.ENV_ID, envs.one_two_ax().name)
"""


def test_the_names_are_the_same_and_a_gym_name_names_its_extra_when_used() -> None:
    out = subprocess.run(
        [sys.executable, "-c", HIDE_GYMNASIUM], capture_output=True, text=True, check=True
    ).stdout.splitlines()
    assert out[0] == str(sorted(triune.envs.__all__))
    assert out[1:6] == [
        f"triune.envs.{name} needs the extra 'gym': pip install 'triune[gym]'"
        for name in ("OneTwoAXEnv", "TaskEnv", "AXCPTEnv", "register", "register_variants")
    ]
    assert out[6] == f"triune/OneTwoAX-v0 {triune.envs.one_two_ax().name}"
