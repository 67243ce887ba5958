"""Experiments started through the API as runs: their fixed command lines and their progress on disk.

An experiment is a `leapad experiment loop|gate` process, started, stopped and reconciled like every other run
(``api.runs``); it writes a results directory per round (or threshold) and SUMO seed under the run's folder,
and the experiment's ``summary.json`` at its top when it ends.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from leapad_service.api.models import DEFAULT_THRESHOLDS, ExperimentRequest
from leapad_service.evaluation.results import ResultsFileError, read_run

#: the kinds of run that are experiments (the API's runs table records an experiment's name as its kind)
EXPERIMENTS = ("loop", "gate")


def experiment_command(out: Path, req: ExperimentRequest, model: str, memory_url: str, cases: list[Path]) -> list[str]:
    """The experiment's command line: the server's model, bank and output folder, the request's validated
    numbers and names in options the server chose, then ``--`` and the resolved case paths."""
    cmd = [sys.executable, "-m", "leapad_service.cli", "experiment", req.experiment, "--out", str(out),
           "--workers", str(req.workers), "--seeds", str(req.seeds), "--agent", req.agent, "--model", model,
           "--memory", memory_url]
    if req.experiment == "gate":
        cmd += ["--thresholds", ",".join(f"{t:g}" for t in req.thresholds or DEFAULT_THRESHOLDS)]
    return [*cmd, "--", *map(str, cases)]


def experiment_progress(out: Path) -> tuple[int, dict[str, Any] | None, str | None]:
    """Episodes scored over every round and seed, the experiment's summary once written, and what is damaged
    (a results file or the summary), if anything."""
    done = 0
    for path in sorted(out.rglob("results.json")):
        try:
            doc = read_run(path.parent)
        except ResultsFileError as exc:
            # the run's own files by their names, not by where the server keeps them
            return done, None, f"{path.relative_to(out)} is damaged: {str(exc).replace(f'{out}/', '')}"
        done += len(doc.cases) if doc else 0
    summary_path = out / "summary.json"
    if not summary_path.is_file():
        return done, None, None
    try:
        summary = json.loads(summary_path.read_text())
    except (OSError, ValueError) as exc:
        return done, None, f"summary.json is damaged: {exc}"
    return done, summary if isinstance(summary, dict) else None, None
