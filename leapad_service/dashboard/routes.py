"""The admin dashboard, served by the API under /admin: memory inspection and curation, runs, jobs, charts."""

from __future__ import annotations

import hashlib
import hmac
import io
import json
import math
import re
from datetime import datetime
from functools import lru_cache
from pathlib import Path
from urllib.parse import urlencode

from typing import Annotated

from fastapi import FastAPI, Form, HTTPException, Request
from fastapi import Path as FastAPIPath
from fastapi.responses import HTMLResponse, PlainTextResponse, RedirectResponse, Response

from leapad_service.config import Settings
from leapad_service.dashboard.templates import CSS, env
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank, SampleFilter, SampleNotFoundError
from leapad_service.memory.portable import to_chat_record
from leapad_service.schemas import MetaAction, SampleSource, SearchHit

COOKIE = "leapad_admin"
#: database keys are signed 64-bit
SampleId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
PAGE = 50
_MEMORY_REF = re.compile(r"Memory #(\d+)")


def _token(key: str) -> str:
    return hmac.new(key.encode(), b"leapad-admin", hashlib.sha256).hexdigest()


def svg_bars(labels: list[str], values: list[float], title: str, width: int = 640, height: int = 220) -> str:
    """A bar chart as inline SVG (no JavaScript, no CDN)."""
    if not values:
        return '<p class="muted">nothing to show yet</p>'
    top = max(max(values), 1e-9)
    bw = (width - 40) / len(values)
    bars = []
    for i, (label, v) in enumerate(zip(labels, values)):
        h = (height - 50) * v / top
        x = 30 + i * bw
        bars.append(f'<rect x="{x + 2:.1f}" y="{height - 30 - h:.1f}" width="{max(bw - 4, 1):.1f}" height="{h:.1f}" '
                    f'fill="#4C72B0"><title>{label}: {v:.1f}</title></rect>'
                    f'<text x="{x + bw / 2:.1f}" y="{height - 15}" font-size="9" text-anchor="middle">{label[:14]}</text>'
                    f'<text x="{x + bw / 2:.1f}" y="{height - 34 - h:.1f}" font-size="9" text-anchor="middle">{v:.1f}</text>')
    return (f'<svg width="{width}" height="{height}" role="img" aria-label="{title}">'
            f'<text x="4" y="14" font-size="12">{title}</text>{"".join(bars)}</svg>')


def mount_dashboard(app: FastAPI, settings: Settings, bank: MemoryBank, jobs: JobStore) -> None:
    """Add the /admin pages to the API app."""
    key = settings.api.api_key.get_secret_value()
    runs_root = Path(settings.api.runs_dir)

    def authorised(request: Request) -> bool:
        cookie = request.cookies.get(COOKIE, "")
        return bool(key) and hmac.compare_digest(cookie.encode(), _token(key).encode())

    def page(request: Request, name: str, **ctx) -> HTMLResponse:
        if not authorised(request):
            raise HTTPException(401, "log in at /admin/login")
        return HTMLResponse(env.get_template(name).render(**ctx))

    @app.exception_handler(HTTPException)
    async def _redirect_to_login(request: Request, exc: HTTPException):
        if exc.status_code == 401 and request.url.path.startswith("/admin") and request.method == "GET":
            return RedirectResponse("/admin/login", status_code=303)
        return Response(json.dumps({"detail": exc.detail}), status_code=exc.status_code,
                        media_type="application/json")

    @app.get("/admin/static/style.css", response_class=PlainTextResponse)
    def style() -> Response:
        return Response(CSS, media_type="text/css")

    @app.get("/admin/login", response_class=HTMLResponse)
    def login_form() -> str:
        return env.get_template("login.html").render(error=None if key else "no API key is configured")

    @app.post("/admin/login")
    def login(api_key: str = Form("")) -> Response:
        if not key or not hmac.compare_digest(api_key.encode(), key.encode()):
            return HTMLResponse(env.get_template("login.html").render(error="wrong API key"), status_code=401)
        response = RedirectResponse("/admin/memory", status_code=303)
        response.set_cookie(COOKIE, _token(key), httponly=True, samesite="strict")
        return response

    @app.get("/admin/logout")
    def logout() -> Response:
        response = RedirectResponse("/admin/login", status_code=303)
        response.delete_cookie(COOKIE)
        return response

    @app.get("/admin")
    def admin_root() -> Response:
        return RedirectResponse("/admin/memory", status_code=303)

    # --- memory ----------------------------------------------------------------------------------------------
    def memory_filter(q: dict) -> SampleFilter:
        def num(name):
            try:
                return float(q[name]) if q.get(name) else None
            except ValueError:
                raise HTTPException(422, f"{name} must be a number") from None

        source = q.get("source") or None
        if source and source not in {s.value for s in SampleSource}:
            raise HTTPException(422, f"unknown source {source}")
        return SampleFilter(town=q.get("town") or None, source=SampleSource(source) if source else None,
                            decision=q.get("decision") or None, text=q.get("text") or None,
                            include_withdrawn=q.get("withdrawn") == "include",
                            withdrawn_only=q.get("withdrawn") == "only", min_route_ds=num("min_ds"),
                            max_route_ds=num("max_ds"))

    @app.get("/admin/memory", response_class=HTMLResponse)
    def memory_page(request: Request) -> HTMLResponse:
        if not authorised(request):
            raise HTTPException(401, "log in")
        q = dict(request.query_params)
        offset = int(q.get("offset") or 0) if (q.get("offset") or "0").isdigit() else 0
        filt = memory_filter(q)
        similar = q.get("similar") or None
        if similar:
            hits = bank.search(similar, 20, filt)
            total, nxt = len(hits), None
        else:
            items, total = bank.list(filt, offset=offset, limit=PAGE)
            if q.get("since"):
                since = datetime.fromisoformat(q["since"])
                items = [s for s in items if s.created_at.replace(tzinfo=None) >= since]
            hits = [SearchHit(sample=s, score=0.0) for s in items]
            nxt = urlencode({**q, "offset": offset + PAGE}) if offset + PAGE < total else None
        prev = urlencode({**q, "offset": max(offset - PAGE, 0)}) if offset > 0 else None
        query = urlencode({k: v for k, v in q.items() if k not in ("offset", "similar")})
        return page(request, "memory.html", rows=hits, total=total, f=q, similar=similar, next=nxt, prev=prev,
                    query=query, sources=[s.value for s in SampleSource], decisions=[a.value for a in MetaAction][:4])

    def retrieved_by(sample_id: SampleId, limit: int = 20) -> list[dict]:
        out = []
        for frames in sorted(runs_root.rglob("frames/*.jsonl"), key=lambda p: p.stat().st_mtime, reverse=True)[:200]:
            for line in frames.read_text().splitlines():
                if f"Memory #{sample_id} " not in line:
                    continue
                f = json.loads(line)
                run = str(frames.parent.parent.relative_to(runs_root))
                out.append({"run": run, "case": frames.stem, "time": f["time"]})
                if len(out) >= limit:
                    return out
        return out

    @app.get("/admin/memory/{sample_id}", response_class=HTMLResponse)
    def sample_page(request: Request, sample_id: SampleId) -> HTMLResponse:
        try:
            s = bank.get(sample_id)
        except SampleNotFoundError as exc:
            raise HTTPException(404, str(exc)) from exc
        return page(request, "sample.html", s=s, retrieved=retrieved_by(sample_id) if authorised(request) else [],
                    decisions=[a.value for a in MetaAction][:4])

    def require(request: Request) -> None:
        if not authorised(request):
            raise HTTPException(401, "log in at /admin/login")

    @app.post("/admin/memory/{sample_id}/edit")
    def edit_one(request: Request, sample_id: SampleId, decision: str = Form(...), caption: str = Form(...),
                 reasoning: str = Form(...)) -> Response:
        require(request)
        if decision not in {a.value for a in MetaAction} or not caption.strip() or not reasoning.strip():
            raise HTTPException(422, "decision must be a meta-action; caption and reasoning must not be empty")
        try:
            bank.edit(sample_id, decision=decision, caption=caption.strip(), reasoning=reasoning.strip())
        except SampleNotFoundError as exc:
            raise HTTPException(404, str(exc)) from exc
        bank.flush()
        return RedirectResponse(f"/admin/memory/{sample_id}", status_code=303)

    @app.post("/admin/memory/{sample_id}/{action}")
    def withdraw_or_restore(request: Request, sample_id: SampleId, action: str) -> Response:
        require(request)
        if action not in ("withdraw", "restore"):
            raise HTTPException(404, f"no action {action}")
        (bank.withdraw if action == "withdraw" else bank.restore)([sample_id])
        bank.flush()
        return RedirectResponse(f"/admin/memory/{sample_id}", status_code=303)

    @app.post("/admin/memory/bulk")
    async def bulk(request: Request) -> Response:
        require(request)
        form = await request.form()
        ids = [int(i) for i in form.getlist("ids") if str(i).isdigit()]
        action = form.get("action")
        if action not in ("withdraw", "restore"):
            raise HTTPException(422, "action must be withdraw or restore")
        (bank.withdraw if action == "withdraw" else bank.restore)(ids)
        bank.flush()
        return RedirectResponse("/admin/memory?withdrawn=include", status_code=303)

    @app.get("/admin/memory-export")
    def export(request: Request) -> Response:
        require(request)
        body = "".join(json.dumps(to_chat_record(s), ensure_ascii=False) + "\n"
                       for s in bank.iter_samples(memory_filter(dict(request.query_params))))
        return Response(body, media_type="application/x-ndjson",
                        headers={"content-disposition": 'attachment; filename="memory.jsonl"'})

    # --- runs ------------------------------------------------------------------------------------------------
    def run_dirs() -> list[Path]:
        return sorted((p.parent for p in runs_root.rglob("results.json")), key=lambda p: p.stat().st_mtime,
                      reverse=True)

    def run_doc(run_id: str) -> tuple[Path, dict]:
        d = (runs_root / run_id).resolve()
        if runs_root.resolve() not in d.parents or not (d / "results.json").is_file():
            raise HTTPException(404, f"no run {run_id}")
        return d, json.loads((d / "results.json").read_text())

    @app.get("/admin/runs", response_class=HTMLResponse)
    def runs_page(request: Request) -> HTMLResponse:
        rows = []
        for d in run_dirs():
            doc = json.loads((d / "results.json").read_text())
            s = doc.get("summary", {})
            rows.append({"id": str(d.relative_to(runs_root)), "agent": doc.get("run", {}).get("agent"),
                         "cases": s.get("cases", 0), "ds": s.get("ds_mean", 0), "rc": s.get("rc_mean", 0),
                         "is_": s.get("is_mean", 0), "failed": s.get("failed", 0)})
        return page(request, "runs.html", runs=rows)

    def frames_of(d: Path, case: str) -> list[dict]:
        from leapad_service.evaluation.results import frames_file_name
        from leapad_service.sim.case import case_id_of

        path = d / "frames" / frames_file_name(case_id_of(case))
        if not path.is_file():
            return []
        out = []
        for line in path.read_text().splitlines():
            f = json.loads(line)
            f["memories"] = [int(m) for m in _MEMORY_REF.findall(f.get("reasoning") or "")]
            out.append(f)
        return out

    @app.get("/admin/runs/{run_id:path}/replay.png")
    def replay(request: Request, run_id: str, case: str, t: float) -> Response:
        require(request)
        d, _ = run_doc(run_id)
        frames = [f for f in frames_of(d, case) if f.get("scene_data")]
        if not frames:
            raise HTTPException(404, "no recorded scenes for that case")
        frame = min(frames, key=lambda f: abs(f["time"] - t) + (0 if f["time"] <= t else 1000))
        return Response(render_replay(frame, case), media_type="image/png")

    @app.get("/admin/runs/{run_id:path}", response_class=HTMLResponse)
    def run_page(request: Request, run_id: str, case: str | None = None) -> HTMLResponse:
        d, doc = run_doc(run_id)
        frames = frames_of(d, case) if case else None
        replay_url = None
        if case and frames:
            cases = {c["case"]: c for c in doc.get("cases", [])}
            infr = cases.get(case, {}).get("infractions") or []
            at = infr[0]["time"] if infr else frames[-1]["time"]
            replay_url = f"/admin/runs/{run_id}/replay.png?" + urlencode({"case": case, "t": at})
        return page(request, "run.html", run_id=run_id, agent=doc.get("run", {}).get("agent"),
                    cases=doc.get("cases", []), frames=frames, case=case, replay=replay_url)

    # --- jobs and charts -------------------------------------------------------------------------------------
    @app.get("/admin/jobs", response_class=HTMLResponse)
    def jobs_page(request: Request) -> HTMLResponse:
        return page(request, "jobs.html", jobs=jobs.list(limit=200), counts=jobs.counts())

    @app.get("/admin/jobs/{job_id}", response_class=HTMLResponse)
    def job_page(request: Request, job_id: str) -> HTMLResponse:
        row = jobs.get(job_id)
        if row is None:
            raise HTTPException(404, f"no job {job_id}")
        return page(request, "job.html", j=row)

    @app.get("/admin/charts", response_class=HTMLResponse)
    def charts(request: Request) -> HTMLResponse:
        runs = [(str(d.relative_to(runs_root)), json.loads((d / "results.json").read_text()).get("summary", {}))
                for d in reversed(run_dirs()[:20])]
        by_day_source: dict[str, float] = {}
        by_decision: dict[str, float] = {}
        for s in bank.iter_samples(SampleFilter(include_withdrawn=True)):
            day = s.created_at.strftime("%m-%d")
            by_day_source[f"{day} {s.source.value}"] = by_day_source.get(f"{day} {s.source.value}", 0) + 1
            by_decision[s.decision.value] = by_decision.get(s.decision.value, 0) + 1
        return page(request, "charts.html",
                    ds_svg=svg_bars([r for r, _ in runs], [s.get("ds_mean", 0.0) for _, s in runs], "DS per run"),
                    source_svg=svg_bars(list(by_day_source), list(by_day_source.values()), "samples per day and source"),
                    decision_svg=svg_bars(list(by_decision), list(by_decision.values()), "samples per decision"))


@lru_cache(maxsize=8)
def _net(path: str):
    import sumolib

    return sumolib.net.readNet(path, withInternal=True)


def render_replay(frame: dict, case: str) -> bytes:
    """Bird's-eye PNG of one recorded frame: lanes of the network near the ego, the ego and its critical objects."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from leapad_service.sim.case import load_case

    scene = frame["scene_data"]
    ego = scene["ego"]
    ex, ey, ang = ego["x"], ego["y"], math.radians(ego["angle"])
    hx, hy = math.sin(ang), math.cos(ang)
    cx, cy = ex - hx * scene["ego_length"] / 2, ey - hy * scene["ego_length"] / 2
    fig, ax = plt.subplots(figsize=(6, 6), dpi=80)
    try:
        net = _net(str(load_case(case).net_file))
        for edge in net.getEdges(withInternal=True):
            for lane in edge.getLanes():
                shape = lane.getShape()
                if any(math.hypot(x - cx, y - cy) < 70 for x, y in shape):
                    xs, ys = zip(*shape)
                    ax.plot(xs, ys, color="#bbbbbb", linewidth=max(lane.getWidth() * 2.2, 1), solid_capstyle="butt",
                            zorder=1)
    except Exception:  # a replay without lanes is still worth showing
        pass

    def box(x, y, heading_deg, length, width, color, label):
        a = math.radians(heading_deg)
        fx, fy = math.sin(a), math.cos(a)
        lx, ly = -fy, fx
        pts = [(x + fx * length / 2 * s1 + lx * width / 2 * s2, y + fy * length / 2 * s1 + ly * width / 2 * s2)
               for s1, s2 in ((1, 1), (1, -1), (-1, -1), (-1, 1))]
        ax.add_patch(Polygon(pts, closed=True, color=color, zorder=3))
        ax.text(x, y + width, label, fontsize=7, ha="center", zorder=4)

    box(cx, cy, ego["angle"], scene["ego_length"], scene["ego_width"], "#d62728", "ego")
    for obj in scene["objects"]:
        b = obj.get("box")
        if not b:
            continue
        wx = cx + b["x"] * hx - b["y"] * hy
        wy = cy + b["x"] * hy + b["y"] * hx
        color = "#1f77b4" if obj["category"] != "pedestrian" else "#2ca02c"
        box(wx, wy, ego["angle"] + b["heading"], b["length"], b["width"], color, obj["id"])
    ax.set_xlim(cx - 45, cx + 45)
    ax.set_ylim(cy - 45, cy + 45)
    ax.set_aspect("equal")
    ax.set_title(f"t={frame['time']:.1f} s  {frame['action']}  {frame.get('caption', '')[:60]}", fontsize=8)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()
