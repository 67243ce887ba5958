"""The leaderboard (every run as a row, with bootstrap intervals, sortable), the two-run comparison with its
per-route differences, and the evaluation plots as PNG images."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query
from fastapi.responses import Response

from leapad_service.dashboard.plots import ds_per_route_png, speed_profile_png, ssm_png
from leapad_service.dashboard.run_index import RunEntry, find_run, list_runs, read_entry
from leapad_service.dashboard.web import Ctx, DashboardContext, LoginDep, PageError, render
from leapad_service.evaluation.compare import Change, compare
from leapad_service.evaluation.leaderboard import COLUMNS, RunRow, expert_for, leaderboard_row, sort_rows
from leapad_service.evaluation.results import FramesFileError, RunDocument, read_frames
from leapad_service.evaluation.run_sets import RunSet

router = APIRouter()
RunId = Annotated[str, Query(min_length=1, max_length=1024)]
#: the newest runs the leaderboard shows (every row costs its intervals)
LEADERBOARD_RUNS = 100
#: bootstrap resamples behind the dashboard's intervals: fewer than `leapad compare`'s 9999, enough for a first
#: decimal that does not move between reloads (the draw is seeded)
RESAMPLES = 2000
SSM_PLOT_RUNS = 12
_rows: dict[tuple[tuple[str, int], tuple[str, int] | None], RunRow] = {}


def _stamp(entry: RunEntry) -> tuple[str, int]:
    try:
        return entry.id, (entry.path / "results.json").stat().st_mtime_ns
    except OSError:  # removed since it was listed: never cached
        return entry.id, -1


def run_set(entry: RunEntry) -> RunSet:
    """The records of one readable results folder."""
    assert entry.doc is not None
    return RunSet(label=entry.id, agent=entry.doc.run.agent, records=entry.doc.cases, folders=[entry.path])


def _row(entry: RunEntry, expert: RunEntry | None) -> RunRow:
    """A run's row, computed once per version of its results (and of its expert's)."""
    key = (_stamp(entry), _stamp(expert) if expert else None)
    if key not in _rows:
        if len(_rows) > 4 * LEADERBOARD_RUNS:
            _rows.clear()
        _rows[key] = leaderboard_row(run_set(entry), run_set(expert) if expert else None, resamples=RESAMPLES)
    return _rows[key]


def _readable(ctx: DashboardContext, run_id: str) -> RunEntry:
    folder = find_run(ctx.runs_root, run_id)
    if folder is None:
        raise PageError(404, f"no such run: {run_id}")
    entry = read_entry(ctx.runs_root, folder)
    if entry.doc is None:
        raise PageError(409, f"run {run_id}: {entry.damaged}")
    return entry


def _doc(entry: RunEntry) -> RunDocument:
    """The document of an entry from :func:`_readable`."""
    assert entry.doc is not None
    return entry.doc


def _expert_entry(entry: RunEntry, entries: list[RunEntry]) -> RunEntry | None:
    by_id = {e.id: e for e in entries}
    found = expert_for(run_set(entry), [run_set(e) for e in entries])
    return by_id[found.label] if found else None


@router.get("/leaderboard")
def leaderboard_page(ctx: Ctx, login: LoginDep, sort: Annotated[str, Query(max_length=40)] = "ds",
                     order: Literal["asc", "desc"] = "desc") -> Response:
    """Every readable run as a row: DS/RC/IS, success, infractions and SSM conflicts per km, efficiency and
    decision latency, each mean with its 95% interval over routes; sorted by ``sort``."""
    if sort not in COLUMNS:
        raise PageError(422, f"sort by one of: {', '.join(COLUMNS)}")
    entries = list_runs(ctx.runs_root)[:LEADERBOARD_RUNS]
    readable = [e for e in entries if e.doc is not None]
    rows = sort_rows([_row(e, _expert_entry(e, readable)) for e in readable], sort, descending=order == "desc")
    return render("leaderboard.html", login, rows=rows, sort=sort, order=order, damaged=[e for e in entries if e.doc
                  is None], ids=[e.id for e in readable], ssm_runs=[e.id for e in readable[:SSM_PLOT_RUNS]])


@router.get("/compare")
def compare_page(ctx: Ctx, login: LoginDep, a: RunId, b: RunId,
                 expert: Annotated[str | None, Query(max_length=1024)] = None,
                 case: Annotated[str | None, Query(max_length=1024)] = None,
                 every: Annotated[bool, Query(alias="all")] = False) -> Response:
    """Run B against run A, paired by case and seed: each measure with intervals, the routes whose outcome
    changed, the per-route differences, and with ``case`` that route's speed profiles."""
    run_a, run_b = _readable(ctx, a), _readable(ctx, b)
    run_e: RunEntry | None
    if expert:
        run_e = _readable(ctx, expert)
    else:
        run_e = _expert_entry(run_a, [e for e in list_runs(ctx.runs_root)[:LEADERBOARD_RUNS] if e.doc is not None])
    result = compare(run_set(run_a), run_set(run_b), run_set(run_e) if run_e else None, resamples=RESAMPLES)
    if case is not None and case not in {c.a.case_id for c in result.cases}:
        raise PageError(404, "no such paired case in these runs")
    listed = [c for c in result.cases if every or c.changes or abs(c.ds_diff) > 0.05]
    return render("compare.html", login, cmp=result, a=run_a.id, b=run_b.id, expert=run_e.id if run_e else None,
                  listed=listed, hidden=len(result.cases) - len(listed), changes=[(ch, result.changed(ch)) for ch in
                  Change if result.changed(ch)], case=case, every=every)


def _png(data: bytes, name: str) -> Response:
    return Response(data, media_type="image/png", headers={"Content-Disposition": f'inline; filename="{name}"'})


@router.get("/plots/ds.png")
def ds_plot(ctx: Ctx, _login: LoginDep, run: RunId) -> Response:
    """DS per route of one run, coloured by outcome."""
    entry = _readable(ctx, run)
    return _png(ds_per_route_png(entry.id, _doc(entry).cases), "ds-per-route.png")


@router.get("/plots/ssm.png")
def ssm_plot(ctx: Ctx, _login: LoginDep, run: Annotated[list[str], Query(max_length=SSM_PLOT_RUNS)]) -> Response:
    """The SSM distributions (minimum TTC, maximum DRAC per episode) of the runs named."""
    entries = [_readable(ctx, r) for r in run]
    return _png(ssm_png([(e.id, _doc(e).cases) for e in entries]), "ssm.png")


@router.get("/plots/speed.png")
def speed_plot(ctx: Ctx, _login: LoginDep, case: RunId, run: Annotated[list[str], Query(max_length=4)]) -> Response:
    """One case's speed against distance, one line per run named (its recorded decisions)."""
    series = []
    for entry in (_readable(ctx, r) for r in run):
        record = next((c for c in _doc(entry).cases if c.case_id == case), None)
        if record is None:
            raise PageError(404, f"run {entry.id} has no case {case}")
        try:
            frames = read_frames(entry.path, record.case)
        except FramesFileError as exc:
            raise PageError(409, str(exc)) from exc
        series.append((f"{entry.id} ({_doc(entry).run.agent})", frames))
    return _png(speed_profile_png(case, series), "speed-profile.png")
