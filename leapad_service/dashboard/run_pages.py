"""The runs, a run's timeline with its replay, the reflection jobs and the charts."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any
from urllib.parse import quote, urlencode

from fastapi import APIRouter, Query
from fastapi import Path as PathParam
from fastapi.responses import Response

from leapad_service.dashboard.charts import bar_chart
from leapad_service.dashboard.replay import render_replay
from leapad_service.dashboard.run_index import RunEntry, find_run, list_runs, read_entry
from leapad_service.dashboard.web import Ctx, DashboardContext, LoginDep, PageError, render
from leapad_service.evaluation.results import RunDocument, read_frames

router = APIRouter()
Case = Annotated[str, Query(min_length=1, max_length=1024)]
Time = Annotated[float, Query(allow_inf_nan=False)]
CHART_RUNS = 20


@dataclass(frozen=True)
class Timeline:
    """A case's recorded decisions, or why there are none to show, and its replay, or why there is none."""

    frames: list[dict[str, Any]]
    damaged: str | None = None
    replay: str | None = None
    no_replay: str | None = None


def _entry(ctx: DashboardContext, run_id: str) -> RunEntry:
    folder = find_run(ctx.runs_root, run_id)
    if folder is None:
        raise PageError(404, "no such run")
    return read_entry(ctx.runs_root, folder)


def _readable(ctx: DashboardContext, run_id: str) -> tuple[RunEntry, RunDocument]:
    entry = _entry(ctx, run_id)
    if entry.doc is None:
        raise PageError(409, f"run {run_id}: {entry.damaged}")
    return entry, entry.doc


def _frames(entry: RunEntry, doc: RunDocument, case: str) -> list[dict[str, Any]]:
    """The case's frames; :class:`ValueError` (a JSON or encoding error) when its frame log is damaged."""
    if case not in {c.case for c in doc.cases}:
        raise PageError(404, "no such case in this run")
    frames = read_frames(entry.path, case)
    for f in frames:
        f.setdefault("memories", [])  # recorded before decisions listed their memories: none to link
    return frames


def nearest_scene(frames: list[dict[str, Any]], t: float) -> dict[str, Any] | None:
    """The frame with a recorded scene nearest ``t``, one at or before it preferred; None when none has a scene."""
    scenes = [f for f in frames if f.get("scene_data")]
    return min(scenes, key=lambda f: abs(f["time"] - t) + (0 if f["time"] <= t else 1000), default=None)


def _timeline(entry: RunEntry, doc: RunDocument, case: str, t: float | None) -> Timeline:
    try:
        frames = _frames(entry, doc, case)
    except ValueError as exc:
        return Timeline([], damaged=f"this case's frame log is damaged: {exc}")
    if not frames:
        return Timeline([], no_replay="no decisions were recorded for this case")
    if not any(f.get("scene_data") for f in frames):
        return Timeline(frames, no_replay="no bird's-eye replay: none of this case's decisions recorded a scene "
                                          f"(agent {doc.run.agent} drives without perceiving one)")
    if t is None:
        record = next(c for c in doc.cases if c.case == case)
        t = record.infractions[0].time if record.infractions else frames[-1]["time"]
    url = f"/admin/runs/{quote(entry.id)}/replay.png?" + urlencode({"case": case, "t": t})
    return Timeline(frames, replay=url)


@router.get("/runs")
def runs_page(ctx: Ctx, login: LoginDep) -> Response:
    """Every results folder below the runs root with its summary, newest first."""
    return render("runs.html", login, runs=list_runs(ctx.runs_root), root=ctx.runs_root)


@router.get("/runs/{run_id:path}/replay.png")
def replay(ctx: Ctx, _login: LoginDep, run_id: str, case: Case, t: Time) -> Response:
    """The bird's-eye replay of the recorded frame nearest before ``t``."""
    entry, doc = _readable(ctx, run_id)
    try:
        frame = nearest_scene(_frames(entry, doc, case), t)
    except ValueError as exc:
        raise PageError(409, f"this case's frame log is damaged: {exc}") from exc
    if frame is None:
        raise PageError(404, "no recorded scenes for that case")
    return Response(render_replay(frame, case), media_type="image/png")


@router.get("/runs/{run_id:path}")
def run_page(ctx: Ctx, login: LoginDep, run_id: str, case: Annotated[str | None, Query(max_length=1024)] = None,
             t: Annotated[float | None, Query(allow_inf_nan=False)] = None) -> Response:
    """A run's cases, and with ``case`` its timeline and the replay at ``t`` (default: its first infraction)."""
    entry = _entry(ctx, run_id)
    doc = entry.doc
    timeline = _timeline(entry, doc, case, t) if doc and case else None
    return render("run.html", login, run_id=entry.id, agent=doc.run.agent if doc else None,
                  cases=doc.cases if doc else [], damaged=entry.damaged, case=case, timeline=timeline)


@router.get("/jobs")
def jobs_page(ctx: Ctx, login: LoginDep) -> Response:
    """The newest reflection jobs and the counts per status."""
    return render("jobs.html", login, jobs=ctx.jobs.list(limit=200), counts=ctx.jobs.counts())


@router.get("/jobs/{job_id}")
def job_page(ctx: Ctx, login: LoginDep, job_id: Annotated[str, PathParam(max_length=40)]) -> Response:
    """One job: event, result, error and history."""
    row = ctx.jobs.get(job_id)
    if row is None:
        raise PageError(404, "no such job")
    return render("job.html", login, j=row)


@router.get("/charts")
def charts(ctx: Ctx, login: LoginDep) -> Response:
    """DS per run and the bank's growth by source and decision (SVG)."""
    runs = [(e.id, e.doc.summary) for e in list_runs(ctx.runs_root) if e.doc and e.doc.summary][:CHART_RUNS]
    growth = ctx.bank.growth()
    decisions = ctx.bank.stats()["by_decision"]
    return render("charts.html", login,
                  ds=bar_chart([r for r, _ in runs], [s.ds_mean for _, s in runs], f"DS per run (newest {CHART_RUNS})",
                               "Driving Score (mean over the run's routes)", "run", top=100.0),
                  by_source=bar_chart([f"{day} {src}" for day, src, _ in growth], [n for *_, n in growth],
                                      "samples added per day and source", "samples", "day and source", integer=True),
                  by_decision=bar_chart(list(decisions), list(decisions.values()), "samples per decision",
                                        "samples", "decision", integer=True))
