"""Traces of a mind's run: the in-process tracer of stepped cycles, and recordings on disk.

:class:`Tracer` keeps what each stepped cycle did (:class:`CycleRecord`, printed by
:func:`format_cycle`); :class:`TraceRecorder` writes a run's events to a JSON-lines file, which
:class:`TraceReader` reads back (``docs/core.md`` gives the format).
"""

from triune.trace._reader import RecordedEvent, TraceReader
from triune.trace._recorder import TraceRecorder
from triune.trace._tracer import CycleRecord, Tracer, Write, format_cycle

__all__ = [
    "CycleRecord",
    "RecordedEvent",
    "TraceReader",
    "TraceRecorder",
    "Tracer",
    "Write",
    "format_cycle",
]
