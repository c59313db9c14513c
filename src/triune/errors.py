"""The exceptions triune raises.

Every message names what was wrong, where, and what is allowed, so that a user
can fix the cause without reading triune's source.
"""

from __future__ import annotations


class TriuneError(Exception):
    """Base class of every error raised by triune."""


class ValidationError(TriuneError, ValueError):
    """A value is outside what its field allows (for example an activation of 1.5)."""


class WiringError(TriuneError, LookupError):
    """A codelet names a memory that does not exist, or a name is already taken."""


class StateError(TriuneError, RuntimeError):
    """An operation the mind's current state forbids (for example stepping while running)."""


class StaleViewError(StateError):
    """A command was decided on a view of a screen that has changed since; nothing was done."""


class StopTimeoutError(TriuneError, TimeoutError):
    """Real-time mode could not stop every codelet thread within the allowed time."""


class ExperimentError(TriuneError):
    """An experiment is unknown, registered twice, or failed while reproducing."""


class FileFormatError(ValidationError):
    """A file does not follow its format; the message names the file, the entry and the field."""


class StoreError(TriuneError, RuntimeError):
    """A memory store that keeps its data elsewhere (for example Redis) failed or is closed."""


class MissingExtraError(TriuneError, ImportError):
    """A feature needs an optional extra that is not installed; the message says which."""
