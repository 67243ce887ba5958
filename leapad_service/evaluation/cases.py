"""Expanding the CASES arguments of ``leapad eval`` (files, globs, directories) into case files."""

from __future__ import annotations

import glob
from pathlib import Path


class CaseSelectionError(ValueError):
    """A CASES argument that selects nothing."""


def expand_cases(args: list[str]) -> list[str]:
    """Case paths for ``args``, in a stable order, each once.

    A directory contributes every ``*.sumocfg`` below it; a glob its matches; a plain path itself, even if it
    does not exist (the case then fails with a clear error in its own result record).
    """
    out: list[str] = []
    for arg in args:
        path = Path(arg)
        if path.is_dir():
            found = sorted(p.as_posix() for p in path.rglob("*.sumocfg"))
            if not found:
                raise CaseSelectionError(f"no .sumocfg files under directory {arg}")
            out += found
        elif glob.has_magic(arg):
            found = sorted(Path(p).as_posix() for p in glob.glob(arg, recursive=True))
            if not found:
                raise CaseSelectionError(f"the pattern {arg} matches no files")
            out += found
        else:
            out.append(path.as_posix())
    return list(dict.fromkeys(out))
