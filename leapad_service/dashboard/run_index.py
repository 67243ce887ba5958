"""The results folders below the runs root, whichever command wrote them, and the ids the pages name them by.

A results folder is one holding a ``results.json`` (as :class:`~leapad_service.evaluation.results.ResultsStore`
writes it). Its id is its path below the root. Nothing outside the root is reached: the walk does not enter
symlinked folders, and an id that names a path through a symlink, ``..`` or an absolute path is refused.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

from pydantic import ValidationError

from leapad_service.evaluation.results import ResultsFileError, RunDocument, read_run

log = logging.getLogger(__name__)

#: how deep below the root a results folder may lie (the experiments write theirs four levels down)
MAX_DEPTH = 5
MAX_ID_CHARS = 1024
RESULTS = "results.json"


@dataclass(frozen=True)
class RunEntry:
    """One results folder: its id below the root, and its document or why that could not be read."""

    id: str
    path: Path
    doc: RunDocument | None
    damaged: str | None = None


def run_id_parts(run_id: str) -> tuple[str, ...]:
    """The folder names of a run id (``demo/sumo``); :class:`ValueError` for anything that is not one."""
    if not run_id or len(run_id) > MAX_ID_CHARS:
        raise ValueError(f"a run id has 1 to {MAX_ID_CHARS} characters")
    if "\\" in run_id or any(ord(ch) < 32 for ch in run_id):
        raise ValueError("a run id has no backslash or control character")
    parts = tuple(run_id.split("/"))
    if any(p in ("", ".", "..") for p in parts):
        raise ValueError("a run id is a relative path of folder names (no '.', '..' or empty name)")
    if len(parts) > MAX_DEPTH:
        raise ValueError(f"a run id names at most {MAX_DEPTH} folders")
    return parts


def find_run(root: Path, run_id: str) -> Path | None:
    """The results folder ``run_id`` names below the (resolved) ``root``; None unless it is one, reached
    without a symlink."""
    try:
        folder = root.joinpath(*run_id_parts(run_id))
    except ValueError:
        return None
    results = folder / RESULTS
    # a symlink anywhere on the way makes the resolved path differ from the literal one
    if results.is_symlink() or folder.resolve() != folder or not results.is_file():
        return None
    return folder


def damage_of(exc: ResultsFileError) -> str:
    """What to tell a reader about a results.json that could not be read."""
    cause = exc.__cause__
    detail = cause.errors()[0]["msg"] if isinstance(cause, ValidationError) else str(cause or exc).splitlines()[0]
    return f"results.json is damaged (truncated, or not a run's results): {detail}"


def read_entry(root: Path, folder: Path) -> RunEntry:
    """The entry of one results folder; a damaged results.json gives an entry that says so."""
    run_id = folder.relative_to(root).as_posix()
    try:
        doc = read_run(folder)
    except ResultsFileError as exc:
        log.warning("run %s: %s", run_id, exc)
        return RunEntry(run_id, folder, None, damage_of(exc))
    return RunEntry(run_id, folder, doc, None if doc else "results.json was removed after the folder was listed")


def results_folders(root: Path, max_depth: int = MAX_DEPTH) -> list[Path]:
    """Every folder at most ``max_depth`` levels below ``root`` that holds a results.json, newest first; the
    walk enters no symlinked folder and skips a results.json that is a symlink."""
    found = []
    for here, dirs, files in os.walk(root, followlinks=False):
        folder = Path(here)
        depth = len(folder.relative_to(root).parts)
        if RESULTS in files and depth and not (folder / RESULTS).is_symlink():
            found.append(folder)
            dirs[:] = [d for d in dirs if d != "frames"]  # a run's frame logs: thousands of files, never a run
        if depth >= max_depth:
            dirs[:] = []
    return sorted(found, key=_mtime, reverse=True)


def _mtime(folder: Path) -> float:
    try:
        return (folder / RESULTS).stat().st_mtime
    except OSError:  # removed while listing: sorts last, and reading it says what happened
        return 0.0


def list_runs(root: Path) -> list[RunEntry]:
    """Every results folder below ``root`` with its document, newest first."""
    return [read_entry(root, folder) for folder in results_folders(root)]
