"""Static facts of the loaded network's lanes, read from libsumo once per episode and cached.

Lane ids follow netconvert's conventions (parsed in ``sim.sumo_ids``): internal lanes start with ``:``,
crossings are ``:J_cN_0`` and walking areas ``:J_wN_0`` of junction ``J``.
"""

from __future__ import annotations

import bisect
import itertools
import math

from leapad_service.schemas import LaneKind
from leapad_service.sim import sumo_ids
from leapad_service.sim.geometry import heading_of, polyline_intersection
from leapad_service.sim.sumo_api import libsumo
from leapad_service.sim.sumo_ids import edge_of, is_crossing, is_internal, is_walkingarea, lane_index


class LaneCache:
    """Length, width, shape, kind and junction topology of lanes, looked up lazily."""

    def __init__(self) -> None:
        self._length: dict[str, float] = {}
        self._width: dict[str, float] = {}
        self._speed: dict[str, float] = {}
        self._shape: dict[str, tuple[tuple[float, float], ...]] = {}
        self._segment_ends: dict[str, tuple[float, ...]] = {}
        self._kind: dict[str, LaneKind] = {}
        self._next: dict[str, str] = {}
        self._chain: dict[str, tuple[str, ...]] = {}
        self._foes: dict[str, frozenset[str]] = {}
        self._crossing_foes: dict[str, tuple[str, ...]] = {}
        self._hits: dict[tuple[str, str], tuple[float, float] | None] = {}
        self._neighbours: dict[str, tuple[int, int]] = {}

    def length(self, lane_id: str) -> float:
        """Lane length [m]."""
        value = self._length.get(lane_id)
        if value is None:
            value = self._length[lane_id] = libsumo.lane.getLength(lane_id)
        return value

    def max_speed(self, lane_id: str) -> float:
        """The lane's speed limit [m/s] (an internal lane's is lowered for its curve by netconvert)."""
        value = self._speed.get(lane_id)
        if value is None:
            value = self._speed[lane_id] = libsumo.lane.getMaxSpeed(lane_id)
        return value

    def width(self, lane_id: str) -> float:
        """Lane width [m]."""
        value = self._width.get(lane_id)
        if value is None:
            value = self._width[lane_id] = libsumo.lane.getWidth(lane_id)
        return value

    def shape(self, lane_id: str) -> tuple[tuple[float, float], ...]:
        """The lane's centre line."""
        value = self._shape.get(lane_id)
        if value is None:
            value = self._shape[lane_id] = tuple(tuple(p) for p in libsumo.lane.getShape(lane_id))
        return value

    def angle(self, lane_id: str) -> float:
        """Heading from the lane's first to its last point [deg]."""
        shape = self.shape(lane_id)
        return heading_of(shape[0], shape[-1])

    def angle_at(self, lane_id: str, pos: float) -> float:
        """Heading of the lane's centre line at lane position ``pos`` [deg]."""
        shape = self.shape(lane_id)
        if len(shape) < 2:
            return 0.0
        ends = self._segment_ends.get(lane_id)
        if ends is None:
            ends = self._segment_ends[lane_id] = tuple(itertools.accumulate(
                math.dist(a, b) for a, b in itertools.pairwise(shape)))
        # SUMO's lane positions run along the lane's length, which may differ from its drawn geometry
        along = pos * ends[-1] / max(self.length(lane_id), 1e-6)
        i = min(bisect.bisect_left(ends, along), len(ends) - 1)
        return heading_of(shape[i], shape[i + 1])

    def kind(self, lane_id: str) -> LaneKind:
        """Road, sidewalk, crossing or walking area."""
        kind = self._kind.get(lane_id)
        if kind is None:
            if is_crossing(lane_id):
                kind = LaneKind.CROSSING
            elif is_walkingarea(lane_id):
                kind = LaneKind.WALKINGAREA
            elif lane_id and self._pedestrian_only(lane_id):
                kind = LaneKind.SIDEWALK
            else:
                kind = LaneKind.ROAD
            self._kind[lane_id] = kind
        return kind

    def neighbours(self, lane_id: str, vclass: str) -> tuple[int, int]:
        """How many lanes next to ``lane_id`` on its edge ``vclass`` may use, to the left and to the right."""
        value = self._neighbours.get(lane_id)
        if value is None:
            edge = edge_of(lane_id)
            count = libsumo.edge.getLaneNumber(edge) if not is_internal(lane_id) else 1
            i = lane_index(lane_id)
            allowed = [vclass in (libsumo.lane.getAllowed(f"{edge}_{k}") or (vclass,)) for k in range(count)]
            left = right = 0
            while i + left + 1 < count and allowed[i + left + 1]:
                left += 1
            while i - right - 1 >= 0 and allowed[i - right - 1]:
                right += 1
            value = self._neighbours[lane_id] = (left, right)
        return value

    @staticmethod
    def _pedestrian_only(lane_id: str) -> bool:
        # shared foot/cycle paths count as sidewalks: no car may drive there
        allowed = libsumo.lane.getAllowed(lane_id)
        return "pedestrian" in allowed and "passenger" not in allowed

    @staticmethod
    def junction_of(lane_id: str) -> str:
        """The junction of an internal lane, crossing or walking area ('' for a normal lane)."""
        return sumo_ids.junction_of(lane_id)

    def next_lane(self, internal_lane: str) -> str:
        """Where an internal lane leads: the next internal lane of its chain, or the outgoing normal lane."""
        value = self._next.get(internal_lane)
        if value is None:
            links = libsumo.lane.getLinks(internal_lane)
            value = (links[0][4] or links[0][0]) if links else ""
            self._next[internal_lane] = value
        return value

    def chain(self, via: str) -> tuple[str, ...]:
        """The internal lanes of a link from its first one (``via``) to the junction's exit."""
        value = self._chain.get(via)
        if value is None:
            parts, lane = [], via
            while is_internal(lane) and lane not in parts:
                parts.append(lane)
                lane = self.next_lane(lane)
            value = self._chain[via] = tuple(parts)
        return value

    def exit_lane(self, internal_lane: str) -> str:
        """The normal lane an internal lane's chain ends on."""
        lane = internal_lane
        for _ in range(8):  # chains have two parts at most; a bound protects against odd networks
            if not is_internal(lane):
                return lane
            lane = self.next_lane(lane)
        return lane

    def internal_foes(self, internal_lane: str) -> frozenset[str]:
        """The internal lanes (vehicles' and crossings) that conflict with an internal lane (SUMO's foe lanes)."""
        value = self._foes.get(internal_lane)
        if value is None:
            foes = libsumo.lane.getInternalFoes(internal_lane) if is_internal(internal_lane) else ()
            value = self._foes[internal_lane] = frozenset(foes)
        return value

    def crossing_foes(self, internal_lane: str) -> tuple[str, ...]:
        """The pedestrian crossings that conflict with a vehicle's internal lane."""
        value = self._crossing_foes.get(internal_lane)
        if value is None:
            value = self._crossing_foes[internal_lane] = tuple(
                sorted(f for f in self.internal_foes(internal_lane) if self.kind(f) is LaneKind.CROSSING)
            )
        return value

    def crossing_point(self, lane_a: str, lane_b: str) -> tuple[float, float] | None:
        """Where the centre lines of two lanes cross: the distance along each [m]; None if they do not."""
        key = (lane_a, lane_b)
        if key not in self._hits:
            self._hits[key] = polyline_intersection(self.shape(lane_a), self.shape(lane_b))
        return self._hits[key]
