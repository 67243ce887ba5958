"""Online relabelling: System II's answers to the frames the gate escalated become experience in the memory bank.

An escalated frame is one where System I was unsure or about to break a hard constraint, so System II's
(D, R, S) there is the most useful sample System I can get. They are collected while the run drives and stored
once it has finished: a worker that builds its agent late must retrieve from the same bank as the others.
"""

from __future__ import annotations

import logging
from pathlib import Path

from leapad_service.evaluation.accumulate import town_of
from leapad_service.evaluation.relabel import relabel_key
from leapad_service.evaluation.runner import TaskOutput
from leapad_service.memory.bank import MemoryBank
from leapad_service.schemas import CaseResult, Frame, MemorySampleIn, SampleSource

log = logging.getLogger(__name__)


def escalation_samples(frames: list[Frame], result: CaseResult, *, town: str, run_id: str) -> list[MemorySampleIn]:
    """The escalated frames of one episode as memory samples of System II's decision (source ``relabel``)."""
    where = str(Path(result.case).resolve())
    return [
        MemorySampleIn(
            source=SampleSource.RELABEL, town=town, case=where, case_id=result.case_id, case_hash=result.case_hash,
            run_id=run_id, sim_time=f.time, scene_text=f.scene_data.text, scene=f.scene_data,
            caption=f.scene_data.caption, reasoning=f.reasoning or f.action.value, decision=f.action,
            model=f.model or f.backend, route_ds=result.ds, dedup_key=relabel_key(result, f, f"gate:{f.backend}"),
        )
        for f in frames if f.escalated and f.scene_data is not None and f.scene_data.caption
    ]


class EscalationCollector:
    """An ``on_output`` hook that keeps every finished episode's escalated frames as samples, to be stored with
    :meth:`store` after the run."""

    def __init__(self, run_id: str) -> None:
        self.run_id = run_id
        self.samples: list[MemorySampleIn] = []

    def __call__(self, out: TaskOutput) -> None:
        """Collect the episode's escalations."""
        self.samples += escalation_samples(out.frames, out.result, town=town_of(out.result.case), run_id=self.run_id)

    def store(self, bank: MemoryBank) -> int:
        """Add the collected samples to ``bank`` (its de-duplication drops a rerun's); returns how many it stored."""
        before = bank.count()
        bank.add(self.samples)
        bank.flush()
        added = bank.count() - before
        log.info("stored %d of %d escalated frames as experience", added, len(self.samples))
        self.samples = []
        return added
