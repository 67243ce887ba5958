"""The ``rules`` backend of the Analytic Process: a deliberate traffic-rule reasoner.

It decides from the :class:`~leapad_service.schemas.SceneDescription` alone (the same information the scene
text D gives an LLM) and keeps no state between decisions. Each critical object, light and sign is analysed on
its own and yields a speed bound with the reason for it: *hard* bounds come from what the ego must be able to
stop for (leaders, pedestrians on or walking into its path, red lights, stop signs, the conflict points of
vehicles with the right of way), *soft* ones from good practice (the two-second rule, passing slowly beside
pedestrians, cruising at the limit). A hard bound from a road user that stands still outside the ego's path is
waited out for a bounded time, then passed at a creep (bounded waiting, as a careful driver does). The
tightest bound, compared with the ego's speed and target, gives the meta-action, and the analysis is written
out in the paper's ``## Reasoning`` / ``## Decision`` format.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from leapad_service.config import RulesSettings
from leapad_service.perception.relations import CORRIDOR_MARGIN_M
from leapad_service.perception.text import object_line
from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    Decision,
    LaneRelation,
    Manoeuvre,
    MetaAction,
    Motion,
    ObjectCategory,
    PathRelation,
    RightOfWay,
    SceneDescription,
)

STANDING = 0.1  # [m/s] a full stop, as the scoring counts it
MOVING = 0.3  # [m/s] slower than this a road user counts as standing
PLANNING_ACCEL = 2.0  #: acceleration the ego is assumed to use when estimating its arrival [m/s^2]
FOE_DECEL = 4.0  #: deceleration a vehicle that must give way is expected to manage [m/s^2]
PASS_BESIDE = 4.0  #: [m/s] passing speed beside pedestrians who stand or wait next to the path
CLEAR_OF_PATH_M = 0.3  #: a standing road user this far outside the ego's footprint can be crept past [m]
FACING_DEG = 135.0  #: a road user heading more than this away from the ego's heading faces it [deg]
#: Below this speed a hard bound is honoured to within HARD_SLACK. A hard bound this low comes from a stop point
#: a few metres ahead (stop_speed(4.8 m) = 3 m/s), so an excess of half a metre per second over one decision
#: period eats most of the margin left; at higher speeds the bound has seconds of room and the wider tolerance
#: avoids DC/AC chatter.
LOW_SPEED = 3.0  # [m/s]
HARD_SLACK = 0.2  # [m/s]


@dataclass(frozen=True)
class Bound:
    """A speed the ego should not exceed, and why."""

    speed: float
    hard: bool
    reason: str
    object_id: str | None = None
    waitable: bool = False  #: from a road user standing clear of the ego's footprint: may be crept past


def time_to_reach(distance: float, speed: float, v_max: float, accel: float = PLANNING_ACCEL) -> float:
    """Time to cover ``distance`` from ``speed``, accelerating at ``accel`` up to ``v_max`` [s]."""
    speed = min(max(speed, 0.0), v_max)
    distance = max(distance, 0.0)
    t_acc = (v_max - speed) / accel
    d_acc = speed * t_acc + 0.5 * accel * t_acc**2
    if distance <= d_acc:
        return (-speed + math.sqrt(speed * speed + 2.0 * accel * distance)) / accel
    return t_acc + (distance - d_acc) / v_max


def _who(obj: CriticalObject) -> str:
    return f"{obj.category.value.replace('_', ' ')} {obj.id}"


class RuleReasoner:
    """Offline Analytic Process: a pure function of the scene and its own traffic-rule parameters."""

    backend = "rules"

    def __init__(self, cfg: RulesSettings, v_max: float, stop_zone_m: float = 4.0) -> None:
        self.cfg = cfg
        self.v_max = v_max
        self.stop_zone_m = stop_zone_m

    def reset(self) -> None:
        """Nothing to forget: every decision depends on its scene alone (kept so all deciders reset alike)."""

    # --- helpers -----------------------------------------------------------------------------------------------
    def stop_speed(self, distance: float) -> float:
        """Highest speed from which the ego still stops within ``distance`` (reaction time included)."""
        b, tau = self.cfg.comfort_decel, self.cfg.reaction_s
        d = max(distance, 0.0)
        return -b * tau + math.sqrt((b * tau) ** 2 + 2.0 * b * d)

    def _cap(self, scene: SceneDescription) -> float:
        return max(min(self.v_max, scene.ego.speed_limit), 1.0)

    def _occupancy(self, scene: SceneDescription, c: Conflict) -> tuple[float, float]:
        """When the ego would enter and have left a conflict area, driving on at its planning acceleration."""
        v, cap = scene.ego.speed, self._cap(scene)
        return time_to_reach(c.ego_distance, v, cap), time_to_reach(c.ego_exit + scene.ego_length, v, cap)

    def _hold(self, scene: SceneDescription, c: Conflict) -> float:
        """Where the ego waits for a conflict: at the stop line if it has not entered the junction yet."""
        route = scene.route
        if not route.in_junction and route.junction_distance is not None and route.junction_distance <= c.ego_distance:
            return route.junction_distance - self.cfg.stop_line_margin_m
        return c.ego_distance - self.cfg.standstill_gap_m

    def _stop_before(self, scene: SceneDescription, c: Conflict) -> float:
        room = self._hold(scene, c)
        # already at the hold point: stay rather than creep towards the conflict
        return self.stop_speed(room) if room > self.cfg.collision_gap_m else 0.0

    # --- leaders -----------------------------------------------------------------------------------------------
    def _leader(self, obj: CriticalObject, gap: float, lead_speed: float, standstill: float) -> list[Bound]:
        # The leader might brake as hard as we plan to: its own stopping distance adds room.
        room = gap - standstill + lead_speed**2 / (2.0 * self.cfg.comfort_decel)
        hard = self.stop_speed(room)
        bounds = [Bound(hard, True, f"{_who(obj)}: gap {gap:.1f} m, speed {lead_speed:.1f} m/s; stopping behind "
                                    f"it allows at most {hard:.1f} m/s", obj.id)]
        if lead_speed > STANDING:
            soft = max((gap - standstill) / self.cfg.headway_s, 0.0)
            bounds.append(Bound(soft, False, f"{_who(obj)}: the two-second rule allows {soft:.1f} m/s", obj.id))
        return bounds

    def _oncoming(self, obj: CriticalObject, gap: float) -> list[Bound]:
        """A road user on the ego's path moving towards it (head-on). Braking cannot open the gap, which keeps
        shrinking at its speed after the ego has stopped: standing still gives it the most room and time to stop
        or pass, so the ego stops; once it stands, the leader rule keeps the ego behind it."""
        ttc = f", time to collision {obj.ttc:.1f} s" if obj.ttc is not None else ""
        return [Bound(0.0, True, f"{_who(obj)} comes towards me on my path: gap {gap:.1f} m, closing at "
                                 f"{obj.closing_speed:.1f} m/s{ttc}; stop and let it stop or pass", obj.id)]

    # --- vehicles whose paths meet the ego's -------------------------------------------------------------------
    def _conflict_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        c, cfg = obj.conflict, self.cfg
        if c.ego_exit + scene.ego_length <= 0.0:
            return []  # the ego has left the conflict area
        length = obj.box.length if obj.box else 4.5
        if c.kind is ConflictKind.PREDICTED:
            return self._predicted_bounds(obj, scene)
        if (c.kind is ConflictKind.MERGE and c.right_of_way is RightOfWay.EGO and obj.speed < MOVING
                and c.other_distance > 0.0):
            # Standing before the merge while it must give way (its red light, a minor link): it is not coming
            # now. Stopping for it would hand it the merge, and a SUMO driver then waits for the ego in turn.
            return []
        if c.kind in (ConflictKind.MERGE, ConflictKind.CUT_IN) and c.other_distance < c.ego_distance:
            # It gets onto the shared lane first: it becomes the leader.
            gap = c.ego_distance - c.other_distance - length if c.kind is ConflictKind.MERGE else c.ego_distance
            if gap >= 0.0:
                return self._leader(obj, gap, obj.speed, cfg.standstill_gap_m)
            speed = min(self._stop_before(scene, c), obj.speed)
            return [Bound(speed, True, f"{_who(obj)} is alongside and merging into my path {c.ego_distance:.1f} m "
                                       f"ahead: drop behind it, at most {speed:.1f} m/s", obj.id)]
        if c.kind is ConflictKind.CUT_IN:
            return []  # it changes in behind the ego's front: it has to fit in behind
        t_in, t_out = self._occupancy(scene, c)
        if c.other_distance <= 0.0 < c.other_exit + length:
            if obj.speed >= MOVING and (c.other_exit + length) / obj.speed < t_in - cfg.yield_margin_s:
                return []  # it will have cleared the area before the ego gets there
            speed = self._stop_before(scene, c) if c.ego_distance > 0.0 else 0.0
            return [Bound(speed, True, f"{_who(obj)} is inside the conflict area {c.ego_distance:.1f} m ahead: "
                                       f"wait until it has cleared, at most {speed:.1f} m/s", obj.id,
                          waitable=obj.speed < MOVING
                          and (c.other_distance > -0.5 or self._beside_straight_path(obj, scene)))]
        if obj.speed < MOVING:
            return []  # standing before the conflict point: it is not coming now
        t_o, t_ox = c.other_distance / obj.speed, (c.other_exit + length) / obj.speed
        overlap = t_o < t_out + cfg.yield_margin_s and t_ox > t_in - cfg.yield_margin_s
        timing = f"reaches the conflict point in {t_o:.1f} s, I would be there in {t_in:.1f}-{t_out:.1f} s"
        row = c.right_of_way
        if row is RightOfWay.EGO or scene.route.in_junction:
            # With the right of way, or committed inside the junction: brake only if it cannot stop any more.
            cannot_stop = c.other_distance < obj.speed**2 / (2.0 * FOE_DECEL) + obj.speed * 0.5
            if not (overlap and cannot_stop and t_o < 3.0 and c.ego_distance > 0.0):
                return []
            speed = self.stop_speed(c.ego_distance - cfg.standstill_gap_m)
            return [Bound(speed, True, f"{_who(obj)} {timing} and cannot stop any more: brake, at most "
                                       f"{speed:.1f} m/s", obj.id)]
        if row is not RightOfWay.OTHER and t_o > t_in + cfg.yield_margin_s:
            return []  # first come, first served, and the ego is there first
        if not overlap or c.ego_distance <= 0.0:
            return []
        speed = self._stop_before(scene, c)
        why = "has the right of way" if row is RightOfWay.OTHER else "gets there first"
        return [Bound(speed, True, f"{_who(obj)} {why} and {timing}: give way, at most {speed:.1f} m/s", obj.id)]

    @staticmethod
    def _beside_straight_path(obj: CriticalObject, scene: SceneDescription) -> bool:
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

    def _predicted_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        c = obj.conflict
        if c.other_time is None or c.other_time > 3.0:
            return []
        t_in, t_out = self._occupancy(scene, c)
        if c.other_time > t_out:
            return []  # the ego is through before it gets there
        gap = self.cfg.pedestrian_gap_m if obj.category is ObjectCategory.PEDESTRIAN else self.cfg.standstill_gap_m
        speed = self.stop_speed(c.ego_distance - gap)
        return [Bound(speed, True, f"{_who(obj)} is in or entering my path in {c.other_time:.1f} s, "
                                   f"{c.ego_distance:.1f} m ahead: stop before it, at most {speed:.1f} m/s", obj.id,
                      waitable=obj.speed < MOVING and c.other_distance > 0.0)]

    # --- pedestrians -------------------------------------------------------------------------------------------
    def _pedestrian_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        cfg, c = self.cfg, obj.conflict
        if obj.path is PathRelation.LEADER and obj.gap is not None:
            speed = self.stop_speed(obj.gap - cfg.pedestrian_gap_m)
            return [Bound(speed, True, f"{_who(obj)} on the road in my path, {obj.gap:.1f} m ahead: stopping "
                                       f"before them allows at most {speed:.1f} m/s", obj.id)]
        if c is None:
            return []
        if c.kind is ConflictKind.PREDICTED:
            return self._predicted_bounds(obj, scene)
        if c.ego_exit <= 0.0 or (obj.box is not None and obj.box.x < scene.ego_length / 2.0 and c.ego_distance < 0.0):
            return []  # the ego's front is past them
        in_path = c.other_distance <= 0.0
        t_in, t_out = self._occupancy(scene, c)
        towards = c.other_time is not None and not in_path
        if towards and not (c.other_time < t_out + cfg.pedestrian_margin_s and
                            obj.speed > 0.0 and (c.other_exit / obj.speed) > t_in - cfg.pedestrian_margin_s):
            towards = False  # the ego is clearly through before they arrive, or they are clear before it comes
        if in_path or towards:
            speed = self._stop_before(scene, c) if c.ego_distance > 0.0 else 0.0
            what = "in my path" if in_path else f"walking into my path in {c.other_time:.1f} s"
            return [Bound(speed, True, f"{_who(obj)} {what} on the crossing {c.ego_distance:.1f} m ahead: give way, "
                                       f"at most {speed:.1f} m/s", obj.id,
                          waitable=in_path and obj.speed < MOVING
                          and c.other_distance + CORRIDOR_MARGIN_M >= CLEAR_OF_PATH_M)]
        if obj.motion is Motion.STOPPED and c.ego_distance < 20.0:
            return [Bound(PASS_BESIDE, False, f"{_who(obj)} stands {c.other_distance:.1f} m beside my path at the "
                                              f"crossing: pass slowly, at most {PASS_BESIDE:.1f} m/s", obj.id)]
        return []

    # --- lights and signs --------------------------------------------------------------------------------------
    def _light_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        v = scene.ego.speed
        line = obj.distance - self.cfg.stop_line_margin_m
        speed = self.stop_speed(line)
        if obj.state == "red":
            return [Bound(speed, True, f"red light {obj.id} {obj.distance:.1f} m ahead: stop at the line, "
                                       f"at most {speed:.1f} m/s", obj.id)]
        if obj.state == "yellow":
            # Whether a comfortable stop is possible is judged against the line itself, not against the margin
            # kept before it: an ego that is (nearly) standing before the line can always stay there, even inside
            # the margin, and must not enter on the coming red.
            if v * v / (2.0 * self.cfg.comfort_decel) <= obj.distance + v * 0.2 and obj.distance > 0.0:
                return [Bound(speed, True, f"yellow light {obj.id} {obj.distance:.1f} m ahead and a comfortable "
                                           f"stop is possible: stop, at most {speed:.1f} m/s", obj.id)]
            return [Bound(self.v_max, False, f"yellow light {obj.id} only {obj.distance:.1f} m ahead: too close "
                                             "to stop comfortably, continue", obj.id)]
        return []

    def _stop_sign_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        if obj.state == "stopped":
            return []  # the full stop is made; the conflict rules decide when to go
        v, zone = scene.ego.speed, self.stop_zone_m
        speed = self.stop_speed(obj.distance - min(zone / 2.0, obj.distance))
        if v < STANDING and obj.distance > zone:
            speed = max(speed, 1.0)  # stopped short of the zone: creep up to the line
        return [Bound(speed, True, f"stop sign {obj.distance:.1f} m ahead, not yet stopped: full stop "
                                   f"at the line, at most {speed:.1f} m/s", obj.id)]

    # --- decision ----------------------------------------------------------------------------------------------
    def _object_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        if obj.category is ObjectCategory.TRAFFIC_LIGHT:
            return self._light_bounds(obj, scene)
        if obj.category is ObjectCategory.STOP_SIGN:
            return self._stop_sign_bounds(obj, scene)
        if obj.category is ObjectCategory.PEDESTRIAN:
            return self._pedestrian_bounds(obj, scene)
        if obj.path is PathRelation.LEADER and obj.gap is not None:
            # closing_speed is measured along the ego's path, so it also holds for a leader in a bend.
            lead = scene.ego.speed - obj.closing_speed
            if lead < -MOVING:
                return self._oncoming(obj, obj.gap)
            lead = max(lead, 0.0)
            return self._leader(obj, obj.gap, lead, self.cfg.standstill_gap_m)
        if obj.conflict is not None:
            return self._conflict_bounds(obj, scene)
        return []

    def _waited_out(self, bound: Bound, scene: SceneDescription) -> Bound:
        """Bounded waiting: after ``patience_s`` standing for a road user that stands still clear of the ego's
        footprint, creep past it (its standing still is re-checked at every decision)."""
        cfg = self.cfg
        if not (bound.hard and bound.waitable and scene.ego.waiting_s >= cfg.patience_s):
            return bound
        return replace(bound, speed=max(bound.speed, cfg.creep_speed), waitable=False,
                       reason=f"{bound.reason}; but I have waited {scene.ego.waiting_s:.0f} s and it stands still "
                              f"clear of my path: creep past at {cfg.creep_speed:.1f} m/s, ready to stop if it moves")

    def bounds(self, scene: SceneDescription) -> list[Bound]:
        """Every speed bound of the scene, cruise first."""
        cruise = min(self.v_max, scene.ego.speed_limit)
        out = [Bound(cruise, False, f"cruise at the speed limit {cruise:.1f} m/s")]
        route = scene.route
        # (read in the order the scene text renders them: the limit is shown only before a junction)
        if (not route.in_junction and route.junction_distance is not None and route.turn_speed is not None
                and route.turn_speed < cruise):
            # slow down before the junction, not in it: its internal lanes' limit follows their curve
            room = max(route.junction_distance, 0.0)
            turn = math.sqrt(route.turn_speed**2 + 2.0 * self.cfg.comfort_decel * room)
            if turn < cruise:
                out.append(Bound(turn, False, f"the {route.manoeuvre.value} {room:.1f} m ahead is driven at "
                                              f"{route.turn_speed:.1f} m/s at most: slow to {turn:.1f} m/s"))
        for obj in scene.objects:
            out += [self._waited_out(b, scene) for b in self._object_bounds(obj, scene)]
        return out

    def choose(self, bounds: list[Bound], speed: float, target: float) -> tuple[MetaAction, Bound]:
        """The meta-action for the tightest bound."""
        binding = min(bounds, key=lambda b: (b.speed, not b.hard))
        hard = min((b.speed for b in bounds if b.hard), default=math.inf)
        if hard < 0.5 or speed - hard > 2.0:
            return MetaAction.STOP, binding
        desired = binding.speed
        if binding.hard and speed < LOW_SPEED and target > desired + HARD_SLACK:
            return MetaAction.DC, binding  # a hard bound at low speed: never aim above it (see LOW_SPEED)
        if desired < target - 0.5 or (speed - desired > 0.7 and target >= speed):
            return MetaAction.DC, binding
        if target + 1.0 <= desired + 0.3:
            return MetaAction.AC, binding
        return MetaAction.IDLE, binding

    def _overtake(self, scene: SceneDescription, binding: Bound) -> tuple[MetaAction, Bound] | None:
        """Pass a vehicle that stands in the ego's lane with room ahead of it (parked, broken down, loading)
        after ``overtake_patience_s``, by a neighbouring lane without standing traffic beside it. The executor
        changes lanes only when SUMO sees room there; the route's own lane changes bring the ego back."""
        route, ego = scene.route, scene.ego
        if route.in_junction or ego.waiting_s < self.cfg.overtake_patience_s or ego.speed > MOVING:
            return None
        objs = {o.id: o for o in scene.objects}
        blocker = objs.get(binding.object_id or "")
        if (blocker is None or blocker.path is not PathRelation.LEADER or blocker.category is ObjectCategory.PEDESTRIAN
                or blocker.speed >= MOVING or blocker.gap is None or blocker.gap > 15.0):
            return None
        front = blocker.gap + (blocker.box.length if blocker.box else 4.5)
        # One that faces the ego on its lane (a two-way lane) waits for the ego to clear its way: the two stand
        # face to face, whatever the junction or the traffic behind it does, until one of them gives way.
        facing = blocker.box is not None and abs(blocker.box.heading) > FACING_DEG
        if not facing and route.junction_distance is not None and route.junction_distance < front + 5.0:
            return None  # waiting at the junction's entry: a queue, not an obstacle
        for o in scene.objects:
            if o.id == blocker.id:
                continue
            ahead = o.distance if o.gap is None else o.gap
            if o.category is ObjectCategory.TRAFFIC_LIGHT and o.state in ("red", "yellow") and ahead < front + 10.0:
                return None  # it waits at a red light
            if not facing and o.path is PathRelation.LEADER and o.speed < MOVING and front < ahead < front + 8.0:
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
                why = ("facing me: it waits for me to clear its way" if facing else "with room ahead of it")
                return action, Bound(binding.speed, True, f"{_who(blocker)} has stood {blocker.gap:.1f} m ahead in my "
                                     f"lane for {ego.waiting_s:.0f} s {why}: change to the "
                                     f"{label.value} to pass it", blocker.id)
        return None

    def decide(self, scene: SceneDescription) -> Decision:
        """Analyse the scene and decide, with the reasoning written out."""
        ego = scene.ego
        bounds = self.bounds(scene)
        action, binding = self.choose(bounds, ego.speed, ego.target_speed)
        if action is MetaAction.STOP:
            passing = self._overtake(scene, binding)
            if passing is not None:
                action, binding = passing
                bounds.append(binding)
        lines = ["Scene analysis:"]
        lines += [object_line(o) for o in scene.objects] or ["- no critical objects"]
        lines.append("Constraints on my speed:")
        lines += [f"- {'must' if b.hard else 'should'}: {b.reason}" for b in bounds]
        lines.append(
            f"Ego speed {ego.speed:.1f} m/s, target {ego.target_speed:.1f} m/s. The binding constraint is: "
            f"{binding.reason}. So I choose {action.value}."
        )
        ids = [b.object_id for b in bounds if b.object_id and b.speed <= binding.speed + 0.5]
        return Decision(action=action, reasoning="\n".join(lines), objects=list(dict.fromkeys(ids)),
                        backend=self.backend)
