"""Runs: start `leapad eval`/`accumulate` over cases inside the case roots, follow, stop, read results."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, HTTPException, Query

from leapad_service.api.deps import ApiKeyDep, CasesDep, Limit, Offset, ReadKeyDep, RunId, RunsDep
from leapad_service.api.models import Page, RunInfo, RunRequest
from leapad_service.api.security import CheckedRoute
from leapad_service.errors import NotFoundError

router = APIRouter(prefix="/v1/runs", tags=["runs"], route_class=CheckedRoute)


@router.post("", response_model=RunInfo, status_code=201, dependencies=[ApiKeyDep])
def start_run(runs: RunsDep, cases: CasesDep, req: RunRequest) -> RunInfo:
    """Start a run; every case must lie inside the configured case roots."""
    from leapad_service.agents.registry import agent_names

    if req.kind == "eval" and req.agent not in agent_names():
        raise HTTPException(422, f"unknown agent '{req.agent}'; choose one of: {', '.join(agent_names())}")
    paths = [cases.resolve(ref) for ref in req.cases]  # a case outside the roots: 422 (api.errors)
    return runs.start(req, paths)


@router.get("", response_model=Page, dependencies=[ReadKeyDep])
def list_runs(runs: RunsDep, offset: Offset = 0, limit: Limit = 50) -> Page:
    """Runs, newest first."""
    items, total = runs.list(offset, limit)
    return Page(items=items, total=total, offset=offset, limit=limit)


@router.get("/{run_id}", response_model=RunInfo, dependencies=[ReadKeyDep])
def get_run(runs: RunsDep, run_id: RunId) -> RunInfo:
    """A run's status, progress and summary (404 for no such run, as every route here: api.errors)."""
    return runs.info(run_id)


@router.post("/{run_id}/stop", response_model=RunInfo, dependencies=[ApiKeyDep])
def stop_run(runs: RunsDep, run_id: RunId) -> RunInfo:
    """Stop a run and every process it started."""
    runs.info(run_id)
    return runs.stop(run_id)


@router.get("/{run_id}/results", response_model=Page, dependencies=[ReadKeyDep])
def run_results(runs: RunsDep, run_id: RunId, offset: Offset = 0, limit: Limit = 50) -> Page:
    """A page of the run's per-case results (409 with what is wrong when its results file is damaged)."""
    runs.info(run_id)
    cases = runs.results(run_id)
    return Page(items=cases[offset:offset + limit], total=len(cases), offset=offset, limit=limit)


@router.get("/{run_id}/frames", response_model=Page, dependencies=[ReadKeyDep])
def run_frames(runs: RunsDep, run_id: RunId, case: Annotated[str, Query(min_length=1, max_length=1024)],
               offset: Offset = 0, limit: Limit = 100) -> Page:
    """A page of one case's recorded decisions (409 with what is wrong when its frame log is damaged)."""
    info = runs.info(run_id)
    frames = runs.frames(info.id, case)
    if not frames:
        raise NotFoundError(f"no frames for case {case[:200]} in run {run_id}")
    return Page(items=frames[offset:offset + limit], total=len(frames), offset=offset, limit=limit)
