"""The ego's sensors: what it perceives at a decision step, read from libsumo.

Road users come from the two context subscriptions the world sets up; the ego's path ahead (its lanes and
internal lanes through the next junctions) from ``getNextLinks``; where other vehicles' paths meet it from
SUMO's own junction model (``getJunctionFoes``: conflict distances of both parties and who must respond);
the pedestrian crossings the path goes over from the internal lanes' foes. Everything here runs at decision
steps only; static network facts (lane shapes, foes, crossing points) are cached per episode.
"""

from __future__ import annotations

import math

from leapad_service.config import Settings
from leapad_service.schemas import (
    JunctionFoe,
    LaneKind,
    Manoeuvre,
    ObjectCategory,
    PathCrossing,
    PerceivedLight,
    PerceivedObject,
    PerceivedStopSign,
    Perception,
    RouteContext,
)
from leapad_service.sim.conflicts import topology_foes
from leapad_service.sim.geometry import ONCOMING_HEADING, relative_angle
from leapad_service.sim.lanes import LaneCache
from leapad_service.sim.path_overlap import ONCOMING_RANGE_M, STANDING_SPEED, PathLine, in_path
from leapad_service.sim.sumo_api import libsumo
from leapad_service.sim.sumo_ids import STOP_STATES, edge_of, is_internal

#: the variables of the two context subscriptions (vehicles and persons around the ego)
OBJECT_VARS = (
    libsumo.VAR_POSITION,
    libsumo.VAR_SPEED,
    libsumo.VAR_ANGLE,
    libsumo.VAR_LANE_ID,
    libsumo.VAR_LANEPOSITION,
    libsumo.VAR_VEHICLECLASS,
    libsumo.VAR_LENGTH,
    libsumo.VAR_WIDTH,
)
#: SUMO vehicle classes -> the scene's categories (anything else with wheels counts as a car)
_CATEGORY = {
    "bus": ObjectCategory.BUS, "coach": ObjectCategory.BUS, "tram": ObjectCategory.BUS,
    "truck": ObjectCategory.TRUCK, "trailer": ObjectCategory.TRUCK, "delivery": ObjectCategory.TRUCK,
    "motorcycle": ObjectCategory.MOTORCYCLE, "moped": ObjectCategory.MOTORCYCLE,
    "bicycle": ObjectCategory.BICYCLE, "scooter": ObjectCategory.BICYCLE,
    "pedestrian": ObjectCategory.PEDESTRIAN,
}
_MANOEUVRE = {"s": Manoeuvre.STRAIGHT, "l": Manoeuvre.LEFT, "L": Manoeuvre.LEFT, "r": Manoeuvre.RIGHT,
              "R": Manoeuvre.RIGHT, "t": Manoeuvre.U_TURN}
#: below this speed the ego counts as waiting (standing or creeping) [m/s]
WAITING_SPEED = 3.0
#: vehicles beside the ego this far ahead have their blinkers read [m]
_BLINKER_RANGE_M = 30.0


class Sensors:
    """Reads the perception of one ego; call :meth:`reset` whenever SUMO loads a case."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.ego = settings.ego_id
        self.lanes = LaneCache()
        self._person_sizes: dict[str, tuple[float, float]] = {}
        self._junction_link: tuple[Manoeuvre, str] = (Manoeuvre.STRAIGHT, "")
        self._served: set[str] = set()
        self._drove_at: float | None = None
        self._ego_min_gap: float | None = None
        self._ego_class: str | None = None

    def reset(self, ego_id: str) -> None:
        """Forget the previous episode (another case may bring another network and another ego id)."""
        self.ego = ego_id
        self.lanes = LaneCache()
        self._person_sizes.clear()
        self._junction_link = (Manoeuvre.STRAIGHT, "")
        self._served.clear()
        self._drove_at = None
        self._ego_min_gap = None
        self._ego_class = None

    def waiting(self, time: float, speed: float) -> float:
        """How long the ego has been below :data:`WAITING_SPEED` since it last drove faster [s]."""
        if speed > WAITING_SPEED or self._drove_at is None:
            self._drove_at = time
        return 0.0 if speed > WAITING_SPEED else round(time - self._drove_at, 2)

    def _person_size(self, person: str) -> tuple[float, float]:
        size = self._person_sizes.get(person)
        if size is None:
            size = (libsumo.person.getLength(person), libsumo.person.getWidth(person))
            self._person_sizes[person] = size
        return size

    # --- the ego's path ----------------------------------------------------------------------------------------
    def _route_ahead(
        self, lane_id: str, pos: float, reach: float,
    ) -> tuple[RouteContext, dict[str, float], dict[str, str], list[PerceivedStopSign]]:
        """The route context, where each lane of the path ahead starts (metres from the ego's front), the
        ego's link state by internal lane, and the stop signs on the path."""
        v, lanes = libsumo.vehicle, self.lanes
        internal = is_internal(lane_id)
        offsets = {lane_id: -pos}
        links_by_lane: dict[str, str] = {}
        line = lanes.length(lane_id) - pos  # to the end of the current lane
        left, right = (0, 0) if internal else lanes.neighbours(lane_id, self._vclass())
        route = RouteContext(in_junction=internal, lane_change=0 if internal else self._lane_offset(lane_id),
                             lane_width=lanes.width(lane_id), lanes_left=left, lanes_right=right)
        best = v.getBestLanes(self.ego)
        if internal:
            # Inside a junction: the rest of this internal chain, then the next normal lane, then the links.
            links_by_lane[lane_id] = self._junction_link[1]
            nxt = lanes.next_lane(lane_id)
            while is_internal(nxt):
                offsets[nxt] = line
                links_by_lane[nxt] = self._junction_link[1]
                line += lanes.length(nxt)
                nxt = lanes.next_lane(nxt)
            route.junction_exit = round(line, 2)
            if nxt:
                offsets[nxt] = line
                line += lanes.length(nxt)
            if best:
                route.future_lanes = [best[0][0], *best[0][5][1:]]
        else:
            for entry in best:
                if entry[0] == lane_id:
                    route.future_lanes = list(entry[5][1:])
                    break
        stop_signs = []
        links = v.getNextLinks(self.ego)
        for i, (approached, _, _, _, via, state, direction, via_length) in enumerate(links):
            if i == 0:
                route.manoeuvre = _MANOEUVRE.get(direction, Manoeuvre.STRAIGHT)
                route.link_state = state
                route.junction_distance = round(line, 2)
                if via:
                    route.turn_speed = round(min(lanes.max_speed(part) for part in lanes.chain(via)), 2)
            if line > reach:
                break
            if state in STOP_STATES:
                stop_signs.append(PerceivedStopSign(id=f"stop@{approached}", distance=line, all_way=state == "w"))
            at = line
            for part in lanes.chain(via):
                offsets.setdefault(part, at)
                links_by_lane.setdefault(part, state)
                at += lanes.length(part)
            offsets.setdefault(approached, line + via_length)
            line += via_length + lanes.length(approached)
        if not links:
            route.manoeuvre = Manoeuvre.ARRIVE
        if internal:
            # Inside a junction the links ahead belong to the next one: keep this junction's manoeuvre.
            route.manoeuvre, route.link_state = self._junction_link
        else:
            self._junction_link = (route.manoeuvre, route.link_state)
        return route, offsets, links_by_lane, stop_signs

    def _lane_offset(self, lane_id: str) -> int:
        for best in libsumo.vehicle.getBestLanes(self.ego):
            if best[0] == lane_id:
                return int(best[3])
        return 0

    def _crossings(self, offsets: dict[str, float], links_by_lane: dict[str, str], reach: float) -> list[PathCrossing]:
        """The pedestrian crossings the ego's internal lanes ahead go over, nearest first."""
        out: dict[str, PathCrossing] = {}
        for lane_id, state in links_by_lane.items():
            start = offsets.get(lane_id)
            if start is None or start > reach:
                continue
            for foe in self.lanes.crossing_foes(lane_id):
                hit = self.lanes.crossing_point(lane_id, foe)
                if hit is None:
                    continue
                s_ego, s_crossing = hit
                distance = start + s_ego
                if distance < -self.lanes.width(foe) or (foe in out and out[foe].distance <= distance):
                    continue
                shape = self.lanes.shape(foe)
                out[foe] = PathCrossing.model_construct(
                    lane_id=foe, distance=round(distance, 2), position=round(s_crossing, 2),
                    length=self.lanes.length(foe), width=self.lanes.width(foe), angle=self.lanes.angle(foe),
                    start=shape[0], end=shape[-1], ego_link=state,
                )
        return sorted(out.values(), key=lambda c: c.distance)

    def _junction_foes(self, near: set[str], links_by_lane: dict[str, str], reach: float) -> list[JunctionFoe]:
        """The first conflict of every nearby vehicle whose path meets the ego's at a junction ahead."""
        v, lanes = libsumo.vehicle, self.lanes
        # getJunctionFoes' tuples: foe id, the ego's and the foe's distance to the conflict and to its exit,
        # their lanes, and whether each must respond
        first: dict[str, tuple[str, float, float, float, float, str, str, bool, bool]] = {}
        for foe in v.getJunctionFoes(self.ego, reach):
            foe_id, ego_d, _, ego_exit = foe[0], foe[1], foe[2], foe[3]
            if foe_id not in near or ego_exit < 0.0 or foe[4] < 0.0:
                continue
            if foe_id not in first or ego_d < first[foe_id][1]:
                first[foe_id] = foe
        out = []
        for foe_id, (_, ego_d, foe_d, ego_exit, foe_exit, ego_lane, foe_lane, ego_resp, foe_resp) in first.items():
            out.append(JunctionFoe.model_construct(
                foe_id=foe_id, ego_lane=ego_lane, foe_lane=foe_lane, ego_distance=round(ego_d, 2),
                ego_exit=round(ego_exit, 2), foe_distance=round(foe_d, 2), foe_exit=round(foe_exit, 2),
                ego_yields=bool(ego_resp), foe_yields=bool(foe_resp),
                merge=lanes.exit_lane(ego_lane) == lanes.exit_lane(foe_lane),
                ego_link=links_by_lane.get(ego_lane, ""), foe_link=self._link_state(foe_id, foe_lane),
            ))
        return sorted(out, key=lambda f: f.ego_distance)

    def _topology_foes(
        self, objects: list[PerceivedObject], positions: dict[str, float], offsets: dict[str, float],
        links_by_lane: dict[str, str], known: set[str],
    ) -> list[JunctionFoe]:
        """Conflicts ``getJunctionFoes`` did not report, for nearby vehicles off the ego's path."""
        reach = self.settings.perception.junction_conflict_m
        ego_parts = [
            (lane, offsets[lane], state) for lane, state in links_by_lane.items()
            if lane in offsets and offsets[lane] <= reach and offsets[lane] + self.lanes.length(lane) >= 0.0
        ]
        if not ego_parts:
            return []
        ex, ey = libsumo.vehicle.getPosition(self.ego)
        candidates = [
            (o, positions[o.id]) for o in objects
            if o.id in positions and o.id not in known and o.route_distance is None
            and (o.x - ex) ** 2 + (o.y - ey) ** 2 <= reach * reach
        ]
        return topology_foes(candidates, ego_parts, self.lanes, reach)

    def _link_state(self, vehicle: str, internal_lane: str) -> str:
        """The state of ``vehicle``'s link through ``internal_lane``; '' once it is inside the junction."""
        if is_internal(libsumo.vehicle.getLaneID(vehicle)):
            return ""
        for link in libsumo.vehicle.getNextLinks(vehicle):
            if internal_lane in self.lanes.chain(link[4]):
                state: str = link[5]
                return state
        return ""

    # --- one decision step -------------------------------------------------------------------------------------
    def perceive(self, lane_id: str, pos: float, speed: float) -> Perception:
        """The sensor reports at a decision step: road users around, lights and stop signs ahead, the route,
        the junction conflicts and crossings of the path ahead."""
        v, lanes = libsumo.vehicle, self.lanes
        reach = self.settings.perception.signal_range_m
        route, offsets, links_by_lane, stop_signs = self._route_ahead(lane_id, pos, reach)
        crossings = self._crossings(offsets, links_by_lane, reach)
        crossing_junctions = {lanes.junction_of(c.lane_id) for c in crossings}
        ego_edge = edge_of(lane_id)
        objects, positions = [], {}
        for oid, var in (v.getContextSubscriptionResults(self.ego) or {}).items():
            # libsumo merges person results into the vehicle's and files a person's type variables
            # (class, length, width) under its vType id: records without a position are those.
            if oid == self.ego or libsumo.VAR_POSITION not in var:
                continue
            x, y = var[libsumo.VAR_POSITION]
            obj_lane = var.get(libsumo.VAR_LANE_ID, "")
            lane_pos = var[libsumo.VAR_LANEPOSITION]
            signals, next_edge = 0, ""
            if var.get(libsumo.VAR_VEHICLECLASS, "pedestrian") != "pedestrian":  # TraCI: persons have one
                category = _CATEGORY.get(var[libsumo.VAR_VEHICLECLASS], ObjectCategory.CAR)
                length, width, kind = var[libsumo.VAR_LENGTH], var[libsumo.VAR_WIDTH], LaneKind.ROAD
                positions[oid] = lane_pos
                beside = obj_lane != lane_id and edge_of(obj_lane) == ego_edge
                if beside and 0.0 < lane_pos - pos < _BLINKER_RANGE_M:
                    signals = v.getSignals(oid)
            else:
                if not obj_lane:
                    # a person in a stop stage reports no lane, only its edge (a crossing's single lane is _0)
                    road = libsumo.person.getRoadID(oid)
                    obj_lane = f"{road}_0" if is_internal(road) else ""
                category, kind = ObjectCategory.PEDESTRIAN, lanes.kind(obj_lane)
                length, width = self._person_size(oid)
                if kind is LaneKind.WALKINGAREA and lanes.junction_of(obj_lane) in crossing_junctions:
                    next_edge = libsumo.person.getNextEdge(oid)
            start = offsets.get(obj_lane)
            angle = var[libsumo.VAR_ANGLE]
            # On the path's lanes the path runs the lane's way: a vehicle there comes towards the ego only if it
            # heads against its lane (after a U-turn the path runs back beside the ego's current lane, and the
            # traffic on it heads towards the ego while driving away along the path).
            against = (start is not None and category is not ObjectCategory.PEDESTRIAN
                       and abs(relative_angle(angle, lanes.angle_at(obj_lane, lane_pos))) > ONCOMING_HEADING)
            objects.append(PerceivedObject.model_construct(
                id=oid, category=category, x=x, y=y, angle=angle,
                speed=max(var[libsumo.VAR_SPEED], 0.0), lane_id=obj_lane, lane_kind=kind,
                length=max(length, 0.1), width=max(width, 0.1),
                route_distance=None if start is None else start + lane_pos, against_lane=against,
                signals=signals, next_edge=next_edge,
            ))
        self._partial_leader(objects, reach)
        self._in_path(objects, offsets, reach)
        foes = self._junction_foes(set(positions), links_by_lane, reach)
        foes += self._topology_foes(objects, positions, offsets, links_by_lane, {f.foe_id for f in foes})
        self._mark_followers(objects, {f.foe_id for f in foes}, reach)
        lights = [
            PerceivedLight(id=tls_id, state=state, distance=dist)
            for tls_id, _, dist, state in v.getNextTLS(self.ego) if dist <= reach
        ]
        self._mark_served(stop_signs, speed)
        return Perception(
            objects=objects, lights=lights, stop_signs=stop_signs, route=route,
            ego_length=v.getLength(self.ego), ego_width=v.getWidth(self.ego),
            junction_foes=sorted(foes, key=lambda f: f.ego_distance), crossings=crossings,
        )

    def _partial_leader(self, objects: list[PerceivedObject], reach: float) -> None:
        """SUMO's own leader: it also finds a vehicle whose front has turned off the ego's path (onto a diverging
        internal lane) while its rear still blocks it; measure that one along the path too."""
        found = libsumo.vehicle.getLeader(self.ego, reach)
        if not found or not found[0]:
            return
        leader, gap = found
        for obj in objects:
            if obj.id == leader and obj.route_distance is None:
                # getLeader's distance starts at the ego's front plus its minGap and ends at the leader's rear
                obj.route_distance = gap + self._min_gap() + obj.length
                # SUMO's leader may be on the superposed reverse edge of a two-way (bidi) road, coming towards
                # the ego along its own lane's direction: only its heading against the ego's tells
                ego_angle = libsumo.vehicle.getAngle(self.ego)
                obj.against_lane = abs(relative_angle(obj.angle, ego_angle)) > ONCOMING_HEADING
                return

    def _mark_followers(self, objects: list[PerceivedObject], foe_ids: set[str], reach: float) -> None:
        """The junction foes whose leader, in SUMO's own car following, is the ego: the ego stands or drives in
        their way, so they wait behind it whatever the junction's priorities say."""
        for obj in objects:
            if obj.id in foe_ids:
                found = libsumo.vehicle.getLeader(obj.id, reach)
                obj.follows_ego = bool(found) and found[0] == self.ego

    def _in_path(self, objects: list[PerceivedObject], offsets: dict[str, float], reach: float) -> None:
        """A vehicle off the path's lanes whose footprint overlaps the path, standing (it stopped after its link
        crossed the ego's, on a lane drawn over the ego's) or coming towards the ego close ahead (a long one
        finishing its turn): measure it along the path, as a leader (:func:`.path_overlap.in_path`)."""
        # A moving one counts only within ONCOMING_RANGE_M along the path, which is never shorter than the straight
        # line from the ego's front: the others need no path geometry at all.
        ex, ey = libsumo.vehicle.getPosition(self.ego)
        off_lanes = [o for o in objects if o.route_distance is None and o.category is not ObjectCategory.PEDESTRIAN
                     and (o.speed < STANDING_SPEED
                          or math.hypot(o.x - ex, o.y - ey) <= ONCOMING_RANGE_M + o.length + o.width + 2.0)]
        if not off_lanes:
            return
        path = PathLine([(self.lanes.shape(lane), start) for lane, start in sorted(offsets.items(),
                                                                                   key=lambda item: item[1])], reach)
        half_width = libsumo.vehicle.getWidth(self.ego) / 2.0
        for obj in off_lanes:
            found = in_path(path, (obj.x, obj.y), obj.angle, obj.length, obj.width, obj.speed, half_width)
            if found is not None:
                obj.route_distance, obj.against_lane = found[0] + obj.length, found[1]

    def _vclass(self) -> str:
        if self._ego_class is None:
            self._ego_class = libsumo.vehicle.getVehicleClass(self.ego)
        return self._ego_class

    def _min_gap(self) -> float:
        if self._ego_min_gap is None:
            self._ego_min_gap = libsumo.vehicle.getMinGap(self.ego)
        return self._ego_min_gap

    def _mark_served(self, signs: list[PerceivedStopSign], speed: float) -> None:
        """Remember the stop signs the ego has fully stopped at (decisions hold a stop until the next one, so
        a stop is always seen at a decision step)."""
        zone = self.settings.scoring.stop_sign_zone_m
        ahead = {s.id for s in signs}
        self._served &= ahead
        for sign in signs:
            if speed < self.settings.scoring.blocked_speed and sign.distance <= zone:
                self._served.add(sign.id)
            sign.stopped = sign.id in self._served
