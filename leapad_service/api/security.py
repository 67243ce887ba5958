"""API keys, security headers, validation errors that never echo a huge input, and the routes' own input checks
(text that is not Unicode, query parameters an endpoint does not take)."""

from __future__ import annotations

import hmac
import json
import math
from collections.abc import Callable, Coroutine
from typing import Any

from fastapi import HTTPException, Request
from fastapi.dependencies.models import Dependant
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from fastapi.routing import APIRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send

#: no inline script anywhere; the dashboard's only script is a static file
CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; object-src 'none'; "
       "base-uri 'none'; frame-ancestors 'none'; form-action 'self'")
#: Swagger UI sets inline styles on its elements (its script still comes from this server only)
DOCS_CSP = CSP.replace("style-src 'self'", "style-src 'self' 'unsafe-inline'")
MAX_ECHO = 200
MAX_ERRORS = 20


def key_matches(given: str | None, *expected: str) -> bool:
    """Whether ``given`` equals one of the configured (non-empty) keys, compared in constant time."""
    if not given:
        return False
    return any(bool(e) and hmac.compare_digest(given.encode(), e.encode()) for e in expected)


class SecurityHeaders:
    """Adds the Content-Security-Policy and the usual hardening headers to every response (pure ASGI)."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        csp = DOCS_CSP if scope["path"].startswith("/docs") else CSP

        async def with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", []))
                headers += [(b"content-security-policy", csp.encode()), (b"x-content-type-options", b"nosniff"),
                            (b"x-frame-options", b"DENY"), (b"referrer-policy", b"no-referrer")]
                message["headers"] = headers
            await send(message)

        await self.app(scope, receive, with_headers)


def _short(value: object) -> object:
    # JSON-safe and short: NaN is not JSON, and a 30 MB string must not go back to the client
    if value is None or isinstance(value, int):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else repr(value)
    text = value if isinstance(value, str) else repr(value)
    return text if len(text) <= MAX_ECHO else f"{text[:MAX_ECHO]}... ({len(text)} characters)"


async def validation_error(_request: Request, exc: Exception) -> JSONResponse:
    """422 with the errors' locations and messages; inputs are cut short, so a 30 MB body is not sent back."""
    assert isinstance(exc, RequestValidationError)  # Starlette types every handler as one of Exception
    errors = exc.errors()
    detail = [{"type": e.get("type"), "loc": list(e.get("loc", ())), "msg": str(e.get("msg"))[:MAX_ECHO],
               **({"input": _short(e["input"])} if "input" in e else {})} for e in errors[:MAX_ERRORS]]
    if len(errors) > MAX_ERRORS:
        detail.append({"msg": f"... and {len(errors) - MAX_ERRORS} more errors"})
    return JSONResponse({"detail": detail}, status_code=422)


def lone_surrogate(value: object, where: str = "body") -> str | None:
    """Where in a decoded JSON value a string (or key) holds a lone UTF-16 surrogate, None if nowhere.

    JSON may spell one (``"\\ud800"``) and Python decodes it, but it is not Unicode text: nothing can store or
    send it as UTF-8.
    """
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:
            return where
        return None
    if isinstance(value, dict):
        for key, item in value.items():
            found = lone_surrogate(key, f"{where} key") or lone_surrogate(item, f"{where}.{str(key)[:40]}")
            if found:
                return found
    elif isinstance(value, list):
        for n, item in enumerate(value):
            if found := lone_surrogate(item, f"{where}[{n}]"):
                return found
    return None


def refuse_lone_surrogates(value: object, where: str = "body") -> None:
    """422 when :func:`lone_surrogate` finds one in ``value``."""
    if (found := lone_surrogate(value, where)) is not None:
        raise HTTPException(422, f"{found[:MAX_ECHO]} holds a lone UTF-16 surrogate (\\ud800-\\udfff): "
                                 "not Unicode text")


class UnicodeJSONRequest(Request):
    """A request whose JSON body is refused (422) when it holds text that is not Unicode."""

    async def json(self) -> Any:
        """The decoded body, checked once."""
        if not hasattr(self, "_json"):
            data = json.loads(await self.body())
            refuse_lone_surrogates(data)
            self._json = data
        return self._json


def _query_names(dependant: Dependant) -> set[str]:
    """The query parameters a route takes, its dependencies' included."""
    names = {p.alias for p in dependant.query_params}
    for sub in dependant.dependencies:
        names |= _query_names(sub)
    return names


class CheckedRoute(APIRoute):
    """An API route that refuses query parameters it does not take and JSON text that is not Unicode (422).

    A filter the endpoint would ignore (``?since=...`` on a list) must not pass for one that was applied.
    """

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        """The route's handler behind the two checks."""
        handler = super().get_route_handler()
        taken = _query_names(self.dependant)

        async def checked(request: Request) -> Response:
            unknown = sorted(set(request.query_params) - taken)
            if unknown:
                allowed = ", ".join(sorted(taken)) or "none"
                raise HTTPException(422, f"unknown query parameter {_short(', '.join(unknown))}: this endpoint "
                                         f"takes {allowed}")
            return await handler(UnicodeJSONRequest(request.scope, request.receive))

        return checked
