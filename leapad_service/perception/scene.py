"""Scene understanding: pick the critical objects (paper, appendix B) and describe them.

Pure logic over an :class:`~leapad_service.schemas.Observation`'s perception: no libsumo here. Each object's
relation to the ego comes from its own path (:mod:`leapad_service.perception.relations`); the lane label is
kept for the caption and the text.
"""

from __future__ import annotations

import math

from leapad_service.config import PerceptionSettings
from leapad_service.perception.captions import caption
from leapad_service.perception.reasoning import light_reasoning, object_reasoning, stop_sign_reasoning
from leapad_service.perception.relations import RelationFinder, Relative
from leapad_service.perception.text import scene_text
from leapad_service.schemas import (
    Box,
    Conflict,
    CriticalObject,
    EgoState,
    LaneKind,
    LaneRelation,
    Manoeuvre,
    Motion,
    ObjectCategory,
    Observation,
    PathRelation,
    PerceivedObject,
    Perception,
    RouteContext,
    SceneDescription,
)
from leapad_service.sim.geometry import ONCOMING_HEADING, EgoFrame, bearing_deg, relative_angle, velocity_local
from leapad_service.sim.sumo_ids import GREEN_STATES, RED_STATES, YELLOW_STATES, edge_of, is_internal, lane_index

STOPPED_SPEED = 0.3  # [m/s] below this an object counts as standing
_VULNERABLE = {ObjectCategory.PEDESTRIAN}
#: a standing vehicle whose path meets the ego's is critical only this close to the conflict point [m]
STANDING_CONFLICT_M = 10.0


def light_colour(state: str) -> str:
    """red / yellow / green / off for a SUMO signal state character."""
    if state in RED_STATES:
        return "red"
    if state in YELLOW_STATES:
        return "yellow"
    if state in GREEN_STATES:
        return "green"
    return "off"


def lane_relation(
    obj: PerceivedObject, rel_heading: float, left: float, ego: EgoState, route: RouteContext
) -> LaneRelation:
    """Which lane an object is in relative to the ego, from lane ids where they tell and geometry elsewhere."""
    if obj.category is ObjectCategory.PEDESTRIAN and obj.lane_kind is not LaneKind.ROAD:
        return LaneRelation.CROSSING if obj.lane_kind is LaneKind.CROSSING else LaneRelation.SIDEWALK
    if obj.route_distance is not None:
        return LaneRelation.EGO_LANE
    if obj.lane_id and (obj.lane_id == ego.lane_id or obj.lane_id in route.future_lanes):
        return LaneRelation.EGO_LANE
    if abs(rel_heading) > ONCOMING_HEADING:
        return LaneRelation.OPPOSITE
    if abs(rel_heading) > 45.0:
        return LaneRelation.CROSSING
    if obj.lane_id and not is_internal(obj.lane_id):
        edge = edge_of(obj.lane_id)
        same_edge = [ln for ln in [ego.lane_id, *route.future_lanes] if edge_of(ln) == edge]
        if same_edge:
            return LaneRelation.LEFT if lane_index(obj.lane_id) > lane_index(same_edge[0]) else LaneRelation.RIGHT
    half = route.lane_width / 2.0
    if abs(left) <= half:
        return LaneRelation.EGO_LANE
    return LaneRelation.LEFT if left > 0 else LaneRelation.RIGHT


class SceneBuilder:
    """Turns perception into a :class:`SceneDescription` with the paper's critical-object rules."""

    def __init__(self, cfg: PerceptionSettings) -> None:
        self.cfg = cfg

    def describe(self, observation: Observation) -> SceneDescription:
        """The scene description for one decision step."""
        perception = observation.perception or Perception()
        ego = observation.ego
        route = perception.route
        frame = EgoFrame.from_front(ego.x, ego.y, ego.angle, perception.ego_length)
        finder = RelationFinder(perception, ego)
        objects: list[CriticalObject] = []
        for obj in perception.objects:
            crit = self._object(obj, frame, ego, perception, finder)
            if crit is not None:
                objects.append(crit)
        # Lights and stop signs are reported along the route, so their distances are to the stop line.
        for light in perception.lights:
            if light.controls_ego and light.distance <= self.cfg.signal_range_m:
                colour = light_colour(light.state)
                objects.append(
                    CriticalObject(
                        id=light.id, category=ObjectCategory.TRAFFIC_LIGHT, lane=LaneRelation.EGO_LANE,
                        distance=round(light.distance, 2), motion=Motion.STOPPED, state=colour,
                        gap=round(light.distance, 2), reasoning=light_reasoning(colour, light.distance, ego),
                    )
                )
        for sign in perception.stop_signs:
            if sign.distance <= self.cfg.signal_range_m:
                objects.append(
                    CriticalObject(
                        id=sign.id, category=ObjectCategory.STOP_SIGN, lane=LaneRelation.EGO_LANE,
                        distance=round(sign.distance, 2), motion=Motion.STOPPED, gap=round(sign.distance, 2),
                        state="stopped" if sign.stopped else None,
                        reasoning=stop_sign_reasoning(sign.all_way, sign.stopped),
                    )
                )
        objects.sort(key=lambda o: (o.distance, o.id))
        scene = SceneDescription(
            ego=ego, ego_length=perception.ego_length, ego_width=perception.ego_width, route=route,
            objects=objects, notices=self._notices(route, objects), caption=caption(objects),
        )
        scene.text = scene_text(scene)
        return scene

    def _object(
        self, obj: PerceivedObject, frame: EgoFrame, ego: EgoState, perception: Perception, finder: RelationFinder
    ) -> CriticalObject | None:
        rel = relative_angle(obj.angle, ego.angle)
        # A vehicle's SUMO position is its front bumper; a person's is its centre.
        shift = obj.length / 2.0 if obj.category is not ObjectCategory.PEDESTRIAN else 0.0
        hx, hy = math.sin(math.radians(obj.angle)), math.cos(math.radians(obj.angle))
        fwd, left = frame.to_local(obj.x - hx * shift, obj.y - hy * shift)
        distance = math.hypot(fwd, left)
        if distance > self.cfg.range_m or abs(bearing_deg(fwd, left)) > self.cfg.field_of_view_deg / 2.0:
            return None
        lane = lane_relation(obj, rel, left, ego, perception.route)
        vf, vl = velocity_local(obj.speed, rel)
        path, conflict = finder.relate(obj, Relative(fwd, left, rel, vf, vl))
        if not self._is_critical(obj, lane, path, conflict, distance, fwd):
            return None
        gap = closing = ttc = None
        oncoming = False
        if path is PathRelation.LEADER:
            # On the ego's own path: measure along it (it may bend through a junction); a vehicle found there by
            # geometry alone (head-on, off the path's lanes) by its centre's distance less both half lengths.
            apart = max(fwd - obj.length / 2.0 - perception.ego_length / 2.0, 0.0)
            gap = max(obj.route_distance - (obj.length if shift else obj.width / 2.0), 0.0) \
                if obj.route_distance is not None else apart
            # A road user on the ego's path heading against it comes towards the ego: the gap shrinks by both
            # speeds. On the path's lanes the sensors compare its heading with its lane's; found by geometry
            # alone, with the ego's (a leader in a bend keeps |heading| < 135 deg).
            oncoming = obj.against_lane if obj.route_distance is not None else abs(rel) > ONCOMING_HEADING
            if oncoming:
                # Its front, not its rear, faces the ego, and on a two-way (bidirectional) lane its lane position
                # runs the other way: the route distance overstates the gap; the boxes' distance does not.
                gap = min(gap, apart)
            closing = ego.speed + obj.speed if oncoming else ego.speed - obj.speed
            if closing > 0.1:
                ttc = gap / closing
            motion = Motion.STOPPED if obj.speed < STOPPED_SPEED else (
                Motion.APPROACHING if closing > STOPPED_SPEED else Motion.RECEDING)
        else:
            motion = self._motion(obj.speed, rel, fwd, left, vf - ego.speed, vl)
        crit = CriticalObject(
            id=obj.id, category=obj.category, lane=lane, distance=round(distance, 2), motion=motion,
            speed=round(obj.speed, 2),
            box=Box(x=round(fwd, 2), y=round(left, 2), length=obj.length, width=obj.width, heading=round(rel, 1)),
            gap=None if gap is None else round(gap, 2),
            closing_speed=0.0 if closing is None else round(closing, 2),
            ttc=None if ttc is None else round(ttc, 2), path=path, conflict=conflict,
        )
        crit.reasoning = object_reasoning(crit, oncoming)
        return crit

    def _is_critical(
        self, obj: PerceivedObject, lane: LaneRelation, path: PathRelation, conflict: Conflict | None,
        distance: float, fwd: float,
    ) -> bool:
        cfg = self.cfg
        if obj.category in _VULNERABLE:
            return distance <= cfg.pedestrian_m
        if distance <= cfg.vehicle_near_m:
            return True
        if (lane is LaneRelation.EGO_LANE or path is PathRelation.LEADER) and fwd > 0:
            return distance <= cfg.vehicle_ego_lane_m
        # The documented extension: a vehicle whose own path meets the ego's close ahead, unless it stands
        # well before the conflict point.
        if conflict is None or distance > cfg.junction_conflict_m or conflict.ego_distance > cfg.junction_conflict_m:
            return False
        return obj.speed >= STOPPED_SPEED or conflict.other_distance <= STANDING_CONFLICT_M

    @staticmethod
    def _motion(speed: float, rel: float, fwd: float, left: float, dvf: float, dvl: float) -> Motion:
        if speed < STOPPED_SPEED:
            return Motion.STOPPED
        if 30.0 < abs(rel) < 150.0:
            return Motion.CROSSING
        norm = math.hypot(fwd, left) or 1.0
        radial = (dvf * fwd + dvl * left) / norm
        return Motion.APPROACHING if radial < -STOPPED_SPEED else Motion.RECEDING

    @staticmethod
    def _notices(route: RouteContext, objects: list[CriticalObject]) -> list[str]:
        notes = []
        if route.in_junction:
            notes.append("You are inside an intersection.")
        elif route.junction_distance is not None and route.junction_distance <= 30.0:
            notes.append(f"Intersection ahead in {route.junction_distance:.0f} m.")
        if route.manoeuvre in (Manoeuvre.LEFT, Manoeuvre.RIGHT, Manoeuvre.U_TURN) and (
            route.junction_distance is not None and route.junction_distance <= 40.0
        ):
            notes.append(f"Your route turns {route.manoeuvre.value} at the next intersection.")
        if any(o.category is ObjectCategory.STOP_SIGN for o in objects):
            notes.append("Stop sign ahead: a full stop at the line is required.")
        if route.lane_change:
            side = "left" if route.lane_change > 0 else "right"
            notes.append(f"Change {abs(route.lane_change)} lane(s) to the {side} to stay on the route.")
        return notes
