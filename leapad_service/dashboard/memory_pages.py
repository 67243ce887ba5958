"""The memory pages: the table with filters and similarity search, a sample, edit, withdraw/restore, bulk, export."""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Annotated, Any
from urllib.parse import urlencode

from fastapi import APIRouter, Form, Request
from fastapi import Path as FastAPIPath
from fastapi.responses import RedirectResponse, Response, StreamingResponse

from leapad_service.chat_format.records import dump_record
from leapad_service.dashboard.run_index import read_entry
from leapad_service.dashboard.web import CsrfDep, Ctx, DashboardContext, LoginDep, PageError, render
from leapad_service.evaluation.results import frames_path, frames_retrieving
from leapad_service.memory.bank import SampleFilter, SampleNotFoundError
from leapad_service.memory.filters import MAX_TEXT, FilterError
from leapad_service.schemas import MetaAction, SampleSource, SearchHit

router = APIRouter()
#: database keys are signed 64-bit
SampleId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
PAGE = 50
DECISIONS = [a.value for a in MetaAction][:4]
_OFFSET = re.compile(r"^\d{1,12}$")


def _filter(q: Mapping[str, str | None]) -> SampleFilter:
    try:
        return SampleFilter.from_query(q)
    except FilterError as exc:
        raise PageError(422, str(exc)) from exc


@router.get("/memory")
def memory_page(request: Request, ctx: Ctx, login: LoginDep) -> Response:
    """The table: a page of samples, or the top 20 similar to a query."""
    q = dict(request.query_params)
    offset = int(q["offset"]) if _OFFSET.match(q.get("offset") or "") else 0
    filt = _filter(q)
    similar = q.get("similar") or None
    if similar:
        if len(similar) > MAX_TEXT:
            raise PageError(422, f"similar must be at most {MAX_TEXT} characters")
        hits = ctx.bank.search(similar, 20, filt)
        total, nxt = len(hits), None
    else:
        items, total = ctx.bank.list(filt, offset=offset, limit=PAGE)
        hits = [SearchHit(sample=s, score=0.0) for s in items]
        nxt = urlencode({**q, "offset": offset + PAGE}) if offset + PAGE < total else None
    prev = urlencode({**q, "offset": max(offset - PAGE, 0)}) if offset > 0 else None
    query = urlencode({k: v for k, v in q.items() if k not in ("offset", "similar")})
    return render("memory.html", login, rows=hits, total=total, f=q, similar=similar, next=nxt, prev=prev,
                  query=query, sources=[s.value for s in SampleSource], decisions=DECISIONS)


def _retrieved_by(ctx: DashboardContext, sample_id: int) -> tuple[list[dict[str, Any]], str | None]:
    """The decisions that used the sample, each with its run's case (None where the run cannot tell), or why
    they cannot be listed."""
    try:
        hits = frames_retrieving(ctx.runs_root, sample_id)
    except (OSError, ValueError) as exc:  # a frame log cut mid-line, or not text
        return [], f"a frame log below the runs root is damaged, so the decisions that used it are unknown: {exc}"
    cases: dict[Any, dict[str, str]] = {}  # run folder -> {frame log name: case}, each results.json read once
    out = []
    for run, stem, frame in hits:
        if run not in cases:
            doc = read_entry(ctx.runs_root, run).doc
            cases[run] = {frames_path(run, c.case).stem: c.case for c in doc.cases} if doc else {}
        out.append({"run": run.relative_to(ctx.runs_root).as_posix(), "case": cases[run].get(stem), "name": stem,
                    "time": frame["time"]})
    return out, None


@router.get("/memory/{sample_id}")
def sample_page(ctx: Ctx, login: LoginDep, sample_id: SampleId) -> Response:
    """One sample with its provenance and the decisions that retrieved it."""
    try:
        s = ctx.bank.get(sample_id)
    except SampleNotFoundError as exc:
        raise PageError(404, f"no memory sample {sample_id}") from exc
    retrieved, unknown = _retrieved_by(ctx, sample_id)
    return render("sample.html", login, s=s, retrieved=retrieved, retrieved_unknown=unknown, decisions=DECISIONS)


@router.post("/memory/bulk")
async def bulk(request: Request, ctx: Ctx, _login: CsrfDep) -> Response:
    """Withdraw or restore the ticked samples."""
    form = await request.form()
    ids = [int(i) for i in form.getlist("ids") if isinstance(i, str) and _OFFSET.match(i)]
    action = form.get("action")
    if action not in ("withdraw", "restore"):
        raise PageError(422, "action must be withdraw or restore")
    (ctx.bank.withdraw if action == "withdraw" else ctx.bank.restore)(ids)
    ctx.bank.flush()
    return RedirectResponse("/admin/memory?withdrawn=include", status_code=303)


@router.post("/memory/{sample_id}/edit")
def edit_one(ctx: Ctx, _login: CsrfDep, sample_id: SampleId, decision: str = Form(...),
             caption: str = Form(..., max_length=10_000), reasoning: str = Form(..., max_length=100_000)) -> Response:
    """Save a new decision, caption (re-embedded) and reasoning."""
    if decision not in DECISIONS or not caption.strip() or not reasoning.strip():
        raise PageError(422, "decision must be a meta-action; caption and reasoning must not be empty")
    try:
        ctx.bank.edit(sample_id, decision=decision, caption=caption.strip(), reasoning=reasoning.strip())
    except SampleNotFoundError as exc:
        raise PageError(404, f"no memory sample {sample_id}") from exc
    ctx.bank.flush()
    return RedirectResponse(f"/admin/memory/{sample_id}", status_code=303)


@router.post("/memory/{sample_id}/{action}")
def withdraw_or_restore(ctx: Ctx, _login: CsrfDep, sample_id: SampleId, action: str) -> Response:
    """Withdraw or restore one sample."""
    if action not in ("withdraw", "restore"):
        raise PageError(404, "no such action")
    (ctx.bank.withdraw if action == "withdraw" else ctx.bank.restore)([sample_id])
    ctx.bank.flush()
    return RedirectResponse(f"/admin/memory/{sample_id}", status_code=303)


@router.get("/memory-export")
def export(request: Request, ctx: Ctx, _login: LoginDep) -> Response:
    """The filtered set as chat-format JSONL."""
    filt = _filter(dict(request.query_params))
    return StreamingResponse((dump_record(s) for s in ctx.bank.iter_samples(filt)), media_type="application/x-ndjson",
                             headers={"content-disposition": 'attachment; filename="memory.jsonl"'})
