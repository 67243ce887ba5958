"""Object tracking over decision frames: a road user the detector misses for a frame is kept (coasted) at
constant velocity for a short while, as a tracker in a real perception stack does.

Without it one missed detection empties the lane ahead for half a second, and a driver that trusts its
sensors accelerates into the car it saw a frame before (the perception-noise runs: most of their collisions
were exactly that). A road user that really left (out of range, out of the simulation) stops being coasted
once its predicted position leaves the sensor range or ``coast_s`` has passed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from leapad_service.perception_models import JunctionFoe, PerceivedObject, Perception
from leapad_service.schemas import EgoState
from leapad_service.sim.geometry import heading_vector


@dataclass(frozen=True)
class _Track:
    obj: PerceivedObject
    foes: tuple[JunctionFoe, ...]
    time: float
    progress_m: float


class DetectionTracker:
    """Fills the gaps of a detector that misses road users now and then (one tracker per episode)."""

    def __init__(self, coast_s: float, range_m: float) -> None:
        self.coast_s = coast_s
        self.range_m = range_m
        self._tracks: dict[str, _Track] = {}

    def update(self, perception: Perception, ego: EgoState, time: float) -> Perception:
        """``perception`` plus the road users seen within the last ``coast_s`` but missing now, each moved on
        at its last speed and heading; their junction conflicts move with them."""
        if self.coast_s <= 0:
            return perception
        seen = {obj.id for obj in perception.objects}
        foes_by_id: dict[str, list[JunctionFoe]] = {}
        for foe in perception.junction_foes:
            foes_by_id.setdefault(foe.foe_id, []).append(foe)
        coasted: list[PerceivedObject] = []
        coasted_foes: list[JunctionFoe] = []
        for track_id, track in list(self._tracks.items()):
            if track_id in seen:
                continue
            age = time - track.time
            predicted = _predict(track, ego, age) if age <= self.coast_s + 1e-6 else None
            if predicted is None or math.hypot(predicted.x - ego.x, predicted.y - ego.y) > self.range_m:
                del self._tracks[track_id]
                continue
            coasted.append(predicted)
            coasted_foes.extend(_predict_foes(track, ego, age))
        for obj in perception.objects:
            self._tracks[obj.id] = _Track(obj, tuple(foes_by_id.get(obj.id, ())), time, ego.progress_m)
        if not coasted:
            return perception
        return perception.model_copy(update={
            "objects": [*perception.objects, *coasted],
            "junction_foes": [*perception.junction_foes, *coasted_foes],
        })


def _predict(track: _Track, ego: EgoState, age: float) -> PerceivedObject:
    obj, moved = track.obj, track.obj.speed * age
    hx, hy = heading_vector(obj.angle)
    update: dict[str, float] = {"x": obj.x + hx * moved, "y": obj.y + hy * moved}
    if obj.route_distance is not None:
        update["route_distance"] = obj.route_distance + moved - (ego.progress_m - track.progress_m)
    return obj.model_copy(update=update)


def _predict_foes(track: _Track, ego: EgoState, age: float) -> list[JunctionFoe]:
    moved, driven = track.obj.speed * age, ego.progress_m - track.progress_m
    return [
        foe.model_copy(update={
            "foe_distance": foe.foe_distance - moved, "foe_exit": foe.foe_exit - moved,
            "ego_distance": foe.ego_distance - driven, "ego_exit": foe.ego_exit - driven,
        })
        for foe in track.foes if foe.ego_exit - driven > 0 and foe.foe_exit - moved > 0
    ]
