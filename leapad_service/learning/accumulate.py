"""Experience accumulation: the Analytic Process drives closed-loop and its (D, R, S) go into the memory bank.

Workers drive; this process alone writes. An episode's samples are written in one transaction once the
episode has finished, keyed by run, case and time, so a worker that dies loses nothing already written and a
re-run (``--resume`` or not) never stores a sample twice.
"""

from __future__ import annotations

import json
from pathlib import Path

from leapad_service.config import Settings
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.memory.bank import MemoryBank
from leapad_service.schemas import CaseStatus, Frame, MemorySampleIn, RunSummary, SampleSource
from leapad_service.sim.runner import TaskOutput


def town_of(case: str) -> str:
    """The town a case belongs to: the name in the nearest ``town.json`` above it, else its directory's name."""
    path = Path(case).resolve()
    for parent in path.parents:
        meta = parent / "town.json"
        if meta.is_file():
            try:
                return json.loads(meta.read_text()).get("name") or parent.name
            except ValueError:
                return parent.name
    return path.parent.name


def frames_to_samples(frames: list[Frame], *, case: str, town: str, run_id: str, route_ds: float) -> list[MemorySampleIn]:
    """The episode's decisions as memory samples, skipping near-duplicates of the previous stored frame
    (same caption and same decision)."""
    out: list[MemorySampleIn] = []
    last: tuple[str, str] | None = None
    for f in frames:
        if not f.scene or not f.caption:
            continue
        key = (f.caption, f.action.value)
        if key == last:
            continue
        last = key
        out.append(
            MemorySampleIn(
                source=SampleSource.ANALYTIC, town=town, case=case, run_id=run_id, sim_time=f.time,
                scene_text=f.scene, scene=f.scene_data, caption=f.caption, reasoning=f.reasoning or f.action.value,
                decision=f.action, prompt_id=f.prompt_id, model=f.model or f.backend, route_ds=route_ds,
                dedup_key=f"{run_id}|{case}|{f.time:.2f}",
            )
        )
    return out


def accumulate(
    cases: list[str], bank: MemoryBank, settings: Settings, out_dir: Path, *, run_id: str, workers: int,
    resume: bool = False, seed: int | None = None, progress: bool = True, executor: str = "local",
    address: str | None = None,
) -> tuple[RunSummary, int]:
    """Drive ``cases`` with the Analytic Process and store its decisions; returns the run summary and how
    many samples were added."""
    added = 0

    def store(out: TaskOutput) -> None:
        nonlocal added
        r = out.result
        if r.status is not CaseStatus.SCORED:
            return
        samples = frames_to_samples(out.frames, case=r.case, town=town_of(r.case), run_id=run_id, route_ds=r.ds)
        before = bank.count()
        bank.add(samples)
        bank.flush()
        added += bank.count() - before

    _, summary = evaluate(cases, "analytic", out_dir, settings, workers=workers, seed=seed, resume=resume,
                          progress=progress, on_output=store, executor=executor, address=address)
    return summary, added
