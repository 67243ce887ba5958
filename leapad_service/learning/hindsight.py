"""The ``rules`` backend's reflection: a hindsight analysis of an accident over the scenes of the history.

Knowing where the event happened and who was involved, it looks at that road user in every frame's scene:

- it was on or crossing the ego's path ahead (a leader, a merging car, a crossing pedestrian), or the event is
  a red light or stop sign: the key frame is the latest one from which braking would still have avoided the
  event. A gentle slow-down (``DC``) is the correction where matching a moving leader's speed, or arriving
  after a crossing road user has cleared the conflict area, needed no more than a gentle deceleration;
  otherwise ``STOP``;
- it was never ahead (it hit the ego from behind or the side): the event came from hesitating. The frames in
  which the ego braked or stood although its scene, re-analysed by the rules reasoner, held nothing that
  required it are corrected to the reasoner's ``AC`` or ``IDLE``; if braking was required, nothing is.

Every correction's reasoning names the road user (or light, or sign) and the numbers it was decided on.
"""

from __future__ import annotations

from dataclasses import dataclass

from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.schemas import (
    ConflictKind,
    CriticalObject,
    InfractionType,
    MetaAction,
    ObjectCategory,
    PathRelation,
)
from leapad_service.sim.history import HistoryFrame

#: a deceleration a DC sequence gives without braking hard (1 m/s less target per half second) [m/s^2]
GENTLE_DECEL = 2.0
_BRAKING = (MetaAction.DC, MetaAction.STOP)
_ON_PATH = (PathRelation.LEADER, PathRelation.MERGING, PathRelation.CROSSING, PathRelation.ON_CROSSING,
            PathRelation.TO_CROSSING)


@dataclass(frozen=True)
class Verdict:
    """What one history frame should have done, and why."""

    decision: MetaAction
    reason: str


def find_object(frame: HistoryFrame, other_id: str | None) -> CriticalObject | None:
    """The road user ``other_id`` in a history frame's scene, if it was reported there."""
    if frame.scene is None or not other_id:
        return None
    return next((o for o in frame.scene.objects if o.id == other_id), None)


def find_signal(frame: HistoryFrame, kind: InfractionType) -> CriticalObject | None:
    """The traffic light (red-light event) or stop sign (stop-sign event) in a history frame's scene."""
    if frame.scene is None:
        return None
    want = ObjectCategory.TRAFFIC_LIGHT if kind is InfractionType.RED_LIGHT else ObjectCategory.STOP_SIGN
    return next((o for o in frame.scene.objects if o.category is want), None)


def was_ahead(obj: CriticalObject | None, ego_length: float) -> bool:
    """Whether a road user was in front of the ego, on or meeting its path."""
    if obj is None:
        return False
    ahead = obj.box is None or obj.box.x > ego_length / 2.0
    return ahead and (obj.path in _ON_PATH or obj.gap is not None)


def gentle_enough(obj: CriticalObject, speed: float, cfg: RulesSettings) -> bool:
    """Whether slowing down gently would have avoided meeting ``obj``: a moving leader or merging car whose
    speed can be matched within the gap, or a crossing road user that clears the conflict area before the ego
    arrives at the gentle deceleration."""
    if obj.category is ObjectCategory.PEDESTRIAN or obj.speed < 1.0:
        return False
    if obj.path is PathRelation.LEADER and obj.gap is not None:
        if obj.closing_speed > speed + 0.3:
            return False  # it comes towards the ego (closing faster than the ego drives): slowing cannot avoid it
        room = max(obj.gap - cfg.standstill_gap_m, 0.5)
        return max(speed - obj.speed, 0.0) ** 2 / (2.0 * room) <= GENTLE_DECEL
    c = obj.conflict
    if c is None or c.kind is ConflictKind.CROSSING:
        return False
    if c.kind in (ConflictKind.MERGE, ConflictKind.CUT_IN) and c.other_distance < c.ego_distance:
        room = max(c.ego_distance - c.other_distance - cfg.standstill_gap_m, 0.5)
        return max(speed - obj.speed, 0.0) ** 2 / (2.0 * room) <= GENTLE_DECEL
    clear = (c.other_exit + (obj.box.length if obj.box else 4.5)) / obj.speed + cfg.yield_margin_s
    if speed <= 0.1 or c.ego_distance >= speed * speed / (2.0 * GENTLE_DECEL):
        return True  # a gentle deceleration alone keeps the ego short of the area: any later arrival is possible
    # the latest arrival a gentle deceleration gives: decelerating all the way to the area
    t_arrive = (speed - (speed * speed - 2.0 * GENTLE_DECEL * c.ego_distance) ** 0.5) / GENTLE_DECEL
    return bool(t_arrive >= clear)


def describe_other(obj: CriticalObject) -> str:
    """A short account of the road user (or light, or sign) in one frame."""
    name = f"{obj.category.value.replace('_', ' ')} {obj.id}"
    if obj.category in (ObjectCategory.TRAFFIC_LIGHT, ObjectCategory.STOP_SIGN):
        return f"{name} {obj.distance:.1f} m ahead" + (f", {obj.state}" if obj.state else "")
    parts = [f"{name}: {obj.path.value}", f"{obj.distance:.1f} m away",
             f"speed {obj.speed:.1f} m/s"]
    if obj.gap is not None:
        parts.append(f"gap {obj.gap:.1f} m")
    if obj.conflict is not None:
        parts.append(f"conflict area {obj.conflict.ego_distance:.1f} m ahead of me, {obj.conflict.other_distance:.1f} m "
                     f"from it, right of way {obj.conflict.right_of_way.value}")
    return ", ".join(parts)


def hesitation_verdicts(frames: list[HistoryFrame], other_id: str, cfg: RulesSettings, v_max: float) -> dict[float, Verdict]:
    """For an accident from behind or the side: the frames that braked or stood without a reason in their scene."""
    reasoner = RuleReasoner(cfg, v_max)
    out = {}
    for f in frames:
        if f.scene is None or f.action not in _BRAKING:
            continue
        ego = f.scene.ego
        action, binding = reasoner.choose(reasoner.bounds(f.scene), ego.speed, ego.target_speed)
        if action in _BRAKING:
            continue  # braking was required here: the one behind should have kept its distance
        out[f.time] = Verdict(action, (
            f"{f.action.value}, which was hesitation: nothing in the scene required it (the binding constraint "
            f"was only: {binding.reason}); {other_id} coming from behind or the side did not expect it. "
            f"Correct decision: {action.value}."))
    return out
