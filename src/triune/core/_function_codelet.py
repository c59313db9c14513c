"""The ``@codelet`` decorator: a plain function as a codelet."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, overload

from triune.core._codelet import Codelet, MemorySpec

Function = Callable[..., Any]


class FunctionCodelet(Codelet):
    """A codelet whose :meth:`proc` calls a function with its inputs' infos.

    The function receives the ``info`` of each input, positionally, in the
    order the inputs were declared. What it returns is written:

    - ``None``: nothing is written;
    - with one output: the value is written to it;
    - with several outputs: a mapping from output names to values; only the
      names present are written.

    Writing follows :meth:`Codelet.write`: into a container output the codelet
    writes its own member.

    Build one with :func:`codelet`.
    """

    def __init__(self, function: Function, name: str | None = None, **options: Any) -> None:
        super().__init__(function.__name__ if name is None else name, **options)
        self.function = function

    def proc(self) -> None:
        """Call the function with the inputs' infos and write what it returns."""
        result = self.function(*[memory.info for memory in self.inputs])
        if result is None:
            return
        outputs = self.outputs
        if len(outputs) == 1:
            self.write(outputs[0].name, result)
            return
        if not isinstance(result, Mapping):
            raise TypeError(
                f"codelet {self.name!r} has {len(outputs)} outputs, so its function must return "
                f"None or a mapping from output names to values, not {type(result).__name__}"
            )
        for name, value in result.items():
            self.write(name, value)


@overload
def codelet(function: Function, /) -> FunctionCodelet: ...


@overload
def codelet(
    *,
    name: str | None = None,
    inputs: Sequence[MemorySpec] = (),
    outputs: Sequence[MemorySpec] = (),
    activation: float = 0.0,
    threshold: float = 0.0,
    period: float = 0.1,
    on_change: bool = False,
    group: str | None = None,
) -> Callable[[Function], FunctionCodelet]: ...


def codelet(
    function: Function | None = None,
    /,
    *,
    name: str | None = None,
    inputs: Sequence[MemorySpec] = (),
    outputs: Sequence[MemorySpec] = (),
    activation: float = 0.0,
    threshold: float = 0.0,
    period: float = 0.1,
    on_change: bool = False,
    group: str | None = None,
) -> FunctionCodelet | Callable[[Function], FunctionCodelet]:
    """Turn a plain function into a codelet (see :class:`FunctionCodelet`).

    The options are those of :class:`Codelet`; the name defaults to the
    function's name.

    Examples:
        >>> @codelet(inputs=["temperature"], outputs=["too_hot"])
        ... def check(temperature: float) -> bool:
        ...     return temperature > 30.0
        >>> check.name
        'check'
    """

    def build(func: Function) -> FunctionCodelet:
        return FunctionCodelet(
            func,
            name,
            inputs=inputs,
            outputs=outputs,
            activation=activation,
            threshold=threshold,
            period=period,
            on_change=on_change,
            group=group,
        )

    if function is not None:
        return build(function)
    return build
