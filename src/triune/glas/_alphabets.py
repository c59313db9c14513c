"""The names of stimulus and action codes the commands use, and reading stimuli given by name."""

from __future__ import annotations

from triune.envs import ACTIONS, STIMULI
from triune.errors import ValidationError
from triune.glas._events import Events
from triune.glas._tree import SolutionTree

ALPHABETS: dict[str, tuple[tuple[str, ...], tuple[str, ...]] | None] = {
    "1-2-AX": (STIMULI[:7], ACTIONS),
    "standard": (STIMULI[:9], ACTIONS),
    "codes": None,
}
"""Stimulus and action names: the thesis' Table 5.2, the standard generator's (with C and Z),
or plain codes."""


def alphabet_names(
    alphabet: str, events: Events
) -> tuple[tuple[str, ...] | None, tuple[str, ...] | None, int, int]:
    names = ALPHABETS[alphabet]
    if names is None:
        return (
            None,
            None,
            int(events.stimuli.max(initial=0)) + 1,
            int(events.actions.max(initial=0)) + 1,
        )
    stimuli, actions = names
    if events.stimuli.size and int(events.stimuli.max()) >= len(stimuli):
        raise ValidationError(
            f"the events have stimulus code {int(events.stimuli.max())}, beyond the {alphabet} "
            f"alphabet ({len(stimuli)} codes); use --alphabet standard or codes"
        )
    if events.actions.size and int(events.actions.max()) >= len(actions):
        raise ValidationError(
            f"the events have action code {int(events.actions.max())}, beyond I, L, R; "
            "use --alphabet codes"
        )
    return stimuli, actions, len(stimuli), len(actions)


def parse_stimuli(text: str, tree: SolutionTree) -> list[int]:
    codes = []
    names = tree.stimulus_names or ()
    for item in (x.strip() for x in text.split(",") if x.strip()):
        if item in names:
            codes.append(names.index(item))
        elif item.isdigit() and (not names or item not in names):
            code = int(item)
            if tree.n_stimuli is not None and code >= tree.n_stimuli:
                raise ValidationError(
                    f"stimulus code {code} is beyond the tree's {tree.n_stimuli} codes"
                )
            codes.append(code)
        else:
            known = ", ".join(names) if names else "codes"
            raise ValidationError(f"unknown stimulus {item!r}; the tree knows {known}")
    return codes
