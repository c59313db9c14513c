"""The suggestion agent.

The thesis' network as a mind or as the engine alone, the learning agent that predicts the
user's routine with GLAS, and the codelets between them.
"""

from triune.assistive.agent._agent import BACKENDS, TRACE_KEEP, SuggestionAgent, suggestion_agent
from triune.assistive.agent._deprecated import Suggester
from triune.assistive.agent._engine_agent import EngineSuggestionAgent
from triune.assistive.agent._learning_agent import (
    CodeletAdviser,
    DirectAdviser,
    LearningAgent,
    travel_toward,
)
from triune.assistive.agent._mind_agent import (
    ControllerInput,
    MindSuggestionAgent,
    SuggestionOutput,
)
from triune.assistive.agent._moment import Moment
from triune.assistive.agent._routine import (
    START,
    WINDOW,
    Prediction,
    RoutineLearner,
    prediction_advice,
    want_advice,
)
from triune.assistive.agent._routine_codelet import RoutineCodelet

__all__ = [
    "BACKENDS",
    "START",
    "TRACE_KEEP",
    "WINDOW",
    "CodeletAdviser",
    "ControllerInput",
    "DirectAdviser",
    "EngineSuggestionAgent",
    "LearningAgent",
    "MindSuggestionAgent",
    "Moment",
    "Prediction",
    "RoutineCodelet",
    "RoutineLearner",
    "Suggester",
    "SuggestionAgent",
    "SuggestionOutput",
    "prediction_advice",
    "suggestion_agent",
    "travel_toward",
    "want_advice",
]
