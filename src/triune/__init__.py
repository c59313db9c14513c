"""triune: cognitive agents on a codelet-based, bio-inspired cognitive architecture.

An implementation of Klaus Raizer's 2015 thesis: a codelet runtime with a
global workspace, a soft-preconditions behavior network for deliberation and
GLAS for learning from late, sparse rewards.
"""

from triune.core import (
    Coalition,
    Codelet,
    CodeletFailure,
    FunctionCodelet,
    GlobalWorkspace,
    Group,
    InProcessStore,
    Memory,
    MemoryContainer,
    MemoryObject,
    MemoryStore,
    Mind,
    Policy,
    Spotlight,
    codelet,
)
from triune.trace import CycleRecord, Tracer

__version__ = "0.1.0"

__all__ = [
    "Coalition",
    "Codelet",
    "CodeletFailure",
    "CycleRecord",
    "FunctionCodelet",
    "GlobalWorkspace",
    "Group",
    "InProcessStore",
    "Memory",
    "MemoryContainer",
    "MemoryObject",
    "MemoryStore",
    "Mind",
    "Policy",
    "Spotlight",
    "Tracer",
    "__version__",
    "codelet",
]
