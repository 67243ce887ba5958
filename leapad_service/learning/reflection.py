"""Reflection (paper, section 3.3 and appendix C), the part that needs no queue: the loop's 10-frame history at
1 Hz, the reflection event an infraction produces, and the rules backend's hindsight analysis that finds the
frame where the decision went wrong and writes corrected samples.
"""

from __future__ import annotations

from collections import deque

from pydantic import BaseModel, Field

from leapad_service.config import RulesSettings
from leapad_service.schemas import (
    Frame,
    Infraction,
    InfractionType,
    MemorySampleIn,
    MetaAction,
    SampleSource,
    SceneDescription,
)


class HistoryFrame(BaseModel):
    """One frame of the reflection queue Q = {(D_i, R_i, S_i)} plus the ego state it was decided in."""

    time: float
    speed: float
    target_speed: float
    progress_m: float
    scene_text: str
    scene: SceneDescription | None = None
    caption: str
    reasoning: str
    action: MetaAction


class ReflectionEvent(BaseModel):
    """An infraction and the history that led to it: what a reflection job works on."""

    run_id: str = ""
    case: str
    town: str = ""
    infraction: Infraction
    progress_m: float = Field(description="the ego's progress along its route when it happened [m]")
    history: list[HistoryFrame]

    @property
    def key(self) -> str:
        """Identity of the event: a job for it is idempotent under this key."""
        i = self.infraction
        return f"{self.run_id}|{self.case}|{i.type.value}|{i.other_id or '-'}|{i.time:.1f}"


class HistoryQueue:
    """The last ``size`` frames sampled at ``hz`` (the paper: 10 frames at 1 Hz)."""

    def __init__(self, size: int = 10, hz: float = 1.0) -> None:
        self.frames: deque[HistoryFrame] = deque(maxlen=size)
        self.period = 1.0 / hz
        self._last: float | None = None

    def offer(self, frame: Frame) -> None:
        """Keep ``frame`` if a sampling period has passed since the last kept one and it has a scene."""
        if not frame.scene or (self._last is not None and frame.time - self._last < self.period - 1e-6):
            return
        self._last = frame.time
        self.frames.append(HistoryFrame(
            time=frame.time, speed=frame.speed, target_speed=frame.target_speed, progress_m=frame.progress_m,
            scene_text=frame.scene, scene=frame.scene_data, caption=frame.caption, reasoning=frame.reasoning,
            action=frame.action,
        ))

    def snapshot(self) -> list[HistoryFrame]:
        """The queue's frames, oldest first."""
        return list(self.frames)


class Correction(BaseModel):
    """A history frame whose decision should have been different, with the corrected reasoning and decision."""

    frame: HistoryFrame
    decision: MetaAction
    reasoning: str
    key_frame: bool = False


_WHAT = {
    InfractionType.COLLISION_VEHICLE: "the collision with {other}",
    InfractionType.COLLISION_PEDESTRIAN: "hitting pedestrian {other}",
    InfractionType.COLLISION_STATIC: "the collision with {other}",
    InfractionType.RED_LIGHT: "running the red light",
    InfractionType.STOP_SIGN: "running the stop sign",
}


def hindsight(event: ReflectionEvent, cfg: RulesSettings, decision_period_s: float = 0.5) -> list[Correction]:
    """The rules backend's reflection: knowing where the event happened, the latest frame from which braking
    would still have stopped the ego before that point is the key frame; it and every later frame that did
    not brake get STOP with the hindsight reasoning. Empty if no frame could have avoided it."""
    what = _WHAT[event.infraction.type].format(other=event.infraction.other_id or "it")
    frames = [f for f in event.history if f.progress_m <= event.progress_m]
    key = None
    for i in range(len(frames) - 1, -1, -1):
        f = frames[i]
        room = event.progress_m - f.progress_m
        needed = f.speed * (decision_period_s + cfg.reaction_s) + f.speed**2 / (2.0 * cfg.max_decel)
        if needed < room:
            key = i
            break
    if key is None:
        return []
    out = []
    for j, f in enumerate(frames[key:]):
        if j and f.action is MetaAction.STOP:
            continue
        room = event.progress_m - f.progress_m
        needed = f.speed * (decision_period_s + cfg.reaction_s) + f.speed**2 / (2.0 * cfg.max_decel)
        reason = (
            f"Reflection on {what} at t={event.infraction.time:.1f} s, {room:.1f} m ahead of this frame. "
            f"I drove {f.speed:.1f} m/s and chose {f.action.value}; braking from here needs about {needed:.1f} m"
            + (", so stopping was still possible: this is where the decision went wrong." if j == 0 else
               ": braking was overdue.")
            + f" Scene then: {f.caption}. Correct decision: STOP."
        )
        out.append(Correction(frame=f, decision=MetaAction.STOP, reasoning=reason, key_frame=j == 0))
    return out


def correction_samples(event: ReflectionEvent, corrections: list[Correction], job_id: str) -> list[MemorySampleIn]:
    """The corrected samples for the memory bank, keyed so a re-run of the job adds nothing."""
    return [
        MemorySampleIn(
            source=SampleSource.REFLECTION, town=event.town, case=event.case, run_id=event.run_id,
            sim_time=c.frame.time, scene_text=c.frame.scene_text, scene=c.frame.scene, caption=c.frame.caption,
            reasoning=c.reasoning, decision=c.decision, corrects_time=c.frame.time, job_id=job_id,
            event=event.infraction.model_dump(mode="json") | {"key_frame": c.key_frame},
            dedup_key=f"reflection|{event.key}|{c.frame.time:.2f}",
        )
        for c in corrections
    ]
