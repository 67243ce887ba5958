"""Expanding the CASES arguments of ``leapad eval`` (files, globs, directories) into case files."""

from __future__ import annotations

import glob
from dataclasses import dataclass, field
from pathlib import Path

from leapad_service.sim.case import CaseError
from leapad_service.sim.case_identity import case_id_for


class CaseSelectionError(CaseError):
    """A CASES argument that selects nothing, or two cases that would share an id (a ``ValueError``, as before)."""


@dataclass
class CaseSelection:
    """The selected case files, in a stable order, and the directory each was named through."""

    cases: list[str] = field(default_factory=list)
    roots: dict[str, str] = field(default_factory=dict)  #: case -> the directory the user named


def _glob_dir(pattern: str) -> Path:
    """The fixed (magic-free) leading directories of a glob."""
    parts = []
    for part in Path(pattern).parts:
        if glob.has_magic(part):
            break
        parts.append(part)
    return Path(*parts) if parts else Path(".")


def _above(folder: Path) -> Path:
    # ids keep the named folder's own name: `leapad eval cityA cityB` gives cityA/... and cityB/...
    return folder.resolve().parent


def select_cases(args: list[str]) -> CaseSelection:
    """Case paths for ``args``, in a stable order, each once, with the folder each argument names.

    A directory contributes every ``*.sumocfg`` below it; a glob its matches; a plain path itself, even if
    it does not exist (the case then fails with a clear error in its own result record). The named root
    (the fallback scenario root of the portable case id) is the folder above the named directory, above the
    glob's fixed leading directories, or above a case file's own directory, so ids start with that folder's
    name (``short/01`` for ``.../short``, ``.../short/*.sumocfg`` and ``.../short/01.sumocfg`` alike).
    """
    out = CaseSelection()

    def take(found: list[str], root: Path) -> None:
        for case in found:
            if case not in out.roots:
                out.cases.append(case)
                out.roots[case] = root.as_posix()

    for arg in args:
        path = Path(arg)
        if path.is_dir():
            found = sorted(p.as_posix() for p in path.rglob("*.sumocfg"))
            if not found:
                raise CaseSelectionError(f"no .sumocfg files under directory {arg}")
            take(found, _above(path))
        elif glob.has_magic(arg):
            found = sorted(Path(p).as_posix() for p in glob.glob(arg, recursive=True))
            if not found:
                raise CaseSelectionError(f"the pattern {arg} matches no files")
            take(found, _above(_glob_dir(arg)))
        else:
            take([path.as_posix()], _above(path.absolute().parent))
    return out


def expand_cases(args: list[str]) -> list[str]:
    """Case paths for ``args`` (see :func:`select_cases`)."""
    return select_cases(args).cases


def check_unique_ids(cases: list[str], roots: dict[str, str] | None = None) -> dict[str, str]:
    """Case -> portable case id; :class:`CaseSelectionError` if two different files would share an id."""
    roots = roots or {}
    ids: dict[str, str] = {}
    seen: dict[str, str] = {}
    for case in cases:
        cid = ids[case] = case_id_for(case, roots.get(case))
        other = seen.setdefault(cid, case)
        if Path(other).resolve() != Path(case).resolve():
            raise CaseSelectionError(
                f"{other} and {case} both have the case id '{cid}' (the path below their scenario root): name "
                "their parent folders, or put a SCENARIO_ROOT file at the top of each scenario collection")
    return ids
