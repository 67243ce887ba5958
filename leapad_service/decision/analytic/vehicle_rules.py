"""Bounds from vehicles: leaders on the ego's path, road users coming towards it on its path, and the vehicles
whose paths meet the ego's at a junction (SUMO's junction model says who gives way) or by a lane change."""

from __future__ import annotations

import math

from leapad_service.decision.analytic.bounds import (
    CLEAR_OF_PATH_M,
    FOE_DECEL,
    MOVING,
    STANDING,
    Bound,
    Kinematics,
    cannot_stop,
    who,
)
from leapad_service.schemas import ConflictKind, CriticalObject, Manoeuvre, ObjectCategory, RightOfWay, SceneDescription


def leader_bounds(k: Kinematics, obj: CriticalObject, gap: float, lead_speed: float) -> list[Bound]:
    """Stop behind a road user ahead on the path, and keep two seconds behind one that drives."""
    cfg = k.cfg
    # The leader might brake as hard as we plan to: its own stopping distance adds room.
    room = gap - cfg.standstill_gap_m + lead_speed**2 / (2.0 * cfg.comfort_decel)
    hard = k.stop_speed(room)
    bounds = [Bound(hard, True, f"{who(obj)}: gap {gap:.1f} m, speed {lead_speed:.1f} m/s; stopping behind "
                                f"it allows at most {hard:.1f} m/s", obj.id)]
    if lead_speed > STANDING:
        soft = max((gap - cfg.standstill_gap_m) / cfg.headway_s, 0.0)
        bounds.append(Bound(soft, False, f"{who(obj)}: the two-second rule allows {soft:.1f} m/s", obj.id))
    return bounds


def oncoming_bounds(k: Kinematics, obj: CriticalObject, gap: float, scene: SceneDescription) -> list[Bound]:
    """A road user on the ego's path moving towards it (head-on, or on a lane both directions share).

    Braking cannot open the gap, which keeps shrinking at its speed after the ego has stopped: standing still
    gives it the most room and time to stop or pass, so the ego stops; once it stands, the leader rule keeps the
    ego behind it. Inside a junction the ego first clears the junction where the gap leaves room for both to
    stop: stopped inside, it blocks the junction's other streams, and the traffic they hold back can hold back
    the oncoming road user's way aside in turn (a face-to-face standoff in the middle of the junction).
    """
    ttc = f", time to collision {obj.ttc:.1f} s" if obj.ttc is not None else ""
    seen = (f"{who(obj)} comes towards me on my path: gap {gap:.1f} m, closing at {obj.closing_speed:.1f} m/s"
            f"{ttc}")
    route, cfg = scene.route, k.cfg
    if route.in_junction and route.junction_exit is not None:
        # it stops for the ego ahead of it on its lane, after its reaction time
        its_travel = obj.speed * cfg.reaction_s + obj.speed**2 / (2.0 * FOE_DECEL)
        room = gap - cfg.standstill_gap_m - its_travel
        out = route.junction_exit + scene.ego_length  # where the ego's rear has left the junction
        if room >= out > 0.0:
            speed = k.stop_speed(out)
            return [Bound(speed, True, f"{seen}; clear the junction {route.junction_exit:.1f} m ahead and stop "
                                       f"after it, at most {speed:.1f} m/s", obj.id)]
    return [Bound(0.0, True, f"{seen}; stop and let it stop or pass", obj.id)]


def conflict_bounds(k: Kinematics, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
    """A vehicle whose path meets the ego's at a junction or by a lane change."""
    c, cfg = obj.conflict, k.cfg
    if c is None:
        raise ValueError(f"{obj.id} has no conflict: conflict_bounds is for the objects whose path meets the ego's")
    if c.ego_exit + scene.ego_length <= 0.0:
        return []  # the ego has left the conflict area
    length = obj.box.length if obj.box else 4.5
    if c.kind is ConflictKind.PREDICTED:
        return predicted_bounds(k, obj, scene)
    if (c.kind is ConflictKind.MERGE and c.right_of_way is RightOfWay.EGO
            and not cannot_stop(obj.speed, c.other_distance)):
        # SUMO's junction model: a vehicle on a link that must give way to the ego's (its red light, g, m, s) and
        # that has not entered the junction yet waits until the ego has passed. Stopping for it hands it the
        # merge, and a stream of such vehicles each takes the gap the waiting ego leaves: the ego stood at its
        # green light. Only one that can no longer stop gets onto the lane first.
        return []
    if c.kind in (ConflictKind.MERGE, ConflictKind.CUT_IN) and c.other_distance < c.ego_distance:
        # It gets onto the shared lane first: it becomes the leader.
        gap = c.ego_distance - c.other_distance - length if c.kind is ConflictKind.MERGE else c.ego_distance
        if gap >= 0.0:
            return leader_bounds(k, obj, gap, obj.speed)
        speed = min(k.stop_before(scene, c), obj.speed)
        # Standing beside the ego before the merge, it is not getting ahead: it waits for the ego, whose front is
        # about as far from the merge as its own. Nothing of it is in the ego's lane before the merge area, and
        # creeping on puts the ego first there.
        standing = obj.speed < MOVING and c.other_distance > 0.0
        return [Bound(speed, True, f"{who(obj)} is alongside and merging into my path {c.ego_distance:.1f} m "
                                   f"ahead: drop behind it, at most {speed:.1f} m/s", obj.id,
                      waits_for_me="it stands beside me before the merge, no farther on than I am" if standing else "")]
    if c.kind is ConflictKind.CUT_IN:
        return []  # it changes in behind the ego's front: it has to fit in behind
    t_in, t_out = k.occupancy(scene, c)
    if c.other_distance <= 0.0 < c.other_exit + length:
        if obj.speed >= MOVING and (c.other_exit + length) / obj.speed < t_in - cfg.yield_margin_s:
            return []  # it will have cleared the area before the ego gets there
        speed = k.stop_before(scene, c) if c.ego_distance > 0.0 else 0.0
        return [Bound(speed, True, f"{who(obj)} is inside the conflict area {c.ego_distance:.1f} m ahead: "
                                   f"wait until it has cleared, at most {speed:.1f} m/s", obj.id,
                      waitable=obj.speed < MOVING and (c.other_distance > -0.5 or beside_straight_path(obj, scene)))]
    if obj.speed < MOVING:
        return []  # standing before the conflict point: it is not coming now
    t_o, t_ox = c.other_distance / obj.speed, (c.other_exit + length) / obj.speed
    overlap = t_o < t_out + cfg.yield_margin_s and t_ox > t_in - cfg.yield_margin_s
    timing = f"reaches the conflict point in {t_o:.1f} s, I would be there in {t_in:.1f}-{t_out:.1f} s"
    row = c.right_of_way
    if row is RightOfWay.EGO or scene.route.in_junction:
        # With the right of way, or committed inside the junction: brake only if it cannot stop any more.
        if not (overlap and cannot_stop(obj.speed, c.other_distance) and t_o < 3.0 and c.ego_distance > 0.0):
            return []
        speed = k.stop_speed(c.ego_distance - cfg.standstill_gap_m)
        return [Bound(speed, True, f"{who(obj)} {timing} and cannot stop any more: brake, at most "
                                   f"{speed:.1f} m/s", obj.id)]
    if row is not RightOfWay.OTHER and t_o > t_in + cfg.yield_margin_s:
        return []  # first come, first served, and the ego is there first
    if not overlap or c.ego_distance <= 0.0:
        return []
    speed = k.stop_before(scene, c)
    why = "has the right of way" if row is RightOfWay.OTHER else "gets there first"
    return [Bound(speed, True, f"{who(obj)} {why} and {timing}: give way, at most {speed:.1f} m/s", obj.id)]


def beside_straight_path(obj: CriticalObject, scene: SceneDescription) -> bool:
    """Whether the object's footprint lies outside the ego's corridor, where the ego goes straight on.

    A road user can stand inside a conflict area (SUMO's overlap of the two lanes) and still leave the ego's
    own corridor free: a left-turner waiting in the junction for the oncoming ego to pass, its front just
    over the lane's edge. Straight ahead the ego's corridor is its own frame's x axis, so the box decides;
    on a turn the corridor curves, and the object stays unwaitable.
    """
    box = obj.box
    if box is None or scene.route.manoeuvre is not Manoeuvre.STRAIGHT or box.x <= 0.0:
        return False
    h = math.radians(box.heading)
    half = box.length / 2.0 * abs(math.sin(h)) + box.width / 2.0 * abs(math.cos(h))
    return abs(box.y) - half >= scene.ego_width / 2.0 + CLEAR_OF_PATH_M


def predicted_bounds(k: Kinematics, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
    """A road user whose present course takes it into the ego's path within the prediction horizon."""
    c = obj.conflict
    if c is None:
        raise ValueError(f"{obj.id} has no conflict: predicted_bounds is for the objects predicted into the ego's path")
    if c.other_time is None or c.other_time > 3.0:
        return []
    t_in, t_out = k.occupancy(scene, c)
    if c.other_time > t_out:
        return []  # the ego is through before it gets there
    gap = k.cfg.pedestrian_gap_m if obj.category is ObjectCategory.PEDESTRIAN else k.cfg.standstill_gap_m
    speed = k.stop_speed(c.ego_distance - gap)
    return [Bound(speed, True, f"{who(obj)} is in or entering my path in {c.other_time:.1f} s, "
                               f"{c.ego_distance:.1f} m ahead: stop before it, at most {speed:.1f} m/s", obj.id,
                  waitable=obj.speed < MOVING and c.other_distance > 0.0)]
