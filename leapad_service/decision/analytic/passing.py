"""Passing a vehicle that stands in the ego's lane or faces the ego on it, by a free lane beside it (a lane
change, not a creep)."""

from __future__ import annotations

from leapad_service.decision.analytic.bounds import FOE_DECEL, MOVING, Bound, Kinematics, who
from leapad_service.decision.analytic.deadlock import RELEASED
from leapad_service.schemas import LaneRelation, MetaAction, ObjectCategory, PathRelation, SceneDescription

FACING_DEG = 135.0  #: a road user heading more than this away from the ego's heading faces it [deg]


def pass_standing(k: Kinematics, scene: SceneDescription, binding: Bound) -> tuple[MetaAction, Bound] | None:
    """Pass the vehicle that holds the ego (``binding``'s object) by a neighbouring lane without standing
    traffic beside it.

    - One that stands with room ahead of it (parked, broken down, loading): after ``overtake_patience_s``.
    - One that faces the ego on its lane (a lane both directions share) waits for the ego to clear its way as
      the ego waits for it, a standoff only a lane change ends: after ``patience_s`` if it stands, at once if it
      comes towards the ego (as SUMO's drivers leave a shared lane for the one beside it), while the ego can
      still stop for it should the change not happen.

    The executor changes lanes only when SUMO sees room there; the route's own lane changes bring the ego
    back."""
    route, ego, cfg = scene.route, scene.ego, k.cfg
    if route.in_junction:
        return None  # SUMO changes no lanes inside a junction
    objs = {o.id: o for o in scene.objects}
    blocker = objs.get(binding.object_id or "")
    if (blocker is None or blocker.path is not PathRelation.LEADER or blocker.category is ObjectCategory.PEDESTRIAN
            or blocker.gap is None):
        return None
    facing = blocker.box is not None and abs(blocker.box.heading) > FACING_DEG
    if facing and blocker.speed >= MOVING:
        # its own stopping travel: it stops for the ego ahead of it on its lane, after its reaction time
        room = blocker.gap - cfg.standstill_gap_m - blocker.speed * cfg.reaction_s - blocker.speed**2 / (2 * FOE_DECEL)
        if k.stop_speed(room) < ego.speed:
            return None  # too close to change lanes at this speed: stop first
    elif ego.speed > MOVING:
        return None
    elif facing and ego.waiting_s < cfg.patience_s:
        return None
    elif not facing and (ego.waiting_s < cfg.overtake_patience_s or blocker.speed >= MOVING or blocker.gap > 15.0):
        return None
    front = blocker.gap + (blocker.box.length if blocker.box else 4.5)
    if not facing and route.junction_distance is not None and route.junction_distance < front + 5.0:
        return None  # waiting at the junction's entry: a queue, not an obstacle
    for o in () if facing else scene.objects:  # one facing the ego waits for the ego, not for a light or queue
        if o.id == blocker.id:
            continue
        ahead = o.distance if o.gap is None else o.gap
        if o.category is ObjectCategory.TRAFFIC_LIGHT and o.state in ("red", "yellow") and ahead < front + 10.0:
            return None  # it waits at a red light
        if o.path is PathRelation.LEADER and o.speed < MOVING and front < ahead < front + 8.0:
            return None  # a queue stands ahead of it
    sides = [(1, route.lanes_left, LaneRelation.LEFT), (-1, route.lanes_right, LaneRelation.RIGHT)]
    sides.sort(key=lambda s: (-(s[0] * route.lane_change > 0), -s[0]))  # towards the route first, then left
    for direction, lanes, label in sides:
        if lanes == 0:
            continue
        side_busy = any(o.lane is label and o.box is not None and -10.0 < o.box.x < front + 10.0
                        and o.speed < blocker.speed + 2.0 for o in scene.objects)
        if not side_busy:
            action = MetaAction.LCL if direction > 0 else MetaAction.LCR
            if facing and blocker.speed >= MOVING:
                why = (f"{who(blocker)} comes towards me in my lane {blocker.gap:.1f} m ahead: neither of us can "
                       "pass the other in it, and waiting does not end that")
            elif facing:
                why = (f"{who(blocker)} stands {blocker.gap:.1f} m ahead in my lane facing me ({RELEASED}): it "
                       f"waits for me to clear its way as I wait for it, and I have waited {ego.waiting_s:.0f} s")
            else:
                why = (f"{who(blocker)} has stood {blocker.gap:.1f} m ahead in my lane for {ego.waiting_s:.0f} s "
                       "with room ahead of it")
            return action, Bound(binding.speed, True, f"{why}: change to the {label.value} to pass it", blocker.id)
    return None
