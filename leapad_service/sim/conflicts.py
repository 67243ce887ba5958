"""Junction conflicts from the network topology, where SUMO's ``getJunctionFoes`` reports none.

``getJunctionFoes`` misses conflicts at internal junctions (a left turn's second half against oncoming
traffic). Here the ego's internal lanes ahead are matched against each nearby vehicle's own next internal
lanes with SUMO's foe relation (``lane.getInternalFoes``); links that join the same lane, and links whose
centre lines cross, are matched whatever that relation says; the conflict point is where the two centre lines
cross, or the end of both lanes where they merge onto the same lane.
"""

from __future__ import annotations

from leapad_service.schemas import JunctionFoe, LaneKind, PerceivedObject
from leapad_service.sim.lanes import LaneCache
from leapad_service.sim.sumo_api import libsumo
from leapad_service.sim.sumo_ids import YIELDING_STATES, is_internal

#: half the length of a conflict area along each path: about half a lane width plus a margin [m]
AREA_HALF_M = 2.0
#: the area behind a merge point along the shared lane [m]
MERGE_AREA_M = 5.0


def _object_parts(obj: PerceivedObject, lane_pos: float, lanes: LaneCache) -> tuple[list[tuple[str, float]], str]:
    """The object's internal lanes through its next junction with where each starts (from its front), and
    the state of its link there ('' once it is inside the junction)."""
    if is_internal(obj.lane_id):
        parts, at = [], -lane_pos
        for part in lanes.chain(obj.lane_id):
            parts.append((part, at))
            at += lanes.length(part)
        return parts, ""
    links = libsumo.vehicle.getNextLinks(obj.id)
    if not links:
        return [], ""
    at = lanes.length(obj.lane_id) - lane_pos
    parts = []
    for part in lanes.chain(links[0][4]):
        parts.append((part, at))
        at += lanes.length(part)
    return parts, links[0][5]


def topology_foes(
    candidates: list[tuple[PerceivedObject, float]], ego_parts: list[tuple[str, float, str]], lanes: LaneCache,
    reach: float,
) -> list[JunctionFoe]:
    """The first conflict of each candidate (a vehicle and its lane position) with the ego's internal lanes
    ahead (``ego_parts``: lane, start offset from the ego's front, the ego's link state there)."""
    out = []
    for obj, lane_pos in candidates:
        parts, foe_link = _object_parts(obj, lane_pos, lanes)
        best = None
        for e_lane, e_start, e_link in ego_parts:
            foes = lanes.internal_foes(e_lane)
            for f_lane, f_start in parts:
                if f_lane == e_lane or lanes.kind(f_lane) is not LaneKind.ROAD:
                    continue
                merge = lanes.exit_lane(e_lane) == lanes.exit_lane(f_lane)
                # Two links onto the same lane always meet where they join it, even where SUMO's foe matrix
                # leaves them apart (two U-turns from neighbouring lanes onto one lane): their last parts merge.
                joins = merge and lanes.next_lane(e_lane) == lanes.next_lane(f_lane)
                hit = lanes.crossing_point(e_lane, f_lane)
                # A link whose centre line crosses the ego's is a conflict even where SUMO's foe matrix leaves
                # them apart: the matrix is derived from the connections' directions, and joined clusters of
                # imported networks hold bicycle links drawn across car links that it does not pair.
                if f_lane not in foes and not joins and hit is None:
                    continue
                if hit is None:
                    if not merge:
                        continue
                    hit = (lanes.length(e_lane), lanes.length(f_lane))
                ego_d = e_start + hit[0] - AREA_HALF_M
                if ego_d > reach or (best is not None and ego_d >= best.ego_distance):
                    continue
                tail = MERGE_AREA_M if merge else 2.0 * AREA_HALF_M
                best = JunctionFoe.model_construct(
                    foe_id=obj.id, ego_lane=e_lane, foe_lane=f_lane, ego_distance=round(ego_d, 2),
                    ego_exit=round(ego_d + tail, 2), foe_distance=round(f_start + hit[1] - AREA_HALF_M, 2),
                    foe_exit=round(f_start + hit[1] - AREA_HALF_M + tail, 2),
                    ego_yields=e_link in YIELDING_STATES, foe_yields=foe_link in YIELDING_STATES, merge=merge,
                    ego_link=e_link, foe_link=foe_link,
                )
        if best is not None and best.foe_exit >= 0.0:
            out.append(best)
    return out
