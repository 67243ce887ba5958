"""The results directory of a run: results.json, results.csv, results.md and per-case frame logs.

Every finished case rewrites the files atomically, so an interrupted run loses nothing and ``--resume``
continues from what is on disk.
"""

from __future__ import annotations

import csv
import errno
import io
import json
import os
import tempfile
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field

from leapad_service.errors import RunError
from leapad_service.evaluation.metrics import CSV_MEASURES, csv_measures, success
from leapad_service.evaluation.summary import summarize
from leapad_service.schemas import CaseResult, CaseStatus, Frame, InfractionType, RunSummary
from leapad_service.sim.case import case_id_of


class RunHeader(BaseModel):
    """What identifies a run, so ``--resume`` never mixes results of different agents or seeds."""

    agent: str
    seed: int
    settings: dict[Any, Any] = Field(default_factory=dict)


class ResumeMismatchError(RunError, ValueError):
    """``--resume`` into a directory that holds another run."""


class ResultsFileError(RunError, ValueError):
    """A results.json that is not a run's results (unreadable, or not in the schema)."""


class RunDocument(BaseModel):
    """The content of a results.json: the run header, its summary and one record per case."""

    run: RunHeader
    summary: RunSummary | None = None
    cases: list[CaseResult] = Field(default_factory=list)


def read_run(out_dir: str | Path) -> RunDocument | None:
    """A run's results.json (None when there is none yet); :class:`ResultsFileError` when it is not one."""
    path = Path(out_dir) / "results.json"
    if not path.is_file():
        return None
    try:
        return RunDocument.model_validate_json(path.read_bytes())
    except (OSError, ValueError) as exc:
        raise ResultsFileError(f"{path} is not a run's results: {str(exc).splitlines()[0]}") from exc


def frames_path(out_dir: str | Path, case: str) -> Path:
    """Where a case's frame log lives in a results directory."""
    from leapad_service.sim.case import case_id_of

    return Path(out_dir) / "frames" / frames_file_name(case_id_of(case))


class FramesFileError(ResultsFileError):
    """A case's frame log that is damaged (truncated, not JSON lines, unreadable); the message says where."""


def read_frames(out_dir: str | Path, case: str) -> list[dict[str, Any]]:
    """Every recorded decision of a case, in order (empty when the case has no frame log, or its name is one
    no file can have); :class:`FramesFileError` when the log is damaged."""
    path = frames_path(out_dir, case)
    try:
        if not path.is_file():
            return []
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise FramesFileError(f"the frame log {path.name} is damaged: not UTF-8 text at byte {exc.start}") from exc
    except OSError as exc:
        if exc.errno == errno.ENAMETOOLONG:
            return []
        raise FramesFileError(f"the frame log {path.name} cannot be read: {exc.strerror}") from exc
    frames = []
    # JSONL ends lines at "\n" only (str.splitlines would split at U+2028 inside a reasoning text)
    for number, line in enumerate(text.split("\n"), 1):
        if not line.strip():
            continue
        try:
            frame = json.loads(line)
        except ValueError as exc:
            raise FramesFileError(f"the frame log {path.name} is damaged at line {number} (truncated or not "
                                  f"JSON): {exc}") from exc
        if not isinstance(frame, dict):
            raise FramesFileError(f"the frame log {path.name} is damaged at line {number}: not a frame object")
        frames.append(frame)
    return frames


#: how Frame.model_dump_json writes the memories a decision used; a quote inside a JSON string is escaped, so
#: only the field itself matches
_MEMORIES_KEY = '"memories":['


def _lists_memory(line: str, sample_id: int) -> bool:
    """Whether a frame log line's ``memories`` holds ``sample_id``, read without parsing the whole line (its
    scene makes it kilobytes long, and the memory page searches hundreds of logs)."""
    start = line.find(_MEMORIES_KEY)
    if start < 0:  # recorded before decisions listed their memories
        return False
    start += len(_MEMORIES_KEY)
    return str(sample_id) in line[start:line.index("]", start)].split(",")


def frames_retrieving(root: str | Path, sample_id: int, limit: int = 20,
                      files: int = 200) -> list[tuple[Path, str, dict[str, Any]]]:
    """(run folder, case file stem, frame) of recorded decisions that retrieved memory ``sample_id`` (their
    ``memories`` list it), newest runs first (the ``files`` most recent frame logs are searched)."""
    logs = sorted(Path(root).rglob("frames/*.jsonl"), key=lambda p: p.stat().st_mtime, reverse=True)[:files]
    out = []
    for log in logs:
        for line in log.read_text(encoding="utf-8").split("\n"):
            if _lists_memory(line, sample_id):
                out.append((log.parent.parent, log.stem, json.loads(line)))
                if len(out) >= limit:
                    return out
    return out


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, path)


def frames_file_name(case_id: str) -> str:
    """File name of a case's frame log inside ``DIR/frames``."""
    safe = "".join(ch if ch.isalnum() or ch in "-._" else "_" for ch in case_id.strip("/."))
    return f"{safe}.jsonl"


class ResultsStore:
    """Reads and writes one run's results directory."""

    def __init__(self, out_dir: str | Path, header: RunHeader, resume: bool) -> None:
        self.dir = Path(out_dir)
        self.header = header
        self.results: dict[str, CaseResult] = {}
        (self.dir / "frames").mkdir(parents=True, exist_ok=True)
        path = self.dir / "results.json"
        if resume and path.exists():
            data = json.loads(path.read_text(encoding="utf-8"))
            old = RunHeader.model_validate(data.get("run", {}))
            if (old.agent, old.seed) != (header.agent, header.seed):
                raise ResumeMismatchError(
                    f"{path} holds agent '{old.agent}' seed {old.seed}, not agent '{header.agent}' seed "
                    f"{header.seed}: use another --out directory"
                )
            for raw in data.get("cases", []):
                res = CaseResult.model_validate(raw)
                self.results[res.case] = res

    def is_scored(self, case: str) -> bool:
        """Whether ``case`` already has a scored result (failed cases run again on resume)."""
        res = self.results.get(case)
        return res is not None and res.status is CaseStatus.SCORED

    def add(self, result: CaseResult, frames: list[Frame]) -> None:
        """Record one finished case and rewrite every results file."""
        self.results[result.case] = result
        if frames:
            lines = "".join(f.model_dump_json() + "\n" for f in frames)
            # named by the case as given: the API and the dashboard look frame logs up by that path
            _atomic_write(self.dir / "frames" / frames_file_name(case_id_of(result.case)), lines)
        self.write()

    def ordered(self) -> list[CaseResult]:
        """The results in case-path order."""
        return [self.results[k] for k in sorted(self.results)]

    def summary(self) -> RunSummary:
        """Run-level statistics."""
        return summarize(self.ordered())

    def write(self) -> None:
        """Write results.json, results.csv and results.md."""
        results = self.ordered()
        summary = summarize(results)
        doc = {
            "run": self.header.model_dump(mode="json"),
            "summary": summary.model_dump(mode="json"),
            "cases": [r.model_dump(mode="json", by_alias=True) for r in results],
        }
        _atomic_write(self.dir / "results.json", json.dumps(doc, indent=2) + "\n")
        _atomic_write(self.dir / "results.csv", to_csv(results))
        _atomic_write(self.dir / "results.md", to_markdown(results, summary, self.header.agent))


def to_csv(results: list[CaseResult]) -> str:
    """One row per case, infraction counts by type in their own columns, then success, SSM, efficiency and
    comfort (docs/metrics.md): numbers and True/False only, empty where not measured, so pandas types them."""
    types = [t.value for t in InfractionType]
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(
        ["case", "case_id", "agent", "seed", "status", "end_reason", "ds", "rc", "is", *types,
         "route_length_m", "sim_time_s", "wall_time_s", "decisions", *CSV_MEASURES, "failure_kind", "error"]
    )
    for r in results:
        counts = {t: 0 for t in types}
        for inf in r.infractions:
            counts[inf.type.value] += 1
        writer.writerow(
            [r.case, r.case_id, r.agent, r.seed, r.status.value, r.end_reason.value if r.end_reason else "",
             r.ds, r.rc, r.is_, *counts.values(), r.route_length_m, r.sim_time_s, r.wall_time_s, r.decisions,
             *csv_measures(r).values(), r.failure_kind.value if r.failure_kind else "", r.error or ""]
        )
    return buf.getvalue()


def _abbrev(r: CaseResult) -> str:
    if r.error:
        return r.error.replace("|", "/")[:120]
    names = [inf.type.value for inf in r.infractions]
    return ", ".join(f"{n} x{names.count(n)}" for n in dict.fromkeys(names)) or "-"


def _measures_md(r: CaseResult) -> str:
    """success, SSM conflicts, min TTC, speed / limit and hard brakes as table cells ('-': not measured)."""
    ssm, m = r.ssm, r.motion
    ttc = "-" if ssm is None or ssm.min_ttc_s is None else f"{ssm.min_ttc_s:.2f}"
    ratio = "-" if m is None or m.speed_limit_ratio is None else f"{m.speed_limit_ratio:.2f}"
    return " | ".join([("yes" if success(r) else "no") if r.status is CaseStatus.SCORED else "-",
                       "-" if ssm is None else str(ssm.conflicts), ttc, ratio,
                       "-" if m is None else str(m.hard_brakes)])


def to_markdown(results: list[CaseResult], summary: RunSummary, agent: str) -> str:
    """A per-case table followed by the run summary."""
    lines = [
        f"# Results: agent `{agent}`",
        "",
        "| case | status | end | DS | RC | IS | infractions | route [m] | sim [s] | success | SSM conflicts "
        "| min TTC [s] | speed / limit | hard brakes |",
        "|---|---|---|---:|---:|---:|---|---:|---:|---|---:|---:|---:|---:|",
    ]
    for r in results:
        end = r.end_reason.value if r.end_reason else ""
        status = f"{r.status.value} ({r.failure_kind.value})" if r.failure_kind else r.status.value
        lines.append(
            f"| {r.case_id} | {status} | {end} | {r.ds:.1f} | {r.rc:.1f} | {r.is_:.1f} | {_abbrev(r)} "
            f"| {r.route_length_m:.0f} | {r.sim_time_s:.0f} | {_measures_md(r)} |"
        )
    lines += ["", summary_markdown(summary), ""]
    return "\n".join(lines)


def summary_markdown(s: RunSummary) -> str:
    """The summary block: mean ± std of DS, RC, IS and infractions per km."""
    per_km = ", ".join(f"{k} {v:.2f}" for k, v in s.infractions_per_km.items() if v) or "none"
    cache = "" if s.cache_hit_rate is None else (
        f" · LLM cache hits {s.cache_hits}/{s.cache_lookups} ({100 * s.cache_hit_rate:.0f}%)")
    escalated = f" · escalated to System II {100 * s.escalation_rate:.1f}%" if s.escalations else ""
    return (
        f"**{s.scored}/{s.cases} scored, {s.failed} failed.** "
        f"DS {s.ds_mean:.1f} ± {s.ds_std:.1f} · RC {s.rc_mean:.1f} ± {s.rc_std:.1f} · "
        f"IS {s.is_mean:.1f} ± {s.is_std:.1f} · {s.km_driven:.2f} km driven · infractions/km: {per_km} · "
        f"fallbacks {100 * s.fallback_rate:.1f}% of {s.decisions} decisions "
        f"(unparsable replies {100 * s.parse_failure_rate:.1f}%){escalated} · decision p50 "
        f"{s.decision_latency_ms_p50:.0f} ms{cache} · success {100 * s.success_rate:.0f}%{_beyond_ds(s)}"
    )


def _beyond_ds(s: RunSummary) -> str:
    """SSM conflicts per km and speed / limit, where the run measured them."""
    out = ""
    if s.ssm_conflicts_per_km is not None:
        out += f" · SSM conflicts/km {s.ssm_conflicts_per_km:.2f}"
    if s.speed_limit_ratio_mean is not None:
        out += f" · speed/limit {s.speed_limit_ratio_mean:.2f}"
    return out
