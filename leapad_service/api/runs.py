"""Runs started through the API: `leapad eval`/`accumulate` processes and experiments (`leapad experiment
loop|gate`, ``api.experiment_runs``), whose state lives in the bank's database.

Each run is its own process group (``start_new_session``), so stopping it reaches its SUMO workers too. The
``api_runs`` table keeps kind, agent, cases, pid and status, so an API that restarts still knows its runs: on
start it reconciles every run recorded as running (a process that is gone becomes finished or failed by what
its results say), and a run that is still alive can still be stopped.

A run works in its own folder (its working directory is ``runs_dir/<id>``), so anything a case might still
write by a relative name lands there; the settings' relative paths (the bank, its index and queue, models,
the LLM cache) are handed to it made absolute, so they mean what they mean to the API.
"""

from __future__ import annotations

import logging
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path
from typing import Any

from sqlalchemy import func, select

from leapad_service.api.experiment_runs import EXPERIMENTS, experiment_command, experiment_progress
from leapad_service.api.models import ExperimentRequest, RunInfo, RunRequest
from leapad_service.config import Settings
from leapad_service.errors import NotFoundError, RunError
from leapad_service.evaluation.cases import expand_cases
from leapad_service.evaluation.results import FramesFileError, ResultsFileError, read_frames, read_run
from leapad_service.memory.db import BankDatabase, absolute_url
from leapad_service.memory.models import RunRow
from leapad_service.pipelines.experiment_setup import MissingModelError

log = logging.getLogger(__name__)


class RunNotFoundError(RunError, NotFoundError, KeyError):
    """No run with that id."""


class RunFilesError(RunError, ValueError):
    """A run's results or frame log is damaged; the message says which file and what is wrong."""


def _absolute_if_here(value: str | None) -> str | None:
    """A relative path that names something here, made absolute; anything else (a model on a hub) as it is."""
    if value and not Path(value).is_absolute() and Path(value).exists():
        return str(Path(value).resolve())
    return value


def run_environment(settings: Settings, environ: dict[str, str] | None = None) -> dict[str, str]:
    """The environment of a run's process: this one's, with the settings' relative paths made absolute.

    A run works in its own folder, so ``sqlite:///memory/leapad.db`` would name another bank there. A
    relative path that names nothing (a model on a hub, say) is passed as it is.
    """
    env = dict(os.environ if environ is None else environ)
    env["LEAPAD_MEMORY__URL"] = absolute_url(settings.memory.url)
    paths = {"LEAPAD_MEMORY__INDEX_PATH": settings.memory.index_path,
             "LEAPAD_MEMORY__EMBEDDINGS__PATH": settings.memory.embeddings.path,
             "LEAPAD_HEURISTIC__MODEL": settings.heuristic.model,
             "LEAPAD_REFLECTION__QUEUE_PATH": settings.reflection.queue_path,
             "LEAPAD_ANALYTIC__LLM__CACHE_DIR": settings.analytic.llm.cache_dir}
    for name, value in paths.items():
        if (absolute := _absolute_if_here(value)) != value:
            env[name] = str(absolute)
    return env


def _group_members(pgid: int) -> list[int]:
    """Live (non-zombie) processes of a process group (Linux: /proc; elsewhere: whether the group answers)."""
    proc = Path("/proc")
    if not proc.is_dir():
        try:
            os.killpg(pgid, 0)
            return [pgid]
        except (ProcessLookupError, PermissionError):
            return []
    members = []
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            members.append(int(entry.name))
    return members


def _is_our_process(pid: int, out_dir: Path) -> bool:
    """Whether ``pid`` is still the run that writes to ``out_dir`` (a reused pid is not)."""
    if Path("/proc").is_dir():
        try:
            return str(out_dir).encode() in Path(f"/proc/{pid}/cmdline").read_bytes()
        except OSError:
            return False
    try:
        os.kill(pid, 0)
        return True
    except (ProcessLookupError, PermissionError):
        return False


class RunsService:
    """Starts, tracks, stops and reconciles runs."""

    def __init__(self, db: BankDatabase, runs_dir: Path, settings: Settings, stop_grace_s: float = 10.0) -> None:
        self.db = db
        self.dir = runs_dir.resolve()
        self.dir.mkdir(parents=True, exist_ok=True)
        self.env = run_environment(settings)
        self.memory_url = self.env["LEAPAD_MEMORY__URL"]
        self.model = _absolute_if_here(settings.heuristic.model)  #: System I of the experiments it starts
        self.stop_grace_s = stop_grace_s
        self.host = socket.gethostname()
        self._procs: dict[str, subprocess.Popen[bytes]] = {}

    def command(self, run_id: str, req: RunRequest, cases: list[Path]) -> list[str]:
        """The command line of a run: options from the server's own values, then ``--`` and the case paths."""
        out = self.dir / run_id
        cmd = [sys.executable, "-m", "leapad_service.cli", req.kind, "--out", str(out), "--workers", str(req.workers)]
        if req.kind == "eval":
            cmd += ["--agent", req.agent]
        else:
            cmd += ["--memory", self.memory_url, "--run-id", run_id]
        if req.seed is not None:
            cmd += ["--seed", str(req.seed)]
        return [*cmd, "--", *map(str, cases)]

    def start(self, req: RunRequest, cases: list[Path]) -> RunInfo:
        """Start a run over resolved case paths."""
        run_id = uuid.uuid4().hex[:12]
        agent = req.agent if req.kind == "eval" else "analytic"
        return self._launch(run_id, self.command(run_id, req, cases), req.kind, agent, cases, len(cases))

    def start_experiment(self, req: ExperimentRequest, cases: list[Path]) -> RunInfo:
        """Start an experiment over resolved case paths with the server's System I model (:attr:`model`);
        :class:`MissingModelError` when the server has none."""
        if not self.model:
            raise MissingModelError("an experiment drives the server's System I model, and it has none: start the "
                                    "API with LEAPAD_HEURISTIC__MODEL (a checkpoint or model folder)")
        run_id = uuid.uuid4().hex[:12]
        cmd = experiment_command(self.dir / run_id, req, self.model, self.memory_url, cases)
        episodes = len(expand_cases([str(c) for c in cases])) * req.seeds * req.conditions()  # folders by their cases
        return self._launch(run_id, cmd, req.experiment, req.agent, cases, episodes)

    def _launch(self, run_id: str, cmd: list[str], kind: str, agent: str, cases: list[Path], total: int) -> RunInfo:
        """Start ``cmd`` in its own process group, working in the run's folder, and record it."""
        out = self.dir / run_id
        out.mkdir(parents=True)
        with (out / "run.log").open("wb") as log_file:  # the child keeps its own descriptor
            proc = subprocess.Popen(cmd, stdout=log_file, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    start_new_session=True, cwd=out, env=self.env)
        self._procs[run_id] = proc
        with self.db.session() as s:
            s.add(RunRow(id=run_id, kind=kind, agent=agent, status="running", total=total,
                         cases=[str(c) for c in cases], pid=proc.pid, host=self.host))
        log.info("run %s started: %s over %d cases (pid %d)", run_id, kind, len(cases), proc.pid)
        return self.info(run_id)

    def _row(self, run_id: str) -> RunRow:
        with self.db.session() as s:
            row = s.get(RunRow, run_id)
        if row is None:
            raise RunNotFoundError(f"no run {run_id}")
        return row

    def _set(self, run_id: str, **values: object) -> None:
        with self.db.session() as s:
            row = s.get(RunRow, run_id)
            for key, value in values.items():
                setattr(row, key, value)

    def _shown(self, run_id: str, exc: Exception) -> str:
        # the run's own files by their names, not by where the server keeps them
        return str(exc).replace(f"{self.dir / run_id}/", "").replace(str(self.dir), "runs")

    def results(self, run_id: str) -> list[dict[str, Any]]:
        """The run's per-case results as JSON (none yet: empty); :class:`RunFilesError` when damaged."""
        try:
            doc = read_run(self.dir / run_id)
        except ResultsFileError as exc:
            raise RunFilesError(f"run {run_id}: its results are damaged: {self._shown(run_id, exc)}") from exc
        return [c.model_dump(mode="json", by_alias=True) for c in doc.cases] if doc else []

    def frames(self, run_id: str, case: str) -> list[dict[str, Any]]:
        """One case's recorded decisions (none: empty); :class:`RunFilesError` when its frame log is damaged."""
        try:
            return read_frames(self.dir / run_id, case)
        except FramesFileError as exc:
            raise RunFilesError(f"run {run_id}: {self._shown(run_id, exc)}") from exc

    def _progress(self, run_id: str, kind: str) -> tuple[int, dict[str, Any] | None, str | None]:
        if kind in EXPERIMENTS:
            return experiment_progress(self.dir / run_id)
        try:
            doc = read_run(self.dir / run_id)
        except ResultsFileError as exc:
            return 0, None, f"results.json is damaged: {self._shown(run_id, exc)}"
        if doc is None:
            return 0, None, None
        return len(doc.cases), doc.summary.model_dump(mode="json") if doc.summary else None, None

    def _settle(self, row: RunRow) -> RunRow:
        """Bring a running row up to date with its process."""
        if row.status != "running":
            return row
        proc = self._procs.get(row.id)
        if proc is not None:
            code = proc.poll()
            if code is None:
                return row
            self._procs.pop(row.id, None)
            status = "finished" if code in (0, 1) else "failed"  # 1: some cases failed, the run ended
            self._set(row.id, status=status, returncode=code)
            return self._row(row.id)
        if row.host != self.host or (row.pid and _is_our_process(row.pid, self.dir / row.id)):
            return row  # alive (or on another host): still running
        done, _, _ = self._progress(row.id, row.kind)
        status = "finished" if done >= row.total else "failed"
        self._set(row.id, status=status, note="ended while the API was not watching it")
        return self._row(row.id)

    def info(self, run_id: str) -> RunInfo:
        """A run's state and progress; :class:`RunNotFoundError` if unknown."""
        row = self._settle(self._row(run_id))
        done, summary, damaged = self._progress(run_id, row.kind)
        return RunInfo(id=row.id, kind=row.kind, agent=row.agent, status=row.status, done=done, total=row.total,
                       summary=summary, note=row.note, damaged=damaged)

    def list(self, offset: int, limit: int) -> tuple[list[RunInfo], int]:
        """A page of runs, newest first, and how many there are."""
        with self.db.session() as s:
            total = int(s.scalar(select(func.count()).select_from(RunRow)) or 0)
            ids = list(s.scalars(select(RunRow.id).order_by(RunRow.created_at.desc(), RunRow.id)
                                 .offset(offset).limit(limit)))
        return [self.info(i) for i in ids], total

    def stop(self, run_id: str) -> RunInfo:
        """Stop a running run: SIGTERM to its whole process group, SIGKILL for what is left after the grace."""
        row = self._settle(self._row(run_id))
        if row.status != "running" or not row.pid or row.host != self.host:
            return self.info(run_id)
        pgid = row.pid  # the run leads its own session, so its group id is its pid
        if not self._signal_group(pgid, signal.SIGTERM, self.stop_grace_s, run_id):
            self._signal_group(pgid, signal.SIGKILL, 5.0, run_id)
        self._procs.pop(run_id, None)
        self._set(run_id, status="stopped")
        log.info("run %s stopped", run_id)
        return self.info(run_id)

    def _signal_group(self, pgid: int, sig: signal.Signals, wait_s: float, run_id: str) -> bool:
        """Signal a process group and wait for it to be gone; False if some member outlived ``wait_s``."""
        try:
            os.killpg(pgid, sig)
        except ProcessLookupError:
            return True
        deadline = time.monotonic() + wait_s
        while time.monotonic() < deadline:
            if (proc := self._procs.get(run_id)) is not None:
                proc.poll()  # reap our own child, or it lingers as a zombie
            if not _group_members(pgid):
                return True
            time.sleep(0.1)
        return False

    def reconcile(self) -> int:
        """Settle every run recorded as running (called on start); returns how many are still running."""
        with self.db.session() as s:
            rows = list(s.scalars(select(RunRow).where(RunRow.status == "running")))
        return sum(self._settle(r).status == "running" for r in rows)

    def count(self) -> int:
        """How many runs there are."""
        with self.db.session() as s:
            return int(s.scalar(select(func.count()).select_from(RunRow)) or 0)
