"""The memory bank: list, read, create, edit, delete, search, withdraw/restore, stats, export and import."""

from __future__ import annotations

import json
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from fastapi.responses import Response, StreamingResponse
from pydantic import FiniteFloat
from starlette.concurrency import run_in_threadpool

from leapad_service.api.deps import ApiKeyDep, BankDep, Limit, Offset, ReadKeyDep, SampleId
from leapad_service.api.models import ChangedResponse, EditRequest, IdsRequest, ImportResponse, Page, SearchRequest
from leapad_service.api.security import CheckedRoute, lone_surrogate, refuse_lone_surrogates
from leapad_service.chat_format.records import ImportFormatError, dump_record, parse_jsonl
from leapad_service.memory.bank import MemoryBank, SampleFilter, SampleNotFoundError
from leapad_service.memory.filters import MAX_TEXT, MAX_TOWN
from leapad_service.schemas import MemorySample, MemorySampleIn, MetaAction, SampleSource, SearchHit

router = APIRouter(tags=["memory"], route_class=CheckedRoute)
Withdrawn = Literal["exclude", "include", "only"]
Town = Annotated[str | None, Query(max_length=MAX_TOWN)]
Text = Annotated[str | None, Query(max_length=MAX_TEXT)]


def _filter(**q: object) -> SampleFilter:
    # a FilterError answers 422 with its message (api.errors), as a missing sample answers 404
    return SampleFilter.from_query({k: None if v is None else str(getattr(v, "value", v)) for k, v in q.items()})


@router.get("/v1/memory", response_model=Page, dependencies=[ReadKeyDep])
def list_memory(bank: BankDep, offset: Offset = 0, limit: Limit = 50, town: Town = None,
                source: SampleSource | None = None, decision: MetaAction | None = None,
                withdrawn: Withdrawn = "exclude", text: Text = None, min_ds: FiniteFloat | None = None,
                max_ds: FiniteFloat | None = None) -> Page:
    """A page of samples matching the filters, newest first."""
    filt = _filter(town=town, source=source, decision=decision, withdrawn=withdrawn, text=text, min_ds=min_ds,
                   max_ds=max_ds)
    items, total = bank.list(filt, offset, limit)
    return Page(items=items, total=total, offset=offset, limit=limit)


@router.get("/v1/memory/stats", dependencies=[ReadKeyDep])
def memory_stats(bank: BankDep) -> dict[str, Any]:
    """Counts per town, decision and source; the encoder and the index state."""
    return bank.stats()


@router.get("/v1/memory/{sample_id}", response_model=MemorySample, dependencies=[ReadKeyDep])
def get_sample(bank: BankDep, sample_id: SampleId) -> MemorySample:
    """One sample."""
    return bank.get(sample_id)


@router.post("/v1/memory", response_model=MemorySample, status_code=201, dependencies=[ApiKeyDep])
def create_sample(bank: BankDep, sample: MemorySampleIn) -> MemorySample:
    """Store one sample (embedded and indexed)."""
    [sample_id] = bank.add([sample])
    bank.flush()
    return bank.get(sample_id)


@router.patch("/v1/memory/{sample_id}", response_model=MemorySample, dependencies=[ApiKeyDep])
def edit_sample(bank: BankDep, sample_id: SampleId, req: EditRequest) -> MemorySample:
    """Change reasoning, decision or caption (a new caption is re-embedded)."""
    out = bank.edit(sample_id, reasoning=req.reasoning, decision=req.decision.value if req.decision else None,
                    caption=req.caption)
    bank.flush()
    return out


@router.delete("/v1/memory/{sample_id}", status_code=204, dependencies=[ApiKeyDep])
def delete_sample(bank: BankDep, sample_id: SampleId) -> Response:
    """Remove a sample for good."""
    if not bank.delete([sample_id]):
        raise SampleNotFoundError(f"no memory sample {sample_id}")
    bank.flush()
    return Response(status_code=204)


@router.post("/v1/memory/search", response_model=list[SearchHit], dependencies=[ReadKeyDep])
def search(bank: BankDep, req: SearchRequest) -> list[SearchHit]:
    """Top-k samples by cosine similarity of the caption embeddings."""
    return bank.search(req.query, req.k, SampleFilter(town=req.town, source=req.source,
                                                      include_withdrawn=req.include_withdrawn))


@router.post("/v1/memory/withdraw", response_model=ChangedResponse, dependencies=[ApiKeyDep])
def withdraw(bank: BankDep, req: IdsRequest) -> ChangedResponse:
    """Withdraw samples (kept, never retrieved)."""
    n = bank.withdraw(req.ids)
    bank.flush()
    return ChangedResponse(changed=n)


@router.post("/v1/memory/restore", response_model=ChangedResponse, dependencies=[ApiKeyDep])
def restore(bank: BankDep, req: IdsRequest) -> ChangedResponse:
    """Undo withdrawals."""
    n = bank.restore(req.ids)
    bank.flush()
    return ChangedResponse(changed=n)


@router.get("/v1/memory-export", response_class=StreamingResponse, dependencies=[ApiKeyDep])
def export(bank: BankDep, town: Town = None, source: SampleSource | None = None,
           decision: MetaAction | None = None, withdrawn: Withdrawn = "exclude") -> StreamingResponse:
    """The matching samples as chat-format JSONL, streamed."""
    filt = _filter(town=town, source=source, decision=decision, withdrawn=withdrawn)
    return StreamingResponse((dump_record(s) for s in bank.iter_samples(filt)), media_type="application/x-ndjson")


@router.post("/v1/memory-import", response_model=ImportResponse, dependencies=[ApiKeyDep])
async def import_jsonl(bank: BankDep, request: Request) -> ImportResponse:
    """Import chat-format JSONL; the whole body is checked first, a bad line imports nothing."""
    text = (await request.body()).decode("utf-8", errors="replace")
    return await run_in_threadpool(_import, bank, text)


def _import(bank: MemoryBank, text: str) -> ImportResponse:
    try:  # an ImportFormatError answers 422, "nothing imported: " and its message (api.errors)
        samples = list(parse_jsonl(text))
    except UnicodeEncodeError as exc:  # the chat format hashes its text: a lone surrogate stops it there
        raise ImportFormatError(f"{_surrogate_line(text)} holds a lone UTF-16 surrogate (\\ud800-\\udfff): "
                                "not Unicode text") from exc
    for n, sample in enumerate(samples, 1):
        refuse_lone_surrogates(sample.model_dump(mode="python"), f"nothing imported: record {n}")
    _, added = bank.add_counted(samples)
    bank.flush()
    return ImportResponse(read=len(samples), added=added)


def _surrogate_line(text: str) -> str:
    """Which line of an import holds a lone surrogate (the first)."""
    for n, line in enumerate(text.split("\n"), start=1):
        try:
            if line.strip() and lone_surrogate(json.loads(line)):
                return f"line {n}"
        except ValueError:
            continue
    return "a line"
