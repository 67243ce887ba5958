"""Experiments: start `leapad experiment loop|gate` as a run over cases inside the case roots; it is followed,
listed and stopped as every run is (/v1/runs)."""

from __future__ import annotations

from fastapi import APIRouter

from leapad_service.api.deps import ApiKeyDep, CasesDep, RunsDep
from leapad_service.api.models import ExperimentRequest, RunInfo
from leapad_service.api.security import CheckedRoute

router = APIRouter(prefix="/v1/experiments", tags=["runs"], route_class=CheckedRoute)


@router.post("", response_model=RunInfo, status_code=201, dependencies=[ApiKeyDep])
def start_experiment(runs: RunsDep, cases: CasesDep, req: ExperimentRequest) -> RunInfo:
    """Start an experiment as a run with the server's System I model and bank (422 without a model); every
    case must lie inside the configured case roots."""
    paths = [cases.resolve(ref) for ref in req.cases]  # a case outside the roots: 422 (api.errors)
    return runs.start_experiment(req, paths)
