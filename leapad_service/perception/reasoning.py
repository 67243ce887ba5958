"""Behavioural reasoning C_r: why each critical object matters for the ego's decision (pure text rules)."""

from __future__ import annotations

from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    EgoState,
    LaneRelation,
    Motion,
    ObjectCategory,
    PathRelation,
    RightOfWay,
)

COMFORT_DECEL = 3.0  # [m/s^2] used to say whether a stop is still comfortable


def stopping_distance(speed: float, decel: float = COMFORT_DECEL) -> float:
    """Distance to stop from ``speed`` at ``decel`` [m]."""
    return speed * speed / (2.0 * decel)


def light_reasoning(colour: str, distance: float, ego: EgoState) -> str:
    """Why a traffic light matters."""
    if colour == "red":
        return "It is red: stop before the stop line."
    if colour == "yellow":
        if stopping_distance(ego.speed) <= distance:
            return "It is yellow and a comfortable stop is still possible: stop at the line."
        return "It is yellow but too close to stop comfortably: continue through carefully."
    if colour == "green":
        return "It is green: proceed, watching for road users in the intersection."
    return "It is off: treat the intersection as unsignalised and yield."


def stop_sign_reasoning(all_way: bool, stopped: bool) -> str:
    """Why a stop sign matters."""
    kind = "all-way stop" if all_way else "stop sign"
    if stopped:
        return f"A {kind}: you have made the full stop; proceed when the intersection is clear."
    return f"A {kind}: come to a full stop at the line, then proceed only when the intersection is clear."


def _pedestrian(obj: CriticalObject) -> str:
    c = obj.conflict
    if obj.path is PathRelation.LEADER:
        return "A pedestrian on the road in your path: slow down and stop if needed."
    if c is None:
        return "Away from your path: keep watching in case they step onto the road."
    if c.kind is ConflictKind.PREDICTED:
        return "On the road and heading into your path: brake."
    if c.other_distance <= 0.0:
        return "In your path on the crossing: stop before the crossing and let them cross."
    if c.other_time is not None:
        return (f"Walking towards your path, there in {c.other_time:.1f} s: give way and stop before the crossing "
                "unless you are clearly through before them.")
    if obj.motion is Motion.STOPPED:
        if obj.path is PathRelation.TO_CROSSING:
            return "Waiting beside the crossing: slow down and be ready to stop if they step onto it."
        return "Standing on the crossing beside your path: pass slowly and stop if they move towards you."
    return "Walking away from your path: no conflict once they are clear."


def _conflict(obj: CriticalObject, c: Conflict) -> str:
    if c.kind is ConflictKind.CUT_IN:
        return "Changing into your lane ahead (cut-in): let it in and be ready to brake."
    if c.kind is ConflictKind.PREDICTED:
        return "Its present course cuts across your path: brake."
    if c.other_distance <= 0.0 < c.other_exit:
        return "It is already in the conflict area: wait until it has cleared."
    if c.kind is ConflictKind.MERGE and c.other_distance < c.ego_distance:
        return "It reaches the merge point before you: let it in and follow it at a safe distance."
    if obj.motion is Motion.STOPPED:
        return "It is standing before the conflict point: watch whether it pulls out."
    if c.right_of_way is RightOfWay.OTHER:
        return "It has the right of way at the conflict point: let it pass before you enter."
    if c.right_of_way is RightOfWay.EGO:
        return "You have the right of way and it must give way: go on, but check that it slows down."
    return "First come, first served: enter only if you are clearly there first."


def object_reasoning(obj: CriticalObject, oncoming: bool = False) -> str:
    """Why a road user matters, from its path relation, conflict point and time to collision; ``oncoming``: a
    leader that comes towards the ego along its path."""
    if obj.category is ObjectCategory.PEDESTRIAN:
        return _pedestrian(obj)
    if obj.path is PathRelation.LEADER:
        if obj.motion is not Motion.STOPPED and oncoming:
            ttc = f", time to collision {obj.ttc:.1f} s" if obj.ttc is not None else ""
            return f"Coming towards you on your path{ttc}: stop before it and keep clear."
        if obj.motion is Motion.STOPPED:
            return f"Standing on your path with {obj.gap or 0:.0f} m free: stop behind it."
        if obj.ttc is not None and obj.ttc < 4.0:
            return f"Slower on your path, time to collision {obj.ttc:.1f} s: slow down now."
        if obj.motion is Motion.APPROACHING:
            return "Slower than you on your path: reduce speed to keep a two-second gap."
        return "Moving ahead on your path: follow it at a safe distance."
    if obj.conflict is not None:
        return _conflict(obj, obj.conflict)
    if obj.category is ObjectCategory.BICYCLE:
        return "A cyclist whose path does not meet yours: pass with a safe lateral distance."
    if obj.lane is LaneRelation.OPPOSITE:
        return "Oncoming; its path does not meet yours."
    return "Its path does not meet yours: no conflict while it keeps its course."
