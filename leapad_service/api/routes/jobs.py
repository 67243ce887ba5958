"""Reflection jobs: their state, event, history, result and errors (read-only)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Path, Query

from leapad_service.api.deps import JobsDep, Limit, Offset, ReadKeyDep
from leapad_service.api.models import Page
from leapad_service.api.security import CheckedRoute
from leapad_service.errors import NotFoundError
from leapad_service.jobs.store import JobStatus
from leapad_service.memory.models import ReflectionJobRow

router = APIRouter(prefix="/v1/jobs", tags=["jobs"], dependencies=[ReadKeyDep], route_class=CheckedRoute)
JobId = Annotated[str, Path(min_length=1, max_length=40)]


def job_view(row: ReflectionJobRow, full: bool = False) -> dict[str, Any]:
    """A job as JSON (``full`` adds its history)."""
    out = {"id": row.id, "run_id": row.run_id, "case": row.case, "status": row.status, "attempts": row.attempts,
           "error": row.error, "result": row.result, "created_at": row.created_at.isoformat(),
           "updated_at": row.updated_at.isoformat(),
           # an infraction, or for a blocked or timed-out episode its ending
           "event": row.event.get("infraction") or {k: row.event.get(k) for k in ("ending", "time", "waited_s")}}
    if full:
        out["history"] = row.event.get("history")
    return out


@router.get("", response_model=Page)
def list_jobs(jobs: JobsDep, offset: Offset = 0, limit: Limit = 50, status: JobStatus | None = None,
              run_id: Annotated[str | None, Query(max_length=64)] = None) -> Page:
    """Jobs, newest first."""
    rows = jobs.list(status, run_id, offset, limit)
    total = sum(jobs.counts().values()) if status is None and run_id is None else len(rows)
    return Page(items=[job_view(r) for r in rows], total=total, offset=offset, limit=limit)


@router.get("/{job_id}")
def get_job(jobs: JobsDep, job_id: JobId) -> dict[str, Any]:
    """One job with its history."""
    row = jobs.get(job_id)
    if row is None:
        raise NotFoundError(f"no job {job_id}")
    return job_view(row, full=True)
