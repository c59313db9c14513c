"""triune's guarded web server (Starlette on uvicorn): sign-in, bounds, event streams."""

from triune._web._endpoint import Endpoint
from triune._web._guard import DEPRECATED_TOKEN_HEADER, SECURITY_HEADERS, SIGN_IN_PATH, Guard
from triune._web._server import ServesPages, WebServer, is_loopback, require_web
from triune._web._streams import Broadcast, Stream

__all__ = [
    "DEPRECATED_TOKEN_HEADER",
    "SECURITY_HEADERS",
    "SIGN_IN_PATH",
    "Broadcast",
    "Endpoint",
    "Guard",
    "ServesPages",
    "Stream",
    "WebServer",
    "is_loopback",
    "require_web",
]
