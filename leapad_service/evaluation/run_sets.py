"""What `leapad compare` and the leaderboard read as one run: a results folder, or a folder of results folders
(``leapad eval --seeds N`` writes one per seed below its OUT), with every case record of them."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from leapad_service.errors import RunError
from leapad_service.evaluation.metrics import key_of
from leapad_service.evaluation.results import read_run
from leapad_service.schemas import CaseResult


class RunSetError(RunError, ValueError):
    """A path that is not a run: no results.json in it or in its subfolders, or one that mixes agents."""


@dataclass(frozen=True)
class RunSet:
    """One run's case records (all its seeds), the agent that drove them and where they were read."""

    label: str
    agent: str
    records: list[CaseResult] = field(default_factory=list)
    folders: list[Path] = field(default_factory=list)

    @property
    def seeds(self) -> list[int]:
        """The SUMO seeds its records ran with."""
        return sorted({r.seed for r in self.records})


def load_run_set(path: str | Path) -> RunSet:
    """The run at ``path``: its results.json, or those of its direct subfolders (one per seed).

    :class:`RunSetError` when there is none, when they mix agents or hold the same case and seed twice;
    :class:`~leapad_service.evaluation.results.ResultsFileError` for a damaged results.json.
    """
    folder = Path(path)
    doc = read_run(folder)
    folders = [folder] if doc else sorted(p.parent for p in folder.glob("*/results.json"))
    docs = [doc] if doc else [read_run(f) for f in folders]
    if not folders or any(d is None for d in docs):
        raise RunSetError(f"{folder}: no results.json in it or in its subfolders (a `leapad eval` --out folder)")
    agents = sorted({d.run.agent for d in docs if d})
    if len(agents) > 1:
        raise RunSetError(f"{folder} mixes the runs of several agents ({', '.join(agents)}): name one run")
    records = [r for d in docs if d for r in d.cases]
    seen: set[tuple[str, int]] = set()
    for r in records:
        if key_of(r) in seen:
            raise RunSetError(f"{folder} holds case {r.case_id} with seed {r.seed} twice")
        seen.add(key_of(r))
    return RunSet(label=str(path), agent=agents[0], records=records, folders=folders)

