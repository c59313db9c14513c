"""Every combination of a walk profile's rules, as a Hypothesis strategy."""

from __future__ import annotations

from hypothesis import strategies as st

from triune.glas import (
    EndNode,
    FitnessFormula,
    OwnStimulus,
    UnknownStimulus,
    Unmatched,
    WalkProfile,
)

ANY_PROFILE = st.builds(
    WalkProfile,
    st.just("drawn"),
    unknown=st.sampled_from(UnknownStimulus),
    own=st.sampled_from(OwnStimulus),
    end=st.sampled_from(EndNode),
    unmatched=st.sampled_from(Unmatched),
    fitness=st.sampled_from(FitnessFormula),
)
"""Any of the 32 profiles the rules make, the three shipped ones among them."""
