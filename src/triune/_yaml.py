"""A YAML reader for untrusted files: safe types, no anchors or aliases, bounded depth."""

from __future__ import annotations

from typing import Any

import yaml
from yaml.composer import ComposerError
from yaml.events import AliasEvent, CollectionStartEvent
from yaml.nodes import Node, ScalarNode

from triune._limits import DIGITS_LIMIT, QUOTE_LENGTH, LongInteger, clip
from triune.errors import FileFormatError


class _Loader(yaml.SafeLoader):
    max_depth = 32

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        event = self.peek_event()  # type: ignore[no-untyped-call]
        if isinstance(event, AliasEvent) or getattr(event, "anchor", None) is not None:
            raise ComposerError(
                None, None, "anchors and aliases (&name, *name) are not allowed", event.start_mark
            )
        nested = isinstance(event, CollectionStartEvent)
        if nested:
            self._depth += 1
            if self._depth > self.max_depth:
                raise ComposerError(
                    None,
                    None,
                    f"nested more than {self.max_depth} levels deep",
                    event.start_mark,
                )
        try:
            return super().compose_node(parent, index)
        finally:
            if nested:
                self._depth -= 1

    def construct_yaml_int(self, node: ScalarNode) -> int | LongInteger:  # type: ignore[override]
        text = str(self.construct_scalar(node)).replace("_", "").lstrip("+-")
        if len(text) > DIGITS_LIMIT:
            return LongInteger(len(text))
        return int(super().construct_yaml_int(node))


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)


def load(text: str, source: str, max_depth: int) -> Any:
    """The data of one YAML document.

    Raises:
        FileFormatError: not YAML, an anchor or alias, too deep, or a value YAML cannot
            build (such as a date out of range); the message names ``source`` and the line.
    """
    loader: _Loader | None = None
    try:
        loader = _Loader(text)
        loader.max_depth = max_depth
        return loader.get_single_data()
    except yaml.reader.ReaderError as exc:
        raise FileFormatError(
            f"{source}: not valid YAML: the character {exc.character:#x} at position "
            f"{exc.position} is not allowed"
        ) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise FileFormatError(
            f"{source}: not valid YAML{where}: {clip(problem, 2 * QUOTE_LENGTH)}"
        ) from None
    except (ValueError, OverflowError) as exc:
        raise FileFormatError(
            f"{source}: a value YAML cannot read: {clip(str(exc), 2 * QUOTE_LENGTH)}"
        ) from None
    finally:
        if loader is not None:
            loader.dispose()
