"""Dependencies of the API's routes: the shared state, the bank, the jobs, the runs, and the key checks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from fastapi import Depends, HTTPException, Query, Request, Security
from fastapi import Path as FastAPIPath
from fastapi.security import APIKeyHeader

from leapad_service.api.cases import CaseRoots
from leapad_service.api.models import MAX_LIMIT
from leapad_service.api.runs import RunsService
from leapad_service.api.security import key_matches
from leapad_service.config import Settings
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank


@dataclass
class ApiState:
    """What the routes share; built once per app."""

    settings: Settings
    bank: MemoryBank
    jobs: JobStore
    runs: RunsService
    cases: CaseRoots


def get_state(request: Request) -> ApiState:
    """The app's state."""
    state: ApiState = request.app.state.leapad  # Starlette's State holds Any; create_app put an ApiState there
    return state


StateDep = Annotated[ApiState, Depends(get_state)]


def get_settings(state: StateDep) -> Settings:
    """The settings the app was built with."""
    return state.settings


def get_bank(state: StateDep) -> MemoryBank:
    """The memory bank."""
    return state.bank


def get_jobs(state: StateDep) -> JobStore:
    """The reflection jobs table."""
    return state.jobs


def get_runs(state: StateDep) -> RunsService:
    """The runs service."""
    return state.runs


def get_cases(state: StateDep) -> CaseRoots:
    """The case roots and uploads."""
    return state.cases


BankDep = Annotated[MemoryBank, Depends(get_bank)]
JobsDep = Annotated[JobStore, Depends(get_jobs)]
RunsDep = Annotated[RunsService, Depends(get_runs)]
CasesDep = Annotated[CaseRoots, Depends(get_cases)]
SettingsDep = Annotated[Settings, Depends(get_settings)]

#: the key travels in X-API-Key; declared as a security scheme, so /docs offers an "Authorize" button
KeyHeader = Annotated[str | None, Security(APIKeyHeader(name="X-API-Key", auto_error=False))]


def require_write_key(state: StateDep, x_api_key: KeyHeader = None) -> None:
    """Writes need the API key; without a configured key they are refused."""
    expected = state.settings.api.api_key.get_secret_value()
    if not expected:
        raise HTTPException(403, "mutating endpoints are disabled: configure LEAPAD_API__API_KEY")
    if not key_matches(x_api_key, expected):
        raise HTTPException(401, "missing or wrong X-API-Key")


def require_read_key(state: StateDep, x_api_key: KeyHeader = None) -> None:
    """Reads need the read key or the API key, unless LEAPAD_API__PUBLIC_READ is on."""
    cfg = state.settings.api
    if cfg.public_read:
        return
    keys = (cfg.api_key.get_secret_value(), cfg.read_key.get_secret_value())
    if not any(keys):
        raise HTTPException(403, "reads are disabled: configure LEAPAD_API__API_KEY or LEAPAD_API__READ_KEY "
                                 "(or LEAPAD_API__PUBLIC_READ=true)")
    if not key_matches(x_api_key, *keys):
        raise HTTPException(401, "missing or wrong X-API-Key")


ApiKeyDep = Depends(require_write_key)
ReadKeyDep = Depends(require_read_key)

Offset = Annotated[int, Query(ge=0, le=2**62)]
Limit = Annotated[int, Query(ge=1, le=MAX_LIMIT)]
SampleId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
RunId = Annotated[str, FastAPIPath(min_length=1, max_length=32, pattern=r"^[A-Za-z0-9]+$")]
