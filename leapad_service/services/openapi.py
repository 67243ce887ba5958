"""OpenAPI documentation of the hot endpoints, which are answered in front of FastAPI (:mod:`.fast_paths`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

_REF = "#/components/schemas/{model}"


@dataclass(frozen=True)
class HotRoute:
    """What the document says of one hot POST endpoint."""

    request: type[BaseModel]
    reply: type[BaseModel]
    summary: str


def document_routes(app: FastAPI, routes: dict[str, HotRoute]) -> None:
    """Show ``routes`` (path -> its request and reply models) in ``app``'s OpenAPI document.

    FastAPI never sees these endpoints (they are answered before it), so their operations are added here.
    """
    generate = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        doc = generate()
        models = {m for r in routes.values() for m in (r.request, r.reply)}
        refs, defs = models_json_schema([(m, "validation") for m in sorted(models, key=lambda m: m.__name__)],
                                        ref_template=_REF)
        schemas = doc.setdefault("components", {}).setdefault("schemas", {})
        for name, schema in defs.get("$defs", {}).items():
            schemas.setdefault(name, schema)
        for path, route in routes.items():
            reply = {"content": {"application/json": {"schema": refs[(route.reply, "validation")]}}}
            doc.setdefault("paths", {})[path] = {"post": {
                "summary": route.summary,
                "requestBody": {"required": True,
                                "content": {"application/json": {"schema": refs[(route.request, "validation")]}}},
                "responses": {"200": {"description": "the answer", **reply},
                              "413": {"description": "request body over the limit"},
                              "422": {"description": "the body is not valid JSON of the request's schema"}},
            }}
        app.openapi_schema = doc
        return doc

    app.openapi = openapi  # type: ignore[method-assign]
