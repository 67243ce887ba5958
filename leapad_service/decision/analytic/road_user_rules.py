"""Bounds from pedestrians, traffic lights and stop signs."""

from __future__ import annotations

from leapad_service.decision.analytic.bounds import (
    CLEAR_OF_PATH_M,
    MOVING,
    STANDING,
    Bound,
    Kinematics,
    comfortable_stop,
    who,
)
from leapad_service.decision.analytic.vehicle_rules import predicted_bounds
from leapad_service.perception.relations import CORRIDOR_MARGIN_M
from leapad_service.schemas import (
    ConflictKind,
    CriticalObject,
    Motion,
    PathRelation,
    RightOfWay,
    SceneDescription,
)

PASS_BESIDE = 4.0  #: [m/s] passing speed beside pedestrians who stand or wait next to the path
UNSIGNALISED_MINOR = "m"  #: SUMO's state of a link that yields without a signal (over a zebra crossing)


def pedestrian_bounds(k: Kinematics, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
    """Pedestrians on the road in the path, on or walking onto a crossing the path goes over, or beside it."""
    cfg, c = k.cfg, obj.conflict
    if obj.path is PathRelation.LEADER and obj.gap is not None:
        speed = k.stop_speed(obj.gap - cfg.pedestrian_gap_m)
        return [Bound(speed, True, f"{who(obj)} on the road in my path, {obj.gap:.1f} m ahead: stopping "
                                   f"before them allows at most {speed:.1f} m/s", obj.id)]
    if c is None:
        return []
    if c.kind is ConflictKind.PREDICTED:
        return predicted_bounds(k, obj, scene)
    if c.ego_exit <= 0.0 or (obj.box is not None and obj.box.x < scene.ego_length / 2.0 and c.ego_distance < 0.0):
        return []  # the ego's front is past them
    in_path = c.other_distance <= 0.0
    t_in, t_out = k.occupancy(scene, c)
    towards = c.other_time is not None and not in_path
    if towards and c.other_time is not None and not (c.other_time < t_out + cfg.pedestrian_margin_s and
                                                     obj.speed > 0.0 and
                                                     (c.other_exit / obj.speed) > t_in - cfg.pedestrian_margin_s):
        towards = False  # the ego is clearly through before they arrive, or they are clear before it comes
    if in_path or towards:
        speed = k.stop_before(scene, c) if c.ego_distance > 0.0 else 0.0
        what = "in my path" if in_path else f"walking into my path in {c.other_time:.1f} s"
        return [Bound(speed, True, f"{who(obj)} {what} on the crossing {c.ego_distance:.1f} m ahead: give way, "
                                   f"at most {speed:.1f} m/s", obj.id,
                      waitable=in_path and obj.speed < MOVING
                      and c.other_distance + CORRIDOR_MARGIN_M >= CLEAR_OF_PATH_M)]
    if (obj.motion is Motion.STOPPED and c.right_of_way is RightOfWay.OTHER and c.ego_link == UNSIGNALISED_MINOR
            and c.ego_distance > 0.0):
        # An unsignalised crossing SUMO's junction model gives them (a zebra: the ego's link is minor):
        # standing at its edge with their walk leading over it, they may step on at any moment, and from a
        # passing speed the ego could not stop in the second that takes. (At a signal, a pedestrian standing
        # at the kerb waits for their own green: passed slowly, below.) Give way as to someone walking onto
        # it; the deadlock rule creeps past after patience_s if they keep standing, clear of the footprint.
        speed = k.stop_before(scene, c)
        return [Bound(speed, True, f"{who(obj)} waits {c.other_distance:.1f} m from the crossing "
                                   f"{c.ego_distance:.1f} m ahead, where they have the right of way: give way, "
                                   f"at most {speed:.1f} m/s", obj.id, waitable=True)]
    if obj.motion is Motion.STOPPED and c.ego_distance < 20.0:
        return [Bound(PASS_BESIDE, False, f"{who(obj)} stands {c.other_distance:.1f} m beside my path at the "
                                          f"crossing: pass slowly, at most {PASS_BESIDE:.1f} m/s", obj.id)]
    return []


def light_bounds(k: Kinematics, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
    """Stop at a red light, and at a yellow one where a comfortable stop is possible."""
    v = scene.ego.speed
    line = obj.distance - k.cfg.stop_line_margin_m
    speed = k.stop_speed(line)
    if obj.state == "red":
        return [Bound(speed, True, f"red light {obj.id} {obj.distance:.1f} m ahead: stop at the line, "
                                   f"at most {speed:.1f} m/s", obj.id)]
    if obj.state == "yellow":
        # Whether a comfortable stop is possible is judged against the line itself, not against the margin
        # kept before it: an ego that is (nearly) standing before the line can always stay there, even inside
        # the margin, and must not enter on the coming red.
        if comfortable_stop(obj.distance, v, k.cfg.comfort_decel):
            return [Bound(speed, True, f"yellow light {obj.id} {obj.distance:.1f} m ahead and a comfortable "
                                       f"stop is possible: stop, at most {speed:.1f} m/s", obj.id)]
        return [Bound(k.v_max, False, f"yellow light {obj.id} only {obj.distance:.1f} m ahead: too close "
                                      "to stop comfortably, continue", obj.id)]
    return []


def stop_sign_bounds(k: Kinematics, obj: CriticalObject, scene: SceneDescription, zone: float) -> list[Bound]:
    """A full stop in the last ``zone`` metres before a stop sign's line, until it is made."""
    if obj.state == "stopped":
        return []  # the full stop is made; the conflict rules decide when to go
    v = scene.ego.speed
    speed = k.stop_speed(obj.distance - min(zone / 2.0, obj.distance))
    if v < STANDING and obj.distance > zone:
        speed = max(speed, 1.0)  # stopped short of the zone: creep up to the line
    return [Bound(speed, True, f"stop sign {obj.distance:.1f} m ahead, not yet stopped: full stop "
                               f"at the line, at most {speed:.1f} m/s", obj.id)]
