"""Hand-built observations for scene tests: an ego heading east on lane e_0 (continuing on f_0) and objects
placed by their distance from it, described by the real SceneBuilder."""

import math

from leapad_service.config import PerceptionSettings
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import (
    EgoState,
    LaneKind,
    ObjectCategory,
    Observation,
    PerceivedObject,
    Perception,
    RouteContext,
)

EGO_LEN = 4.5
EGO_CENTRE_X = -EGO_LEN / 2  # the ego's front bumper is at the origin, heading east
PATH_LANES = ("e_0", "f_0")  # the ego's lane and its continuation


def ego(speed=5.0, waiting=0.0):
    return EgoState(speed=speed, target_speed=speed, x=0.0, y=0.0, angle=90.0, lane_id="e_0", speed_limit=13.9,
                    waiting_s=waiting)


def obj(oid, distance, lateral=0.0, lane="", category=ObjectCategory.CAR, angle=90.0, speed=5.0,
        kind=LaneKind.ROAD):
    """An object whose centre is ``distance`` from the ego's centre, ``lateral`` to its left."""
    fwd = math.sqrt(max(distance**2 - lateral**2, 0.0))
    cx, cy = EGO_CENTRE_X + fwd, lateral
    length = 4.5 if category is not ObjectCategory.PEDESTRIAN else 0.3
    shift = length / 2 if category is not ObjectCategory.PEDESTRIAN else 0.0
    hx, hy = math.sin(math.radians(angle)), math.cos(math.radians(angle))
    # the sensors measure objects on the ego's path lanes along that path (here straight east)
    on_path = cx + shift if lane in PATH_LANES else None
    # as the sensors do: on the path's lanes (heading east) a vehicle heading west drives against its lane
    against = (on_path is not None and category is not ObjectCategory.PEDESTRIAN
               and abs((angle - 90.0 + 180.0) % 360.0 - 180.0) > 135.0)
    return PerceivedObject(id=oid, category=category, x=cx + hx * shift, y=cy + hy * shift, angle=angle,
                           speed=speed, lane_id=lane, lane_kind=kind, length=length,
                           width=0.5 if category is ObjectCategory.PEDESTRIAN else 1.8,
                           route_distance=on_path, against_lane=against)


def describe(*objects, lights=(), stops=(), route=None, speed=5.0, crossings=(), foes=(), waiting=0.0):
    perception = Perception(objects=list(objects), lights=list(lights), stop_signs=list(stops),
                            route=route or RouteContext(future_lanes=["f_0"]), ego_length=EGO_LEN,
                            crossings=list(crossings), junction_foes=list(foes))
    obs = Observation(time=0.0, step=0, ego=ego(speed, waiting), perception=perception)
    return SceneBuilder(PerceptionSettings()).describe(obs)
