"""Behavioural reasoning: why each critical object matters for the ego's decision (pure text rules)."""

from __future__ import annotations

from leapad_service.schemas import CriticalObject, EgoState, LaneRelation, Manoeuvre, Motion, ObjectCategory, RouteContext

COMFORT_DECEL = 3.0  # [m/s^2] used to say whether a stop is still comfortable
CUT_IN_LATERAL_SPEED = 0.3  # [m/s] lateral speed towards the ego lane that signals a lane change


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


def stop_sign_reasoning(distance: float, all_way: bool) -> str:
    """Why a stop sign matters."""
    kind = "all-way stop" if all_way else "stop sign"
    return f"A {kind}: come to a full stop at the line, then proceed only when the intersection is clear."


def object_reasoning(obj: CriticalObject, lateral_speed: float, route: RouteContext) -> str:
    """Why a road user matters, from its lane, motion and time to collision."""
    ahead = obj.box is not None and obj.box.x > 0
    if obj.category is ObjectCategory.PEDESTRIAN:
        if obj.lane is LaneRelation.CROSSING:
            return "A pedestrian on the crossing: stop and let them cross." if ahead else \
                "A pedestrian on a crossing beside you: do not turn into them."
        if obj.lane is LaneRelation.SIDEWALK:
            return "On the sidewalk: be ready to stop if they step onto the road."
        return "A pedestrian on the road in front of you: slow down and stop if needed." if ahead else \
            "A pedestrian on the road beside you: keep clear."
    if obj.lane is LaneRelation.EGO_LANE and ahead:
        if obj.motion is Motion.STOPPED:
            return f"Standing in your lane with {obj.gap or 0:.0f} m free: stop behind it."
        if obj.ttc is not None and obj.ttc < 4.0:
            return f"Slower in your lane, time to collision {obj.ttc:.1f} s: slow down now."
        if obj.motion is Motion.APPROACHING:
            return "Slower than you in your lane: reduce speed to keep a two-second gap."
        return "Moving ahead in your lane: follow it at a safe distance."
    if obj.lane in (LaneRelation.LEFT, LaneRelation.RIGHT):
        towards = -lateral_speed if obj.lane is LaneRelation.LEFT else lateral_speed
        if ahead and towards > CUT_IN_LATERAL_SPEED:
            return "Moving into your lane ahead (cut-in): be ready to brake."
        if obj.category is ObjectCategory.BICYCLE:
            return f"A cyclist in the {obj.lane.value}: pass with a safe lateral distance."
        return f"In the {obj.lane.value}: no conflict while it keeps its lane."
    if obj.lane is LaneRelation.OPPOSITE:
        if route.manoeuvre is Manoeuvre.LEFT:
            return "Oncoming traffic: yield to it before turning left."
        return "Oncoming in the opposite lane: no conflict."
    if obj.lane is LaneRelation.CROSSING:
        if obj.motion is Motion.STOPPED:
            return "Waiting on a crossing road: watch whether it pulls out."
        return "Crossing traffic at the intersection: yield if it has the right of way or is close."
    return "Near your path: keep watching it."
