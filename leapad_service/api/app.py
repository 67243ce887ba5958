"""The API app: state, middleware, routers, offline docs and the dashboard, for one Settings object."""

from __future__ import annotations

from pathlib import Path
from typing import TypedDict

from fastapi import FastAPI
from fastapi.exceptions import RequestValidationError
from uvicorn.middleware.proxy_headers import ProxyHeadersMiddleware

from leapad_service import __version__
from leapad_service.api.cases import CaseRoots
from leapad_service.api.deps import ApiState
from leapad_service.api.docs import add_docs
from leapad_service.api.errors import add_error_handlers
from leapad_service.api.routes import cases, experiments, health, jobs, memory, runs
from leapad_service.api.runs import RunsService
from leapad_service.api.security import SecurityHeaders, validation_error
from leapad_service.config import Settings
from leapad_service.dashboard import include_dashboard
from leapad_service.dashboard.web import DashboardContext
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank


class ServerOptions(TypedDict):
    """The keyword arguments of uvicorn.run that :data:`SERVER_OPTIONS` sets."""

    proxy_headers: bool


#: uvicorn options the API is served with: the app alone decides which proxies to believe (see create_app)
SERVER_OPTIONS: ServerOptions = {"proxy_headers": False}


def create_app(settings: Settings) -> FastAPI:
    """The REST API and the dashboard over the configured memory bank, runs folder and case roots.

    Request bodies are limited while they stream (chunked ones too): LEAPAD_API__MAX_BODY_BYTES, and
    LEAPAD_API__MAX_UPLOAD_BYTES for case bundles. Runs recorded as running are reconciled on start.
    X-Forwarded-For is believed only from LEAPAD_API__TRUSTED_PROXIES (none by default); the server must run
    with its own proxy handling off (:data:`SERVER_OPTIONS`), or uvicorn would believe it from 127.0.0.1.
    """
    cfg = settings.api
    app = FastAPI(title="leapad-service API", version=__version__, docs_url=None, redoc_url=None,
                  max_body_size=cfg.max_body_bytes)
    bank = MemoryBank(settings.memory)
    state = ApiState(settings=settings, bank=bank, jobs=JobStore(bank), cases=CaseRoots(cfg),
                     runs=RunsService(bank.db, Path(cfg.runs_dir), settings))
    state.runs.reconcile()
    app.state.leapad = state
    app.add_middleware(SecurityHeaders)
    if cfg.trusted_proxies:
        app.add_middleware(ProxyHeadersMiddleware, trusted_hosts=cfg.trusted_proxies)
    app.add_exception_handler(RequestValidationError, validation_error)
    add_error_handlers(app)  # the project errors a route lets through: 404, 409, 422 with their message
    for part in (health, runs, experiments, memory, jobs):
        app.include_router(part.router)
    app.include_router(cases.router, max_body_size=cfg.max_upload_bytes)
    add_docs(app)
    include_dashboard(app, DashboardContext.build(settings, bank, state.jobs))
    return app
