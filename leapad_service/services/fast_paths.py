"""The services' hot endpoints as plain ASGI, in front of the FastAPI app that serves the rest.

A decision call is a few hundred microseconds of work; FastAPI's route resolution, dependency solving and
middleware stack add about 0.1 ms to it on an idle machine, and more in the closed loop, where the service
wakes with cold caches between decisions. So a POST to a hot path is read (bounded while streaming),
handed to its handler and answered here; another method on a hot path gets 405; everything else
(health, the OpenAPI document) goes to the FastAPI app, which also documents the hot paths.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Awaitable, Callable, MutableMapping
from typing import Any

from fastapi import FastAPI
from pydantic import BaseModel, ValidationError
from pydantic_core import from_json

from leapad_service.errors import ServiceError

log = logging.getLogger(__name__)

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
#: a hot endpoint: the request body in, the reply body (JSON) out; raises :class:`BodyError` for a 4xx
Handler = Callable[[bytes], Awaitable[bytes]]


class BodyError(ServiceError):
    """A request the service refuses: the status and a JSON-able detail (never the request's own values)."""

    def __init__(self, status: int, detail: Any) -> None:
        super().__init__(status, detail)
        self.status, self.detail = status, detail


def parse(model: type[BaseModel], body: bytes) -> Any:
    """``body`` validated as ``model`` in one pass of pydantic-core's JSON parser; 422 when it is not, with the
    errors' locations and messages but never the input that failed (it may hold secrets). ``NaN`` and
    ``Infinity``, which pydantic's parser reads as floats, are refused: no observation or scene has them, and a
    NaN distance or speed compares false with every bound a decision checks."""
    if b"NaN" in body or b"Infinity" in body:  # the strict parse only where the tokens appear (a string may hold them)
        try:
            from_json(body, allow_inf_nan=False)
        except ValueError as exc:
            raise BodyError(422, "the body is not JSON with finite numbers (NaN and Infinity are refused)") from exc
    try:
        return model.model_validate_json(body)
    except ValidationError as exc:
        raise BodyError(422, list(exc.errors(include_url=False, include_input=False, include_context=False))) from exc


class FastPaths:
    """ASGI app: POSTs to ``handlers``' paths are answered directly, anything else by ``app``."""

    def __init__(self, app: FastAPI, handlers: dict[str, Handler], limit: int) -> None:
        self.app = app  #: the FastAPI app behind (health, OpenAPI document, other methods)
        self.handlers = handlers
        self.limit = limit  #: largest request body [bytes]

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        handler = self.handlers.get(scope.get("path", "")) if scope["type"] == "http" else None
        if handler is None:
            await self.app(scope, receive, send)
            return
        if scope.get("method") != "POST":
            await _respond(send, 405, b'{"detail":"Method Not Allowed"}', [(b"allow", b"POST")])
            return
        try:
            reply = await handler(await self._body(scope, receive))
        except BodyError as exc:
            await _respond(send, exc.status, json.dumps({"detail": exc.detail}).encode())
            return
        except Exception:  # a failed decision is the service's fault: logged here, a 500 to the caller
            log.exception("%s failed", scope.get("path"))
            await _respond(send, 500, b'{"detail":"Internal Server Error"}')
            return
        await _respond(send, 200, reply)

    async def _body(self, scope: Scope, receive: Receive) -> bytes:
        for name, value in scope.get("headers", ()):
            if name == b"content-length" and value.isdigit() and int(value) > self.limit:
                raise BodyError(413, f"request body over {self.limit} bytes")
        chunks, size, more = [], 0, True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                raise BodyError(400, "the client left before its request was read")
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.limit:  # without (or despite) a Content-Length: the limit holds while streaming
                raise BodyError(413, f"request body over {self.limit} bytes")
            chunks.append(chunk)
            more = message.get("more_body", False)
        return b"".join(chunks)


async def _respond(send: Send, status: int, body: bytes, extra: list[tuple[bytes, bytes]] | None = None) -> None:
    headers = [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()), *(extra or [])]
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body})
