"""The Gymnasium ids of triune's environments, and their entry points (no Gymnasium needed)."""

ENV_ID = "triune/OneTwoAX-v0"
"""The 1-2-AX task."""
ENV_IDS = {
    "triune/OneTwoAXLoops-v0": "triune.envs.working_memory:OneTwoAXLoopsEnv",
    "triune/AXCPT-v0": "triune.envs.working_memory:AXCPTEnv",
    "triune/OneTwoThreeAX-v0": "triune.envs.working_memory:OneTwoThreeAXEnv",
}
"""The 1-2-AX task's variants, each id with its entry point."""
