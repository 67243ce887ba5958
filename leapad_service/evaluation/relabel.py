"""Teacher relabelling of a System I run (DAgger): the Analytic Process decides again on every scene that
System I met, and its (D, R, S) go into the memory bank.

A student trained on the teacher's drives sees only the states the teacher visits. Where the student errs a
little (one decision late at a yellow light, creeping at 1 m/s towards a stop line) it reaches states the
teacher never was in, and nothing it was trained on says what to do there (Ross, Gordon and Bagnell 2011,
"A reduction of imitation learning to no-regret online learning"). The teacher decides from the
``SceneDescription`` alone, so a recorded run needs no second simulation: each frame's scene is decided again.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.errors import RunError
from leapad_service.evaluation.accumulate import town_of
from leapad_service.evaluation.results import read_frames, read_run
from leapad_service.memory.bank import MemoryBank
from leapad_service.schemas import CaseResult, CaseStatus, Frame, MemorySampleIn, SampleSource

log = logging.getLogger(__name__)


class RelabelError(RunError, ValueError):
    """A folder that holds no run to relabel, or a run of the Analytic Process itself."""


@dataclass(frozen=True)
class RelabelSummary:
    """What one relabelling pass did."""

    cases: int
    frames: int
    samples: int  #: samples offered to the bank (before its own de-duplication)
    added: int  #: samples the bank stored
    disagreements: int  #: frames where the teacher decided otherwise than the driver

    @property
    def agreement(self) -> float:
        """Share of frames where the driver already decided as the teacher does."""
        return 1.0 - self.disagreements / self.frames if self.frames else 1.0


def relabel_key(result: CaseResult, frame: Frame, teacher: str) -> str:
    """A relabelled sample's idempotency key: what the driver met (case contents, seed, sim time, driver and its
    model) and who labelled it, so relabelling the same run twice stores nothing twice."""
    parts = [result.case_hash or result.case_id, str(result.seed), f"{frame.time:.2f}", result.agent,
             frame.model or "", frame.prompt_id or "", teacher]
    return "relabel:" + hashlib.sha256("\x1f".join(parts).encode()).hexdigest()[:40]


@dataclass(frozen=True)
class EpisodeLabels:
    """The teacher's samples for one episode, and how its decisions compared with the driver's."""

    samples: list[MemorySampleIn]
    decided: int  #: frames with a described scene, each decided by the teacher
    disagreements: int  #: of those, the frames where the teacher decided otherwise than the driver


def relabel_episode(frames: list[dict[str, Any]], result: CaseResult, teacher: AnalyticAgent, *, town: str,
                    run_id: str) -> EpisodeLabels:
    """The teacher's decision on every described scene of one episode, as memory samples (a frame whose caption
    and teacher decision repeat the previous stored one is skipped). A frame that is not a frame (a field
    missing, a number that is not finite) is a :class:`RelabelError` naming it, and the episode stores nothing."""
    out: list[MemorySampleIn] = []
    decided = disagreements = 0
    last: tuple[str, str] | None = None
    where = str(Path(result.case).resolve())
    for number, raw in enumerate(frames, 1):
        try:
            frame = Frame.model_validate(raw)
            if frame.scene_data is None or not frame.caption:
                continue
            scene = frame.scene_data
            decision = teacher.decide_scene(scene)
            decided += 1
            disagreements += decision.action is not frame.action
            key = (scene.caption, decision.action.value)
            if key == last:
                continue
            last = key
            out.append(MemorySampleIn(
                source=SampleSource.RELABEL, town=town, case=where, case_id=result.case_id,
                case_hash=result.case_hash, run_id=run_id, sim_time=frame.time, scene_text=scene.text, scene=scene,
                caption=scene.caption, reasoning=decision.reasoning or decision.action.value,
                decision=decision.action, model=decision.model or decision.backend, route_ds=result.ds,
                dedup_key=relabel_key(result, frame, decision.backend or "analytic"),
            ))
        except ValidationError as exc:
            err = exc.errors()[0]
            field = ".".join(str(p) for p in err["loc"]) or "the frame"
            raise RelabelError(f"{result.case_id}, frame {number}: not a recorded frame ({field}: {err['msg']}); "
                               f"nothing of this case was stored") from exc
    return EpisodeLabels(out, decided, disagreements)


def relabel_run(run_dir: str | Path, bank: MemoryBank, teacher: AnalyticAgent, *, run_id: str) -> RelabelSummary:
    """Relabel every scored case of the run in ``run_dir`` and store the samples, one transaction per case."""
    doc = read_run(run_dir)
    if doc is None:
        raise RelabelError(f"{run_dir} holds no results.json: relabel the folder of a `leapad eval` run")
    if doc.run.agent == "analytic":
        raise RelabelError(f"{run_dir} is a run of the Analytic Process: its decisions are the teacher's already")
    cases = frames = samples = added = disagreements = 0
    for result in doc.cases:
        if result.status is not CaseStatus.SCORED:
            continue
        try:
            recorded = read_frames(run_dir, result.case)
        except ValueError as exc:  # a line that is not JSON
            raise RelabelError(f"{result.case_id}: its frame log is not JSON lines: {exc}") from exc
        labels = relabel_episode(recorded, result, teacher, town=town_of(result.case), run_id=run_id)
        before = bank.count()
        bank.add(labels.samples)
        bank.flush()
        cases += 1
        frames += labels.decided
        samples += len(labels.samples)
        added += bank.count() - before
        disagreements += labels.disagreements
        log.info("relabelled %s: %d frames, %d samples, %d decided otherwise", result.case_id, labels.decided,
                 len(labels.samples), labels.disagreements)
    return RelabelSummary(cases=cases, frames=frames, samples=samples, added=added, disagreements=disagreements)
