"""Where each object's own path meets the ego's route path (pure logic over the sensor reports).

Vehicles: on the ego's path ahead (leader, inside junctions too), or meeting it at a junction where SUMO's
junction model says their internal lanes conflict (merge or cross, with both parties' distances), or changing
into the ego's lane (blinker or lateral motion). Pedestrians: on a crossing the ego's path goes over, on the
walking area beside it heading onto it, or elsewhere. Constant-velocity prediction only where nothing else is
known (an object off any lane, a pedestrian on the roadway).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    EgoState,
    JunctionFoe,
    LaneKind,
    ObjectCategory,
    PathCrossing,
    PathRelation,
    PerceivedObject,
    Perception,
    RightOfWay,
)
from leapad_service.sim.sumo_ids import RED_STATES, SIGNAL_STATES, YELLOW_STATES, edge_of

MOVING = 0.3  #: [m/s] slower than this an object counts as standing
CORRIDOR_MARGIN_M = 0.5  #: beyond the ego's half width that still counts as its path (pedestrians) [m]
CUT_IN_LATERAL_SPEED = 0.3  #: [m/s] towards the ego's lane that signals a lane change
CUT_IN_RANGE_M = 25.0  #: lane changes this far ahead matter [m]
CUT_IN_MAX_HEADING = 30.0  #: a vehicle changing lanes drives about parallel to the ego [deg]
PREDICTION_HORIZON_S = 3.0  #: constant-velocity prediction horizon [s]
HEAD_ON_HEADING = 170.0  #: a vehicle heading this squarely against the ego (see RelationFinder._head_on) [deg]
HEAD_ON_RANGE_M = 20.0  #: and inside its straight path this close ahead blocks it whatever its lane [m]
_LEFT_BLINKER, _RIGHT_BLINKER = 2, 1
_STOPPING = RED_STATES | YELLOW_STATES  #: signal states on which a vehicle has to stop


@dataclass(frozen=True)
class Relative:
    """An object's pose and velocity in the ego frame (x forward, y left), from the scene builder."""

    forward: float
    left: float
    heading: float  #: relative heading, clockwise positive [deg]
    v_forward: float
    v_left: float


def time_at(distance: float, speed: float) -> float | None:
    """Seconds to cover ``distance`` at ``speed``; None when standing or already there."""
    if speed < MOVING:
        return None
    return round(max(distance, 0.0) / speed, 2)


def junction_right_of_way(foe: JunctionFoe) -> RightOfWay:
    """Who goes first where a vehicle's path meets the ego's at a junction.

    Signals decide where both links are signalised; a vehicle already inside the junction goes first; at a
    zipper merge the two streams take turns, the one nearer the merge first; elsewhere SUMO's junction logic
    (who must respond to whom) decides.
    """
    ego, other = foe.ego_link, foe.foe_link
    if not other:
        return RightOfWay.OTHER  # already inside the junction: everyone lets it clear
    if ego == "Z" or other == "Z":
        # a zipper merge, whatever the foe flags say: first come, first served
        return RightOfWay.EQUAL
    if ego in SIGNAL_STATES and other in SIGNAL_STATES:
        if other in _STOPPING and ego not in _STOPPING:
            return RightOfWay.EGO
        if ego in _STOPPING and other not in _STOPPING:
            return RightOfWay.OTHER
        if ego == "G" and other == "g":
            return RightOfWay.EGO
        if ego == "g" and other == "G":
            return RightOfWay.OTHER
    if foe.ego_yields and not foe.foe_yields:
        return RightOfWay.OTHER
    if foe.foe_yields and not foe.ego_yields:
        return RightOfWay.EGO
    return RightOfWay.EQUAL


def crossing_right_of_way(ego_link: str) -> RightOfWay:
    """Who goes first at a crossing for a pedestrian about to step onto it, from the ego's link state:
    a minor or permissive-green link means the pedestrians have priority (zebra, their green)."""
    return RightOfWay.EGO if ego_link in ("G", "M") else RightOfWay.OTHER


class RelationFinder:
    """Classifies the objects of one perception against the ego's path."""

    def __init__(self, perception: Perception, ego: EgoState) -> None:
        self.p = perception
        self.ego = ego
        self.foes = {f.foe_id: f for f in perception.junction_foes}
        self.crossings = {c.lane_id: c for c in perception.crossings}
        self.crossing_edges = {edge_of(c.lane_id): c for c in perception.crossings}
        self.half_width = perception.ego_width / 2.0

    def relate(self, obj: PerceivedObject, rel: Relative) -> tuple[PathRelation, Conflict | None]:
        """The object's path relation and, unless it is a leader, where and when the paths meet."""
        if obj.category is ObjectCategory.PEDESTRIAN:
            return self._pedestrian(obj, rel)
        if obj.route_distance is not None:
            return (PathRelation.LEADER if obj.route_distance > 0 else PathRelation.NONE), None
        foe = self.foes.get(obj.id)
        if foe is not None:
            return self._junction(obj, foe)
        cut_in = self._cut_in(obj, rel)
        if cut_in is not None:
            return PathRelation.MERGING, cut_in
        if self._head_on(obj, rel):
            return PathRelation.LEADER, None
        if not obj.lane_id:
            return self._predicted(obj, rel)
        return PathRelation.NONE, None

    # --- vehicles ----------------------------------------------------------------------------------------------
    def _junction(self, obj: PerceivedObject, foe: JunctionFoe) -> tuple[PathRelation, Conflict]:
        conflict = Conflict(
            kind=ConflictKind.MERGE if foe.merge else ConflictKind.CROSS,
            ego_distance=foe.ego_distance, ego_exit=foe.ego_exit,
            other_distance=foe.foe_distance, other_exit=foe.foe_exit,
            ego_time=time_at(foe.ego_distance, self.ego.speed), other_time=time_at(foe.foe_distance, obj.speed),
            # one that follows the ego in SUMO waits behind it: the ego goes first, whatever the links say
            right_of_way=RightOfWay.EGO if obj.follows_ego else junction_right_of_way(foe),
            ego_link=foe.ego_link, other_link=foe.foe_link,
        )
        return (PathRelation.MERGING if foe.merge else PathRelation.CROSSING), conflict

    def _cut_in(self, obj: PerceivedObject, rel: Relative) -> Conflict | None:
        """A vehicle beside the ego, ahead, about to change into its lane (blinker or lateral motion)."""
        if rel.forward <= 0 or rel.forward > CUT_IN_RANGE_M or abs(rel.left) > 1.5 * self.p.route.lane_width:
            return None
        if abs(rel.left) < self.half_width or abs(rel.heading) > CUT_IN_MAX_HEADING:
            return None  # in the ego's lane already (the leader rule sees it), or not driving alongside
        towards = -rel.v_left if rel.left > 0 else rel.v_left
        blinker = _RIGHT_BLINKER if rel.left > 0 else _LEFT_BLINKER
        if not (obj.signals & blinker or towards > CUT_IN_LATERAL_SPEED):
            return None
        rear = rel.forward - obj.length / 2.0 - self.p.ego_length / 2.0  # ego front to its rear
        lateral = max(abs(rel.left) - self.half_width - obj.width / 2.0, 0.0)
        return Conflict(
            kind=ConflictKind.CUT_IN, ego_distance=round(rear, 2), ego_exit=round(rear + obj.length, 2),
            other_distance=round(lateral, 2), other_exit=round(lateral + self.p.ego_width + obj.width, 2),
            ego_time=time_at(rear, self.ego.speed), other_time=time_at(lateral, max(towards, 0.0)),
            right_of_way=RightOfWay.EGO,
        )

    def _head_on(self, obj: PerceivedObject, rel: Relative) -> bool:
        """A vehicle facing the ego whose footprint lies in the ego's straight path close ahead, whatever lane
        SUMO puts it on (overlapping opposite lanes, a vehicle standing after a turn). The tight heading and range
        keep oncoming traffic in its own lane out: in a bend that comes into the straight corridor only farther
        ahead, and at an angle."""
        if abs(rel.heading) < HEAD_ON_HEADING or rel.forward <= 0.0:
            return False
        ahead = rel.forward - obj.length / 2.0 - self.p.ego_length / 2.0
        return 0.0 < ahead <= HEAD_ON_RANGE_M and abs(rel.left) <= self.half_width + obj.width / 2.0

    def _predicted(self, obj: PerceivedObject, rel: Relative) -> tuple[PathRelation, Conflict | None]:
        """Constant velocity: does its footprint reach the ego's straight path ahead within the horizon?"""
        half = self.half_width + obj.width / 2.0 + CORRIDOR_MARGIN_M
        towards = -rel.v_left if rel.left > 0 else rel.v_left
        if abs(rel.left) <= half:
            entry = 0.0
        elif towards > MOVING:
            entry = (abs(rel.left) - half) / towards
        else:
            return PathRelation.NONE, None
        if entry > PREDICTION_HORIZON_S:
            return PathRelation.NONE, None
        # where along the ego's (straight) path ahead its rear would be when it gets there
        ego_d = rel.forward + rel.v_forward * entry - obj.length / 2.0 - self.p.ego_length / 2.0
        if ego_d <= 0.0:
            return PathRelation.NONE, None  # it would meet the path beside or behind the ego: braking cannot help
        return PathRelation.CROSSING, Conflict(
            kind=ConflictKind.PREDICTED, ego_distance=round(ego_d, 2),
            ego_exit=round(ego_d + obj.length + self.p.ego_length, 2),
            other_distance=round(max(abs(rel.left) - half, 0.0), 2), other_exit=round(abs(rel.left) + half, 2),
            ego_time=time_at(ego_d, self.ego.speed), other_time=round(entry, 2), right_of_way=RightOfWay.NONE,
        )

    # --- pedestrians -------------------------------------------------------------------------------------------
    def _pedestrian(self, obj: PerceivedObject, rel: Relative) -> tuple[PathRelation, Conflict | None]:
        crossing = self.crossings.get(obj.lane_id)
        if crossing is not None:
            return PathRelation.ON_CROSSING, self._on_crossing(obj, crossing)
        crossing = self.crossing_edges.get(obj.next_edge) if obj.next_edge else None
        if crossing is not None and obj.lane_kind is LaneKind.WALKINGAREA:
            return PathRelation.TO_CROSSING, self._to_crossing(obj, crossing)
        if obj.lane_kind is LaneKind.ROAD:
            if obj.route_distance is not None and obj.route_distance > 0 and abs(rel.left) <= self.half_width + 1.0:
                return PathRelation.LEADER, None  # walking on the ego's own lane, in its path
            return self._predicted(obj, rel)
        return PathRelation.NONE, None

    def _ego_side(self, crossing: PathCrossing) -> tuple[float, float]:
        near = crossing.distance - crossing.width / 2.0 - CORRIDOR_MARGIN_M
        return round(near, 2), round(crossing.distance + crossing.width / 2.0 + self.p.ego_length, 2)

    def _corridor(self, obj: PerceivedObject) -> float:
        return self.half_width + CORRIDOR_MARGIN_M + obj.width / 2.0

    def _on_crossing(self, obj: PerceivedObject, crossing: PathCrossing) -> Conflict:
        (x0, y0), (x1, y1) = crossing.start, crossing.end
        length = math.hypot(x1 - x0, y1 - y0) or 1.0
        ux, uy = (x1 - x0) / length, (y1 - y0) / length
        offset = (obj.x - x0) * ux + (obj.y - y0) * uy - crossing.position
        along = obj.speed * math.cos(math.radians(obj.angle - crossing.angle))  # + towards the crossing's end
        towards = -along if offset > 0 else along
        half = self._corridor(obj)
        distance = abs(offset) - half  # < 0: inside the ego's path, by that much
        t_other: float | None
        if distance <= 0.0:
            exit_ = half - offset if along > MOVING else half + offset if along < -MOVING else half - abs(offset)
            t_other = 0.0
        else:
            exit_ = abs(offset) + half
            t_other = time_at(distance, towards) if towards > 0 else None
        near, far = self._ego_side(crossing)
        return Conflict(
            kind=ConflictKind.CROSSING, ego_distance=near, ego_exit=far, other_distance=round(distance, 2),
            other_exit=round(exit_, 2), ego_time=time_at(near, self.ego.speed), other_time=t_other,
            right_of_way=RightOfWay.OTHER, ego_link=crossing.ego_link,
        )

    def _to_crossing(self, obj: PerceivedObject, crossing: PathCrossing) -> Conflict:
        d_start = math.hypot(obj.x - crossing.start[0], obj.y - crossing.start[1])
        d_end = math.hypot(obj.x - crossing.end[0], obj.y - crossing.end[1])
        entry_s, to_entry = (0.0, d_start) if d_start <= d_end else (crossing.length, d_end)
        half = self._corridor(obj)
        along = abs(entry_s - crossing.position)
        distance = to_entry + max(along - half, 0.0)
        near, far = self._ego_side(crossing)
        return Conflict(
            kind=ConflictKind.CROSSING, ego_distance=near, ego_exit=far, other_distance=round(distance, 2),
            other_exit=round(to_entry + along + half, 2), ego_time=time_at(near, self.ego.speed),
            other_time=time_at(distance, obj.speed), right_of_way=crossing_right_of_way(crossing.ego_link),
            ego_link=crossing.ego_link,
        )
