"""Case bundles: upload a zip of a .sumocfg and its files so runs can use a city of one's own."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, Query, Request
from starlette.concurrency import run_in_threadpool

from leapad_service.api.cases import BUNDLE_NAME
from leapad_service.api.deps import ApiKeyDep, CasesDep, SettingsDep
from leapad_service.api.models import CaseUpload
from leapad_service.api.security import CheckedRoute

router = APIRouter(prefix="/v1/cases", tags=["cases"], route_class=CheckedRoute)


@router.post("", response_model=CaseUpload, status_code=201, dependencies=[ApiKeyDep],
             openapi_extra={"requestBody": {"required": True, "content": {"application/octet-stream": {
                 "schema": {"type": "string", "format": "binary"}}}}})
async def upload_case(request: Request, cases: CasesDep, settings: SettingsDep,
                      name: Annotated[str, Query(pattern=BUNDLE_NAME.pattern)]) -> CaseUpload:
    """Upload a zip bundle (the body, up to LEAPAD_API__MAX_UPLOAD_BYTES); every case in it is validated with the
    case loader before it is accepted (422 with why not; 409 for a name taken: api.errors). Returns the case paths
    a run can name."""
    with tempfile.NamedTemporaryFile(dir=cases.uploads, prefix=".zip-", suffix=".zip") as tmp:
        async for chunk in request.stream():  # the body limit counts these bytes as they arrive
            tmp.write(chunk)
        tmp.flush()
        configs = await run_in_threadpool(cases.accept_bundle, Path(tmp.name), name, settings.api)
    return CaseUpload(name=name, cases=[str(c) for c in configs])
