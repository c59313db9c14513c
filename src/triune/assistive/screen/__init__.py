"""The wheelchair's menu screen.

Its menus, a session of the screen with the agent, and the server that shows it in a browser
(its page's files are here beside it).
"""

from triune._web import Endpoint
from triune.assistive.screen._menu import (
    CHANNELS,
    MAIN_OPTIONS,
    Menu,
    MenuScreen,
    Option,
    Selection,
    World,
    action_label,
)
from triune.assistive.screen._screen_server import ScreenServer
from triune.assistive.screen._session import HOLD, MAX_HOLD, ScreenSession, suggestion_reason

__all__ = [
    "CHANNELS",
    "HOLD",
    "MAIN_OPTIONS",
    "MAX_HOLD",
    "Endpoint",
    "Menu",
    "MenuScreen",
    "Option",
    "ScreenServer",
    "ScreenSession",
    "Selection",
    "World",
    "action_label",
    "suggestion_reason",
]
