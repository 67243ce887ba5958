"""The loop's history for reflection (paper, section 3.3): the frames kept at 1 Hz and the event a failure
produces, which a reflection job works on. A failure is an infraction, or an ending without one (blocked,
timed out): for those the event also carries what the simulation did next, the evidence of whether waiting
was needed.
"""

from __future__ import annotations

from collections import deque

from pydantic import BaseModel, Field, model_validator

from leapad_service.schemas import EndReason, Frame, Infraction, MetaAction, SceneDescription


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
    memories: list[int] = Field(default_factory=list, description="the memory-bank samples the decision used")


class ObjectFuture(BaseModel):
    """What one road user did after a waiting frame, until the episode ended: the simulation's own future."""

    id: str
    seen_s: float = Field(description="how long it stayed among the critical objects after the frame [s]")
    max_speed: float = Field(description="its highest speed over that time [m/s]")
    entered: bool = Field(description="whether it reached the conflict area it shared with the ego")


class ReflectionEvent(BaseModel):
    """A failure and the history that led to it: what a reflection job works on. ``infraction`` for an
    infraction, ``ending`` for an episode that ended blocked or timed out without one."""

    run_id: str = ""
    case: str
    case_id: str = Field("", description="portable case id (sim.case_identity)")
    case_hash: str = Field("", description="the case's content hash (sim.case_identity)")
    town: str = ""
    infraction: Infraction | None = None
    ending: EndReason | None = Field(None, description="the ending a blocked or timed-out episode had")
    time: float = Field(0.0, description="when it happened (an ending: the episode's last decision) [s]")
    waited_s: float = Field(0.0, description="an ending: how long the ego had stood before it [s]")
    progress_m: float = Field(description="the ego's progress along its route when it happened [m]")
    history: list[HistoryFrame]
    future: dict[float, list[ObjectFuture]] = Field(
        default_factory=dict, description="an ending: per history frame time, what each road user in that frame's "
                                          "scene did afterwards")

    @model_validator(mode="after")
    def _one_failure(self) -> ReflectionEvent:
        if (self.infraction is None) == (self.ending is None):
            raise ValueError("a reflection event is an infraction or an ending, exactly one of them")
        if self.infraction is not None:
            self.time = self.infraction.time
        return self

    @property
    def key(self) -> str:
        """Identity of the event: a job for it is idempotent under this key (the case by its contents, so the
        key does not depend on where the checkout lives)."""
        where = f"{self.run_id}|{self.case_hash or self.case}"
        if (i := self.infraction) is not None:
            return f"{where}|{i.type.value}|{i.other_id or '-'}|{i.time:.1f}"
        return f"{where}|{self.ending.value if self.ending else '-'}|-|{self.time:.1f}"

    @property
    def sort_key(self) -> tuple[str, float, str, str]:
        """A stable order of events (case, time, kind, other road user), for queueing them reproducibly."""
        kind = self.infraction.type.value if self.infraction else (self.ending.value if self.ending else "")
        return self.case_id, self.time, kind, (self.infraction.other_id or "") if self.infraction else ""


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
        self.frames.append(history_frame(frame))

    def snapshot(self) -> list[HistoryFrame]:
        """The queue's frames, oldest first."""
        return list(self.frames)


def history_frame(frame: Frame) -> HistoryFrame:
    """A loop frame as the reflection history keeps it."""
    return HistoryFrame(time=frame.time, speed=frame.speed, target_speed=frame.target_speed,
                        progress_m=frame.progress_m, scene_text=frame.scene, scene=frame.scene_data,
                        caption=frame.caption, reasoning=frame.reasoning, action=frame.action, memories=frame.memories)


def object_futures(after: list[Frame], ids: list[str], period_s: float) -> list[ObjectFuture]:
    """What each road user in ``ids`` did over the frames ``after`` a waiting frame: how long it stayed in view,
    its top speed and whether it reached the conflict area it shared with the ego."""
    out = []
    for oid in ids:
        seen = [o for f in after if f.scene_data is not None for o in f.scene_data.objects if o.id == oid]
        entered = any(o.conflict is not None and o.conflict.other_distance <= 0.0 for o in seen)
        out.append(ObjectFuture(id=oid, seen_s=round(len(seen) * period_s, 2),
                                max_speed=round(max((o.speed for o in seen), default=0.0), 2), entered=entered))
    return out


def _object_ids(frame: Frame) -> list[str]:
    return [o.id for o in frame.scene_data.objects] if frame.scene_data is not None else []


def ending_event(frames: list[Frame], ending: EndReason, *, case: str, case_id: str, case_hash: str,
                 standing_speed: float, hz: float = 1.0, size: int = 10) -> ReflectionEvent | None:
    """The reflection event of an episode that ended blocked or timed out: up to ``size`` frames at ``hz`` from
    the start of its final wait (where the decision to wait was made), each with the future of the road users it
    saw; None when no frame described a scene."""
    described = [f for f in frames if f.scene_data is not None]
    if not described:
        return None
    moving = [i for i, f in enumerate(described) if f.speed > standing_speed]
    start = max(moving[-1] - 1, 0) if moving else 0
    period = (described[1].time - described[0].time) if len(described) > 1 else 0.5
    kept, last = [], None
    for i in range(start, len(described)):
        if last is None or described[i].time - last >= 1.0 / hz - 1e-6:
            kept.append(i)
            last = described[i].time
        if len(kept) == size:
            break
    future = {described[i].time: object_futures(described[i + 1:], _object_ids(described[i]), period) for i in kept}
    end = described[-1]
    return ReflectionEvent(case=case, case_id=case_id, case_hash=case_hash, ending=ending, time=end.time,
                           waited_s=round(end.time - described[start].time, 2), progress_m=end.progress_m,
                           history=[history_frame(described[i]) for i in kept], future=future)
