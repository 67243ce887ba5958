"""A content-addressed cache for the demo's stages whose inputs do not change between runs.

A stage (the accumulated memory bank, a reference agent's results) is stored under a key that is a digest of
everything it is computed from: the stage's name and agent, the cases by their portable identity (case id
and content hash), the settings that can change a result, the seed, and the code version (every ``.py`` file
of the package, plus the versions of SUMO and of the libraries that shape results). Change any of them and
the key changes, so a stale entry is never used; nothing is ever invalidated by hand. Entries are written to
a temporary folder and renamed into place, so an interrupted run leaves no half entry.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import shutil
import sqlite3
import tempfile
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from leapad_service.config import Settings

log = logging.getLogger(__name__)

#: distributions whose version can change what the demo computes
_LIBRARIES = ("libsumo", "eclipse-sumo", "sumolib", "wordllama", "faiss-cpu", "numpy", "pydantic")
#: settings that say where things go or how fast, never what comes out
_VOLATILE: dict[str, tuple[str, ...] | None] = {"workers": None, "api": None, "services": None,
             "memory": ("url", "index_path", "refresh_s"), "reflection": None, "heuristic": ("model",)}


def default_cache_dir() -> Path:
    """``$XDG_CACHE_HOME/leapad-service/demo`` (``~/.cache/...`` when unset)."""
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "leapad-service" / "demo"


@lru_cache(maxsize=1)
def code_version() -> str:
    """Digest of the package's source files and the versions of SUMO and the libraries results depend on."""
    package = Path(__file__).resolve().parent.parent  # the whole package, not only pipelines/
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    for name in _LIBRARIES:
        try:
            digest.update(f"{name}=={metadata.version(name)}\n".encode())
        except metadata.PackageNotFoundError:
            digest.update(f"{name} missing\n".encode())
    return digest.hexdigest()


def result_settings(settings: Settings) -> dict[str, Any]:
    """The settings as JSON, without those that only say where output goes or how many workers run."""
    data = settings.model_dump(mode="json")
    for key, fields in _VOLATILE.items():
        if fields is None:
            data.pop(key, None)
        else:
            for f in fields:
                data.get(key, {}).pop(f, None)
    return data


def stage_key(stage: str, cases: list[tuple[str, str]], settings: Settings, **extra: Any) -> str:
    """The cache key of a stage over ``cases`` given as (case id, case hash)."""
    doc = {"stage": stage, "cases": sorted(cases), "settings": result_settings(settings), "code": code_version(),
           **extra}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:24]


def copy_sqlite(src: Path, dst: Path) -> None:
    """A consistent copy of a SQLite database (its write-ahead log included) through the backup API."""
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.unlink(missing_ok=True)
    source, target = sqlite3.connect(src), sqlite3.connect(dst)
    try:
        source.backup(target)
    finally:
        target.close()
        source.close()


def _copy(src: Path, dst: Path) -> None:
    if src.is_dir():
        shutil.copytree(src, dst)
    elif src.suffix == ".db":
        copy_sqlite(src, dst)
    else:
        shutil.copy2(src, dst)


class StageCache:
    """Stage entries under ``root/<stage>-<key>/``; ``root`` None disables the cache."""

    def __init__(self, root: Path | None) -> None:
        self.root = root

    def _entry(self, stage: str, key: str) -> Path | None:
        return self.root / f"{stage}-{key}" if self.root is not None else None

    def has(self, stage: str, key: str) -> bool:
        """Whether a complete entry exists."""
        entry = self._entry(stage, key)
        return entry is not None and (entry / "manifest.json").is_file()

    def restore(self, stage: str, key: str, targets: dict[str, Path]) -> bool:
        """Copy the entry's items to ``targets`` (name -> path); False if there is no entry."""
        entry = self._entry(stage, key)
        if entry is None or not self.has(stage, key):
            return False
        for name, target in targets.items():
            src = entry / name
            if target.is_dir():
                shutil.rmtree(target)
            elif target.exists():
                target.unlink()
            target.parent.mkdir(parents=True, exist_ok=True)
            _copy(src, target)
        log.info("restored %s from the cache (%s)", stage, entry)
        return True

    def store(self, stage: str, key: str, sources: dict[str, Path], manifest: dict[str, Any]) -> None:
        """Save ``sources`` (name -> file or folder) as the entry of ``stage`` under ``key``."""
        entry = self._entry(stage, key)
        if entry is None or self.root is None or self.has(stage, key):
            return
        self.root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=self.root, prefix=f".{stage}-"))
        try:
            for name, src in sources.items():
                _copy(src, tmp / name)
            (tmp / "manifest.json").write_text(json.dumps({"stage": stage, "key": key, **manifest}, indent=2))
            if entry.exists():  # another run stored it meanwhile
                shutil.rmtree(tmp)
            else:
                tmp.rename(entry)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
