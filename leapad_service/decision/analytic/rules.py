"""The ``rules`` backend of the Analytic Process: a deliberate traffic-rule reasoner.

Each critical object, light and sign is analysed on its own and yields a speed bound with the reason for
it: *hard* bounds come from what the ego must be able to stop for (leaders, pedestrians, red lights, stop
signs, cross traffic with the right of way), *soft* ones from good practice (the two-second rule, cruising
at the limit). The tightest bound, compared with the ego's speed and target, gives the meta-action, and the
analysis is written out in the paper's ``## Reasoning`` / ``## Decision`` format.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from leapad_service.config import RulesSettings
from leapad_service.perception.captions import object_line
from leapad_service.perception.geometry import velocity_local
from leapad_service.schemas import (
    CriticalObject,
    Decision,
    LaneRelation,
    Manoeuvre,
    MetaAction,
    Motion,
    ObjectCategory,
    SceneDescription,
)

#: link states on which the ego must give way to cross traffic (minor, equal, stop, all-way, permissive green)
YIELD_STATES = frozenset("m=swg")
STANDING = 0.1  # [m/s] a full stop, as the scoring counts it
CUT_IN_LATERAL_SPEED = 0.3  # [m/s]
CUT_IN_RANGE_M = 25.0
IMMINENT_S = 3.0  # [s] horizon of the constant-velocity collision prediction


@dataclass(frozen=True)
class Bound:
    """A speed the ego should not exceed, and why."""

    speed: float
    hard: bool
    reason: str
    object_id: str | None = None


#: acceleration the ego is assumed to use when estimating its arrival at a conflict point [m/s^2]
PLANNING_ACCEL = 2.0


def time_to_reach(distance: float, speed: float, v_max: float, accel: float = PLANNING_ACCEL) -> float:
    """Time to cover ``distance`` from ``speed``, accelerating at ``accel`` up to ``v_max`` [s]."""
    speed = min(max(speed, 0.0), v_max)
    t_acc = (v_max - speed) / accel
    d_acc = speed * t_acc + 0.5 * accel * t_acc**2
    if distance <= d_acc:
        return (-speed + math.sqrt(speed * speed + 2.0 * accel * distance)) / accel
    return t_acc + (distance - d_acc) / v_max


def format_reply(reasoning: str, action: MetaAction) -> str:
    """The paper's output format."""
    return f"## Reasoning\n{reasoning.strip()}\n## Decision\n{action.value}"


class RuleReasoner:
    """Offline Analytic Process; stateful only for the stop signs it has already stopped at."""

    backend = "rules"

    def __init__(self, cfg: RulesSettings, v_max: float, stop_zone_m: float = 4.0) -> None:
        self.cfg = cfg
        self.v_max = v_max
        self.stop_zone_m = stop_zone_m
        self._stopped_at: set[str] = set()

    def reset(self) -> None:
        """Forget the stop signs of the previous episode."""
        self._stopped_at.clear()

    # --- speed bounds ----------------------------------------------------------------------------------------
    def stop_speed(self, distance: float) -> float:
        """Highest speed from which the ego still stops within ``distance`` (reaction time included)."""
        b, tau = self.cfg.comfort_decel, self.cfg.reaction_s
        d = max(distance, 0.0)
        return -b * tau + math.sqrt((b * tau) ** 2 + 2.0 * b * d)

    def _leader(self, obj: CriticalObject, gap: float, lead_speed: float, standstill: float) -> list[Bound]:
        # The leader might brake as hard as we plan to: its own stopping distance adds room.
        room = gap - standstill + lead_speed**2 / (2.0 * self.cfg.comfort_decel)
        hard = self.stop_speed(room)
        soft = max((gap - standstill) / self.cfg.headway_s, 0.0) if lead_speed > STANDING else hard
        what = f"{obj.category.value} {obj.id}"
        bounds = [Bound(hard, True, f"{what}: gap {gap:.1f} m, speed {lead_speed:.1f} m/s; "
                                    f"stopping behind it allows at most {hard:.1f} m/s", obj.id)]
        if lead_speed > STANDING:
            bounds.append(Bound(soft, False, f"{what}: the two-second rule allows {soft:.1f} m/s", obj.id))
        return bounds

    def _object_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        box = obj.box
        if box is None:
            return []
        cfg = self.cfg
        ahead = box.x > 0
        vf, vl = velocity_local(obj.speed, box.heading)
        if obj.category is ObjectCategory.PEDESTRIAN:
            return self._pedestrian_bounds(obj, scene, vl)
        if obj.gap is not None and ahead and obj.lane is not LaneRelation.OPPOSITE:
            # closing_speed is measured along the ego's path, so it also holds for a leader in a bend.
            return self._leader(obj, obj.gap, max(scene.ego.speed - obj.closing_speed, 0.0), cfg.standstill_gap_m)
        if obj.lane in (LaneRelation.LEFT, LaneRelation.RIGHT) and ahead and box.x < CUT_IN_RANGE_M:
            towards = -vl if box.y > 0 else vl
            if towards > CUT_IN_LATERAL_SPEED:
                extent = box.length / 2.0
                gap = max(box.x - extent - scene.ego_length / 2.0, 0.0)
                return self._leader(obj, gap, max(vf, 0.0), cfg.standstill_gap_m)
        bounds = []
        if obj.lane in (LaneRelation.CROSSING, LaneRelation.OPPOSITE) and obj.motion is not Motion.STOPPED:
            bounds += self._conflict_bounds(obj, scene, vf, vl)
            bounds += self._all_way_bounds(obj, scene)
        if obj.motion is not Motion.STOPPED:
            bounds += self._imminent_bounds(obj, scene, vf, vl)
        return bounds

    def _all_way_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        """All-way stop: first come, first served; whoever is already moving through goes first."""
        route = scene.route
        if route.link_state != "w" or route.in_junction or route.junction_distance is None:
            return []
        if route.junction_distance > self.stop_zone_m + self.cfg.standstill_gap_m or obj.speed < 0.5:
            return []
        if obj.motion is Motion.RECEDING or obj.distance > self.cfg.cross_traffic_range_m / 2.0:
            return []
        return [Bound(0.0, True, f"all-way stop: {obj.category.value} {obj.id} is already moving through the "
                                 "intersection, let it go first", obj.id)]

    def _imminent_bounds(self, obj: CriticalObject, scene: SceneDescription, vf: float, vl: float) -> list[Bound]:
        """Constant-velocity prediction: will this object's footprint meet the ego's ahead within seconds?"""
        box, ego = obj.box, scene.ego
        rvx, rvy = vf - ego.speed, vl
        rv2 = rvx * rvx + rvy * rvy
        if rv2 < 0.25:
            return []
        t_star = -(box.x * rvx + box.y * rvy) / rv2
        if not 0.0 < t_star < IMMINENT_S:
            return []
        cx, cy = box.x + rvx * t_star, box.y + rvy * t_star
        meets = abs(cx) < (scene.ego_length + box.length) / 2.0 + 0.5 and abs(cy) < (scene.ego_width + box.width) / 2.0 + 0.3
        if not meets or box.x + vf * t_star <= scene.ego_length / 2.0 - 1.0:
            return []  # no contact, or the contact point is not ahead of the ego: braking would not help
        speed = 0.0 if t_star < 1.5 else self.stop_speed(max(box.x - box.length / 2.0 - scene.ego_length, 0.0))
        return [Bound(speed, True, f"{obj.category.value} {obj.id} will cut across my path in {t_star:.1f} s: "
                                   f"brake, at most {speed:.1f} m/s", obj.id)]

    def _pedestrian_bounds(self, obj: CriticalObject, scene: SceneDescription, vl: float) -> list[Bound]:
        box = obj.box
        half_path = scene.ego_width / 2.0 + 1.5
        reach = scene.route.junction_distance or 0.0
        if box.x <= 0:
            return []
        # Where the pedestrian will be when the ego gets there: in the path now, or walking into it.
        t_ego = box.x / max(scene.ego.speed, 1.0)
        y_then = box.y + vl * min(t_ego, 6.0)
        on_sidewalk = obj.lane is LaneRelation.SIDEWALK
        # Someone standing on the sidewalk is off the road, however close to the ego's (straight-line) path.
        in_path_now = abs(box.y) <= half_path and not on_sidewalk
        walking = obj.speed > 0.5
        crosses = walking and (
            (box.y > 0 > y_then - half_path and vl < 0) or (box.y < 0 < y_then + half_path and vl > 0)
        )
        on_crossing = obj.lane is LaneRelation.CROSSING and box.x <= reach + 25.0 and abs(box.y) < 6.0
        if in_path_now or crosses or (on_crossing and walking):
            gap = max(box.x - scene.ego_length / 2.0 - self.cfg.pedestrian_gap_m, 0.0)
            speed = self.stop_speed(gap)
            return [Bound(speed, True, f"pedestrian {obj.id} in or entering the path {box.x:.1f} m ahead: "
                                       f"stopping before them allows at most {speed:.1f} m/s", obj.id)]
        if obj.lane is LaneRelation.SIDEWALK and box.x < 20.0 and abs(box.y) < 6.0:
            return [Bound(5.0, False, f"pedestrian {obj.id} close to the road: slow to 5.0 m/s", obj.id)]
        return []

    def _conflict_bounds(self, obj: CriticalObject, scene: SceneDescription, vf: float, vl: float) -> list[Bound]:
        """Cross or oncoming traffic whose occupation of the conflict point overlaps the ego's."""
        cfg, box, route = self.cfg, obj.box, scene.route
        if obj.distance > cfg.cross_traffic_range_m:
            return []
        if route.in_junction:
            jd = 0.0
        elif route.junction_distance is None or route.junction_distance > cfg.cross_traffic_range_m:
            return []
        else:
            jd = route.junction_distance
        state = route.link_state
        if obj.lane is LaneRelation.OPPOSITE:
            if route.manoeuvre not in (Manoeuvre.LEFT, Manoeuvre.U_TURN) or box.x <= 0 or vf >= -0.3:
                return []
            x_c = scene.ego_length / 2.0 + jd + route.lane_width * 1.5  # where a left turn cuts the oncoming lanes
            d_obj = box.x - box.length / 2.0 - x_c
            if d_obj < -box.length:
                return []  # already past the conflict point
            t_obj = max(d_obj, 0.0) / -vf
            clear_obj = t_obj + (box.length + 3.0) / -vf
            must_yield = state in YIELD_STATES
        else:
            if abs(vl) < 0.3 or box.y * vl > 0:
                return []  # not moving towards the ego's path
            reach = max(abs(box.y) - box.width / 2.0 - scene.ego_width / 2.0, 0.0)
            t_obj = reach / abs(vl)
            x_c = box.x + vf * t_obj
            if x_c < 0.0:
                return []
            clear_obj = t_obj + (box.length + scene.ego_width + 1.0) / abs(vl)
            must_yield = state in YIELD_STATES and state != "g"  # permissive green: only oncoming has priority
        d_ego = max(x_c - scene.ego_length / 2.0, 0.0)
        t_ego = time_to_reach(d_ego, scene.ego.speed, self.v_max)
        clear_ego = time_to_reach(d_ego + scene.ego_length + 2.0, scene.ego.speed, self.v_max)
        margin = cfg.yield_margin_s if must_yield else 0.0
        if not (t_obj < clear_ego + margin and clear_obj > t_ego - margin):
            return []
        who = f"{obj.category.value} {obj.id}"
        timing = f"reaches the conflict point in {t_obj:.1f} s, I would be there in {t_ego:.1f}-{clear_ego:.1f} s"
        if route.in_junction or not must_yield:
            # With the right of way, or already committed inside the junction, brake only for an imminent crash.
            if t_obj > 1.5:
                return []
            speed = self.stop_speed(d_ego - cfg.standstill_gap_m)
            return [Bound(speed, True, f"{who} {timing} and is not stopping: brake, at most {speed:.1f} m/s", obj.id)]
        line = jd - cfg.stop_line_margin_m
        # Already at the line: hold rather than creep into the conflict.
        speed = self.stop_speed(line) if line > cfg.standstill_gap_m else 0.0
        return [Bound(speed, True, f"{who} has the right of way and {timing}: yield at the line, "
                                   f"at most {speed:.1f} m/s", obj.id)]

    def _light_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        v = scene.ego.speed
        line = obj.distance - self.cfg.stop_line_margin_m
        speed = self.stop_speed(line)
        if obj.state == "red":
            return [Bound(speed, True, f"red light {obj.id} {obj.distance:.1f} m ahead: stop at the line, "
                                       f"at most {speed:.1f} m/s", obj.id)]
        if obj.state == "yellow":
            comfortable = v * v / (2.0 * self.cfg.comfort_decel) <= line + v * 0.2
            if comfortable:
                return [Bound(speed, True, f"yellow light {obj.id} {obj.distance:.1f} m ahead and a comfortable "
                                           f"stop is possible: stop, at most {speed:.1f} m/s", obj.id)]
            return [Bound(self.v_max, False, f"yellow light {obj.id} only {obj.distance:.1f} m ahead: too close "
                                             "to stop comfortably, continue", obj.id)]
        return []

    def _stop_sign_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        v = scene.ego.speed
        zone = self.stop_zone_m
        if obj.id in self._stopped_at:
            return []
        if v < STANDING and obj.distance <= zone:
            self._stopped_at.add(obj.id)
            return []
        target = min(zone / 2.0, obj.distance)
        speed = self.stop_speed(obj.distance - target)
        if v < STANDING and obj.distance > zone:
            speed = max(speed, 1.0)  # stopped short of the zone: creep up to the line
        return [Bound(speed, True, f"stop sign {obj.distance:.1f} m ahead, not yet stopped: full stop "
                                   f"at the line, at most {speed:.1f} m/s", obj.id)]

    # --- decision --------------------------------------------------------------------------------------------
    def bounds(self, scene: SceneDescription) -> list[Bound]:
        """Every speed bound of the scene, cruise first."""
        ego = scene.ego
        cruise = min(self.v_max, ego.speed_limit)
        out = [Bound(cruise, False, f"cruise at the speed limit {cruise:.1f} m/s")]
        visible_signs = {o.id for o in scene.objects if o.category is ObjectCategory.STOP_SIGN}
        self._stopped_at &= visible_signs | {s for s in self._stopped_at if scene.route.in_junction}
        for obj in scene.objects:
            if obj.category is ObjectCategory.TRAFFIC_LIGHT:
                out += self._light_bounds(obj, scene)
            elif obj.category is ObjectCategory.STOP_SIGN:
                out += self._stop_sign_bounds(obj, scene)
            else:
                out += self._object_bounds(obj, scene)
        return out

    def choose(self, bounds: list[Bound], speed: float, target: float) -> tuple[MetaAction, Bound]:
        """The meta-action for the tightest bound."""
        binding = min(bounds, key=lambda b: (b.speed, not b.hard))
        hard = min((b.speed for b in bounds if b.hard), default=math.inf)
        if hard < 0.5 or speed - hard > 2.0:
            return MetaAction.STOP, binding
        desired = binding.speed
        if desired < target - 0.5 or (speed - desired > 0.7 and target >= speed):
            return MetaAction.DC, binding
        if target + 1.0 <= desired + 0.3:
            return MetaAction.AC, binding
        return MetaAction.IDLE, binding

    def decide(self, scene: SceneDescription) -> Decision:
        """Analyse the scene and decide, with the reasoning written out."""
        ego = scene.ego
        bounds = self.bounds(scene)
        action, binding = self.choose(bounds, ego.speed, ego.target_speed)
        lines = ["Scene analysis:"]
        lines += [object_line(o) for o in scene.objects] or ["- no critical objects"]
        lines.append("Constraints on my speed:")
        lines += [f"- {'must' if b.hard else 'should'}: {b.reason}" for b in bounds]
        lines.append(
            f"Ego speed {ego.speed:.1f} m/s, target {ego.target_speed:.1f} m/s. The binding constraint is: "
            f"{binding.reason}. So I choose {action.value}."
        )
        reasoning = "\n".join(lines)
        ids = [b.object_id for b in bounds if b.object_id and b.speed <= binding.speed + 0.5]
        return Decision(action=action, reasoning=reasoning, objects=list(dict.fromkeys(ids)), backend=self.backend)

