"""Liveness, readiness (the database answers) and Prometheus-style metrics."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException
from fastapi.responses import PlainTextResponse

from leapad_service import __version__
from leapad_service.api.deps import BankDep, JobsDep, ReadKeyDep, RunsDep
from leapad_service.api.security import CheckedRoute

router = APIRouter(tags=["health"], route_class=CheckedRoute)


@router.get("/health")
def health() -> dict[str, str]:
    """The process is up."""
    return {"status": "ok", "version": __version__}


@router.get("/ready")
def ready(bank: BankDep) -> dict[str, str]:
    """The memory bank's database answers."""
    try:
        bank.revision()
    except Exception as exc:  # the database is what readiness is about
        raise HTTPException(503, f"memory bank not reachable: {type(exc).__name__}") from exc
    return {"status": "ready"}


@router.get("/metrics", response_class=PlainTextResponse, dependencies=[ReadKeyDep])
def metrics(bank: BankDep, jobs: JobsDep, runs: RunsDep) -> str:
    """Sample, job and run counts in the Prometheus text format."""
    stats = bank.stats()
    lines = [f"leapad_memory_samples {stats['samples']}", f"leapad_memory_withdrawn {stats['withdrawn']}",
             f"leapad_index_vectors {stats['index']['vectors']}"]
    lines += [f'leapad_reflection_jobs{{status="{k}"}} {v}' for k, v in jobs.counts().items()]
    lines.append(f"leapad_runs {runs.count()}")
    return "\n".join(lines) + "\n"
