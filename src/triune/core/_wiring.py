"""Wiring a codelet to a mind's memories: names resolved, on-change observers added."""

from __future__ import annotations

from collections.abc import Sequence

from triune.core._binding import Binding
from triune.core._codelet import Codelet, MemorySpec
from triune.core._memory import Memory
from triune.core._store import MemoryStore
from triune.errors import WiringError


def resolve(
    store: MemoryStore, codelet: Codelet, specs: Sequence[MemorySpec], kind: str
) -> tuple[Memory, ...]:
    """The memories of ``store`` that ``specs`` name, for ``codelet``'s ``kind`` (input/output).

    Raises:
        WiringError: a name the store does not have, or a memory of another mind; the
            message names the codelet and the memory.
    """
    resolved = []
    for spec in specs:
        name = spec if isinstance(spec, str) else spec.name
        if name not in store:
            known = ", ".join(store.names()) or "none"
            raise WiringError(
                f"codelet {codelet.name!r} asks for {kind} {name!r}, but the mind has no "
                f"memory called {name!r}; memories: {known}"
            )
        memory = store.memory(name)
        if not isinstance(spec, str) and spec is not memory:
            raise WiringError(
                f"codelet {codelet.name!r}: {kind} {name!r} is not this mind's memory "
                f"of that name; create memories with the mind that runs the codelet"
            )
        resolved.append(memory)
    return tuple(resolved)


def wire(codelet: Codelet, binding: Binding) -> None:
    """Hand ``binding`` to ``codelet`` and, if it runs on change, watch its inputs."""
    codelet.attach(binding)
    if codelet.on_change:
        for m in binding.inputs:
            m.add_observer(binding.mark_changed)
        binding.changed.set()


def unwire(codelet: Codelet) -> None:
    """Stop watching ``codelet``'s inputs."""
    binding = codelet.binding
    if codelet.on_change and binding is not None:
        for m in binding.inputs:
            m.remove_observer(binding.mark_changed)
