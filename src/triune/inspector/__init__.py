"""A live web inspector of a mind: its graph, codelets and memories, stepped from the page.

``triune inspect TARGET`` serves it for a mind built by your function; the JSON API gives the
mind in the shape of CST's ``MindJson`` (``mind_json``), so that CST's tools can read it.
Needs the extra ``web``.
"""

from triune.inspector._mind_json import codelet_json, memory_json, mind_json
from triune.inspector._replay_server import ReplayServer
from triune.inspector._runner import Runner
from triune.inspector._server import InspectorServer
from triune.inspector._step_log import StepLog

__all__ = [
    "InspectorServer",
    "ReplayServer",
    "Runner",
    "StepLog",
    "codelet_json",
    "memory_json",
    "mind_json",
]
