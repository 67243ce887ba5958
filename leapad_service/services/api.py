"""The public REST API: runs, the memory bank, reflection jobs, health and metrics (OpenAPI at /docs).

Runs are `leapad eval` / `leapad accumulate` subprocesses (one SUMO per process, like every worker), so a run
can be stopped by terminating it and its progress is whatever its results.json says. Mutating endpoints need
the API key (``X-API-Key``, compared in constant time); without a configured key they are refused.
"""

from __future__ import annotations

import hmac
import json
import subprocess
import sys
import uuid
from pathlib import Path
from typing import Annotated, Literal

from fastapi import Depends, FastAPI, Header, HTTPException, Query, Request
from fastapi import Path as FastAPIPath
from fastapi.responses import JSONResponse, PlainTextResponse, Response
from pydantic import BaseModel, Field

from leapad_service import __version__
from leapad_service.config import Settings
from leapad_service.jobs.store import JobStatus, JobStore
from leapad_service.memory.bank import MemoryBank, SampleFilter, SampleNotFoundError
from leapad_service.memory.portable import ImportFormatError, from_chat_record, to_chat_record
from leapad_service.schemas import MemorySample, MemorySampleIn, MetaAction, SampleSource, SearchHit

MAX_LIMIT = 500
Offset = Annotated[int, Query(ge=0, le=2**62)]
#: a database key: SQLite and PostgreSQL keys are signed 64-bit
SampleId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
Limit = Annotated[int, Query(ge=1, le=MAX_LIMIT)]


class Page(BaseModel):
    """A page of a list."""

    items: list
    total: int
    offset: int
    limit: int


class RunRequest(BaseModel):
    """Start an evaluation or an accumulation over cases."""

    kind: Literal["eval", "accumulate"] = "eval"
    cases: list[str] = Field(min_length=1, max_length=10_000)
    agent: str = "analytic"
    seed: int | None = None
    workers: int = Field(1, ge=1, le=64)


class RunInfo(BaseModel):
    """A run's state and progress."""

    id: str
    kind: str
    agent: str
    status: Literal["running", "finished", "failed", "stopped"]
    done: int
    total: int
    summary: dict | None = None


class IdsRequest(BaseModel):
    """Samples to withdraw or restore."""

    ids: list[Annotated[int, Field(ge=1, le=2**63 - 1)]] = Field(min_length=1, max_length=10_000)


class SearchRequest(BaseModel):
    """A similarity search."""

    query: str = Field(min_length=1, max_length=10_000)
    k: int = Field(3, ge=1, le=100)
    town: str | None = None
    source: SampleSource | None = None
    include_withdrawn: bool = False


class EditRequest(BaseModel):
    """New reasoning, decision or caption for a sample."""

    reasoning: str | None = Field(None, min_length=1)
    decision: MetaAction | None = None
    caption: str | None = Field(None, min_length=1)


def api_app(settings: Settings) -> FastAPI:
    """The API app over the configured memory bank and runs folder."""
    cfg = settings.api
    app = FastAPI(title="leapad-service API", version=__version__)
    bank = MemoryBank(settings.memory)
    jobs = JobStore(bank)
    runs_dir = Path(cfg.runs_dir)
    runs_dir.mkdir(parents=True, exist_ok=True)
    procs: dict[str, subprocess.Popen] = {}

    @app.middleware("http")
    async def limit_body(request: Request, call_next):
        size = request.headers.get("content-length")
        if size is not None and (not size.isdigit() or int(size) > cfg.max_body_bytes):
            return JSONResponse({"detail": f"request body over {cfg.max_body_bytes} bytes"}, status_code=413)
        return await call_next(request)

    def require_key(x_api_key: Annotated[str | None, Header()] = None) -> None:
        expected = cfg.api_key.get_secret_value()
        if not expected:
            raise HTTPException(403, "mutating endpoints are disabled: configure LEAPAD_API__API_KEY")
        if x_api_key is None or not hmac.compare_digest(x_api_key.encode(), expected.encode()):
            raise HTTPException(401, "missing or wrong X-API-Key")

    Auth = Depends(require_key)

    # --- health ----------------------------------------------------------------------------------------------
    @app.get("/health")
    def health() -> dict:
        return {"status": "ok", "version": __version__}

    @app.get("/ready")
    def ready() -> dict:
        try:
            bank.revision()
        except Exception as exc:  # the database is what readiness is about
            raise HTTPException(503, f"memory bank not reachable: {type(exc).__name__}") from exc
        return {"status": "ready"}

    @app.get("/metrics", response_class=PlainTextResponse)
    def metrics() -> str:
        stats = bank.stats()
        lines = [f"leapad_memory_samples {stats['samples']}", f"leapad_memory_withdrawn {stats['withdrawn']}"]
        lines += [f'leapad_reflection_jobs{{status="{k}"}} {v}' for k, v in jobs.counts().items()]
        lines.append(f"leapad_runs {len(list(runs_dir.glob('*/run.json')))}")
        return "\n".join(lines) + "\n"

    # --- runs ------------------------------------------------------------------------------------------------
    def run_info(run_id: str) -> RunInfo:
        meta_path = runs_dir / run_id / "run.json"
        if not meta_path.is_file():
            raise HTTPException(404, f"no run {run_id}")
        meta = json.loads(meta_path.read_text())
        results = runs_dir / run_id / "results.json"
        done, summary = 0, None
        if results.is_file():
            doc = json.loads(results.read_text())
            done, summary = len(doc.get("cases", [])), doc.get("summary")
        proc = procs.get(run_id)
        status = meta.get("status", "running")
        if proc is not None and status == "running":
            code = proc.poll()
            if code is not None:
                status = "finished" if code in (0, 1) else "failed"
                meta["status"] = status
                meta_path.write_text(json.dumps(meta))
        return RunInfo(id=run_id, kind=meta["kind"], agent=meta["agent"], status=status, done=done,
                       total=meta["total"], summary=summary)

    @app.post("/v1/runs", response_model=RunInfo, status_code=201, dependencies=[Auth])
    def start_run(req: RunRequest) -> RunInfo:
        from leapad_service.decision.registry import agent_names

        if req.kind == "eval" and req.agent not in agent_names():
            raise HTTPException(422, f"unknown agent '{req.agent}'; choose one of: {', '.join(agent_names())}")
        run_id = uuid.uuid4().hex[:12]
        out = runs_dir / run_id
        out.mkdir(parents=True)
        cmd = [sys.executable, "-m", "leapad_service.cli", req.kind, *req.cases, "--out", str(out),
               "--workers", str(req.workers)]
        if req.kind == "eval":
            cmd += ["--agent", req.agent]
        else:
            cmd += ["--memory", settings.memory.url, "--run-id", run_id]
        if req.seed is not None:
            cmd += ["--seed", str(req.seed)]
        (out / "run.json").write_text(json.dumps({"kind": req.kind, "agent": req.agent if req.kind == "eval"
                                                  else "analytic", "total": len(req.cases), "status": "running",
                                                  "cases": req.cases}))
        log = (out / "run.log").open("w")
        procs[run_id] = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        return run_info(run_id)

    @app.get("/v1/runs", response_model=Page)
    def list_runs(offset: Offset = 0, limit: Limit = 50) -> Page:
        ids = sorted((p.parent.name for p in runs_dir.glob("*/run.json")), reverse=True)
        return Page(items=[run_info(i) for i in ids[offset:offset + limit]], total=len(ids), offset=offset,
                    limit=limit)

    @app.get("/v1/runs/{run_id}", response_model=RunInfo)
    def get_run(run_id: str) -> RunInfo:
        return run_info(_safe(run_id))

    @app.post("/v1/runs/{run_id}/stop", response_model=RunInfo, dependencies=[Auth])
    def stop_run(run_id: str) -> RunInfo:
        info = run_info(_safe(run_id))
        proc = procs.get(run_id)
        if proc is not None and proc.poll() is None:
            proc.terminate()
            proc.wait(timeout=30)
            meta_path = runs_dir / run_id / "run.json"
            meta = json.loads(meta_path.read_text())
            meta["status"] = "stopped"
            meta_path.write_text(json.dumps(meta))
            info = run_info(run_id)
        return info

    @app.get("/v1/runs/{run_id}/results", response_model=Page)
    def run_results(run_id: str, offset: Offset = 0, limit: Limit = 50) -> Page:
        run_info(_safe(run_id))
        path = runs_dir / run_id / "results.json"
        cases = json.loads(path.read_text()).get("cases", []) if path.is_file() else []
        return Page(items=cases[offset:offset + limit], total=len(cases), offset=offset, limit=limit)

    @app.get("/v1/runs/{run_id}/frames", response_model=Page)
    def run_frames(run_id: str, case: Annotated[str, Query(min_length=1)], offset: Offset = 0,
                   limit: Limit = 100) -> Page:
        from leapad_service.evaluation.results import frames_file_name
        from leapad_service.sim.case import case_id_of

        run_info(_safe(run_id))
        path = runs_dir / run_id / "frames" / frames_file_name(case_id_of(case))
        if not path.is_file():
            raise HTTPException(404, f"no frames for case {case} in run {run_id}")
        lines = path.read_text().splitlines()
        return Page(items=[json.loads(x) for x in lines[offset:offset + limit]], total=len(lines),
                    offset=offset, limit=limit)

    # --- memory ----------------------------------------------------------------------------------------------
    def filt(town=None, source=None, decision=None, withdrawn="exclude", text=None, min_ds=None, max_ds=None):
        return SampleFilter(town=town, source=source, decision=decision.value if decision else None,
                            include_withdrawn=withdrawn == "include", withdrawn_only=withdrawn == "only",
                            text=text, min_route_ds=min_ds, max_route_ds=max_ds)

    @app.get("/v1/memory", response_model=Page)
    def list_memory(offset: Offset = 0, limit: Limit = 50, town: str | None = None,
                    source: SampleSource | None = None, decision: MetaAction | None = None,
                    withdrawn: Literal["exclude", "include", "only"] = "exclude", text: str | None = None,
                    min_ds: float | None = None, max_ds: float | None = None) -> Page:
        items, total = bank.list(filt(town, source, decision, withdrawn, text, min_ds, max_ds), offset, limit)
        return Page(items=items, total=total, offset=offset, limit=limit)

    @app.get("/v1/memory/stats")
    def memory_stats() -> dict:
        return bank.stats()

    @app.get("/v1/memory/{sample_id}", response_model=MemorySample)
    def get_sample(sample_id: SampleId) -> MemorySample:
        try:
            return bank.get(sample_id)
        except SampleNotFoundError as exc:
            raise HTTPException(404, str(exc)) from exc

    @app.post("/v1/memory", response_model=MemorySample, status_code=201, dependencies=[Auth])
    def create_sample(sample: MemorySampleIn) -> MemorySample:
        [sample_id] = bank.add([sample])
        bank.flush()
        return bank.get(sample_id)

    @app.patch("/v1/memory/{sample_id}", response_model=MemorySample, dependencies=[Auth])
    def edit_sample(sample_id: SampleId, req: EditRequest) -> MemorySample:
        try:
            out = bank.edit(sample_id, reasoning=req.reasoning,
                            decision=req.decision.value if req.decision else None, caption=req.caption)
        except SampleNotFoundError as exc:
            raise HTTPException(404, str(exc)) from exc
        bank.flush()
        return out

    @app.delete("/v1/memory/{sample_id}", status_code=204, dependencies=[Auth])
    def delete_sample(sample_id: SampleId) -> Response:
        if not bank.delete([sample_id]):
            raise HTTPException(404, f"no memory sample {sample_id}")
        bank.flush()
        return Response(status_code=204)

    @app.post("/v1/memory/search", response_model=list[SearchHit])
    def search(req: SearchRequest) -> list[SearchHit]:
        return bank.search(req.query, req.k, SampleFilter(town=req.town, source=req.source,
                                                          include_withdrawn=req.include_withdrawn))

    @app.post("/v1/memory/withdraw", dependencies=[Auth])
    def withdraw(req: IdsRequest) -> dict:
        n = bank.withdraw(req.ids)
        bank.flush()
        return {"changed": n}

    @app.post("/v1/memory/restore", dependencies=[Auth])
    def restore(req: IdsRequest) -> dict:
        n = bank.restore(req.ids)
        bank.flush()
        return {"changed": n}

    @app.get("/v1/memory-export", response_class=PlainTextResponse, dependencies=[Auth])
    def export(town: str | None = None, source: SampleSource | None = None, decision: MetaAction | None = None,
               withdrawn: Literal["exclude", "include", "only"] = "exclude") -> str:
        return "".join(json.dumps(to_chat_record(s), ensure_ascii=False) + "\n"
                       for s in bank.iter_samples(filt(town, source, decision, withdrawn)))

    @app.post("/v1/memory-import", dependencies=[Auth])
    async def import_jsonl(request: Request) -> dict:
        text = (await request.body()).decode("utf-8", errors="replace")
        samples = []
        for n, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                samples.append(from_chat_record(json.loads(line), f"line {n}"))
            except (json.JSONDecodeError, ImportFormatError, TypeError, AttributeError) as exc:
                raise HTTPException(422, f"nothing imported: line {n}: {exc}") from exc
        before = bank.count(SampleFilter(include_withdrawn=True))
        bank.add(samples)
        bank.flush()
        return {"read": len(samples), "added": bank.count(SampleFilter(include_withdrawn=True)) - before}

    # --- reflection jobs -------------------------------------------------------------------------------------
    @app.get("/v1/jobs", response_model=Page)
    def list_jobs(offset: Offset = 0, limit: Limit = 50, status: JobStatus | None = None,
                  run_id: str | None = None) -> Page:
        rows = jobs.list(status, run_id, offset, limit)
        total = sum(jobs.counts().values()) if status is None and run_id is None else len(rows)
        return Page(items=[_job(r) for r in rows], total=total, offset=offset, limit=limit)

    @app.get("/v1/jobs/{job_id}")
    def get_job(job_id: str) -> dict:
        row = jobs.get(job_id)
        if row is None:
            raise HTTPException(404, f"no job {job_id}")
        return _job(row, full=True)

    from leapad_service.dashboard.routes import mount_dashboard

    mount_dashboard(app, settings, bank, jobs)
    return app


def _safe(run_id: str) -> str:
    if not run_id.isalnum() or len(run_id) > 64:
        raise HTTPException(404, f"no run {run_id}")
    return run_id


def _job(row, full: bool = False) -> dict:
    out = {"id": row.id, "run_id": row.run_id, "case": row.case, "status": row.status, "attempts": row.attempts,
           "error": row.error, "result": row.result, "created_at": row.created_at.isoformat(),
           "updated_at": row.updated_at.isoformat(), "event": row.event.get("infraction")}
    if full:
        out["history"] = row.event.get("history")
    return out
