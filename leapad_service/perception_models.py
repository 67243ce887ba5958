"""Typed models of what the ego's sensors report (road users, lights, stop signs, the route, the junction foes
and crossings of its path) and of where paths meet (the path relation and conflict point of a critical object).
Re-exported by :mod:`leapad_service.schemas`, where every boundary imports them from."""

from __future__ import annotations

from enum import StrEnum

from pydantic import BaseModel, Field


class ObjectCategory(StrEnum):
    """Semantic categories of perceived objects."""

    CAR = "car"
    BUS = "bus"
    TRUCK = "truck"
    MOTORCYCLE = "motorcycle"
    BICYCLE = "bicycle"
    PEDESTRIAN = "pedestrian"
    TRAFFIC_LIGHT = "traffic_light"
    STOP_SIGN = "stop_sign"


class LaneKind(StrEnum):
    """What kind of lane an object stands on."""

    ROAD = "road"
    SIDEWALK = "sidewalk"
    CROSSING = "crossing"
    WALKINGAREA = "walkingarea"


class PerceivedObject(BaseModel):
    """A road user as the ego's sensors report it, in world coordinates (SUMO's convention)."""

    id: str
    category: ObjectCategory
    x: float = Field(description="front-bumper centre (vehicles) or centre (persons), east [m]")
    y: float = Field(description="north [m]")
    angle: float = Field(description="SUMO heading: 0 = north, clockwise [deg]")
    speed: float = Field(ge=0, description="[m/s]")
    lane_id: str = ""
    lane_kind: LaneKind = LaneKind.ROAD
    length: float = Field(4.5, gt=0)
    width: float = Field(1.8, gt=0)
    route_distance: float | None = Field(
        None, description="along the ego's path from its front to the object's front, if on that path [m]"
    )
    against_lane: bool = Field(
        False, description="a vehicle on the ego's path lanes heading against its lane's direction at its "
                           "position (a two-way lane): it comes towards the ego along the path"
    )
    signals: int = Field(0, ge=0, description="SUMO signal bits, read for vehicles beside the ego: 1 right, 2 left blinker")
    next_edge: str = Field("", description="pedestrians on a walking area: the edge they walk onto next")
    follows_ego: bool = Field(
        False, description="a vehicle whose path meets the ego's and whose leader in SUMO is the ego: it waits "
                           "behind the ego, wherever their lanes join"
    )


class PerceivedLight(BaseModel):
    """A traffic light ahead; ``controls_ego`` is False for a signal that governs another direction."""

    id: str
    state: str = Field(description="SUMO link state of the signal: r, y, g, G, ...")
    distance: float = Field(description="to its stop line along the route [m]")
    controls_ego: bool = True


class PerceivedStopSign(BaseModel):
    """A stop sign (priority_stop or all-way stop junction) on the route ahead."""

    id: str
    distance: float = Field(description="to its stop line along the route [m]")
    all_way: bool = False
    stopped: bool = Field(False, description="the ego has already come to a full stop at this sign")


class Manoeuvre(StrEnum):
    """The ego's next manoeuvre from its route."""

    STRAIGHT = "straight"
    LEFT = "left"
    RIGHT = "right"
    U_TURN = "u-turn"
    ARRIVE = "arrive"


class RouteContext(BaseModel):
    """Where the route takes the ego next."""

    manoeuvre: Manoeuvre = Manoeuvre.STRAIGHT
    junction_distance: float | None = Field(None, description="to the next junction's stop line [m]")
    link_state: str = Field("", description="SUMO state of the next link: M major, m minor, = equal, s stop, ...")
    lane_change: int = Field(0, description="lanes to change to stay on the route (+ left, - right)")
    in_junction: bool = False
    junction_exit: float | None = Field(
        None, description="inside a junction: from the ego's front to the end of its internal lanes there [m]")
    turn_speed: float | None = Field(
        None, ge=0, description="speed limit through the next junction on the route (its internal lanes) [m/s]")
    future_lanes: list[str] = Field(default_factory=list, description="the ego lane's continuation along the route")
    lane_width: float = 3.2
    lanes_left: int = Field(0, ge=0, description="lanes beside the ego's on its edge it may drive on, to the left")
    lanes_right: int = Field(0, ge=0, description="...and to the right")


class Perception(BaseModel):
    """Everything the ego's sensors report at one decision step."""

    objects: list[PerceivedObject] = Field(default_factory=list)
    lights: list[PerceivedLight] = Field(default_factory=list)
    stop_signs: list[PerceivedStopSign] = Field(default_factory=list)
    route: RouteContext = RouteContext()
    ego_length: float = 4.5
    ego_width: float = 1.8
    junction_foes: list[JunctionFoe] = Field(default_factory=list, description="conflicts at the junctions ahead")
    crossings: list[PathCrossing] = Field(default_factory=list, description="pedestrian crossings the path goes over")


class JunctionFoe(BaseModel):
    """Where another vehicle's path crosses or merges with the ego's at a junction ahead (SUMO's junction model:
    ``vehicle.getJunctionFoes``), with the state of each party's link through that junction."""

    foe_id: str
    ego_lane: str = Field(description="the ego's internal lane where the paths meet")
    foe_lane: str = Field(description="the foe's internal lane where the paths meet")
    ego_distance: float = Field(description="from the ego's front to the conflict area along its path [m]")
    ego_exit: float = Field(description="from the ego's front to the end of the conflict area [m]")
    foe_distance: float = Field(description="from the foe's front to the conflict area along its path; < 0: in it [m]")
    foe_exit: float = Field(description="from the foe's front to the end of the conflict area [m]")
    ego_yields: bool = Field(description="the junction logic makes the ego respond to (give way to) the foe")
    foe_yields: bool = Field(description="the junction logic makes the foe give way to the ego")
    merge: bool = Field(False, description="both lanes lead onto the same lane: a merge, not a crossing")
    ego_link: str = Field("", description="state of the ego's link into that junction")
    foe_link: str = Field("", description="state of the foe's link; '' when it is already inside the junction")


class PathCrossing(BaseModel):
    """A pedestrian crossing that the ego's path goes over, and where."""

    lane_id: str
    distance: float = Field(description="from the ego's front to where its path meets the crossing's centre line [m]")
    position: float = Field(description="that point's position along the crossing, from its start [m]")
    length: float = Field(gt=0)
    width: float = Field(gt=0)
    angle: float = Field(description="SUMO heading of the crossing from its start to its end [deg]")
    start: tuple[float, float] = Field(description="the crossing's first point (x, y)")
    end: tuple[float, float] = Field(description="the crossing's last point (x, y)")
    ego_link: str = Field("", description="state of the ego's link into that junction")


class PathRelation(StrEnum):
    """How an object's own path meets the ego's route path."""

    LEADER = "leader"  #: on the ego's path ahead (inside junctions too)
    MERGING = "merging"  #: about to enter the ego's path: cut-in, merge, turning in
    CROSSING = "crossing"  #: its path crosses the ego's at a conflict point
    ON_CROSSING = "on crossing"  #: a pedestrian on a crossing the ego's path goes over
    TO_CROSSING = "to crossing"  #: a pedestrian beside such a crossing, heading onto it
    NONE = "no conflict"


class RightOfWay(StrEnum):
    """Who goes first at a conflict point, from the link states and the junction logic."""

    EGO = "ego"  #: the other must give way
    OTHER = "other"  #: the ego must give way
    EQUAL = "equal"  #: all-way stop or right-before-left: first come, first served
    NONE = "none"  #: not regulated (a pedestrian off a crossing, a lane change)


class ConflictKind(StrEnum):
    """Where the two paths meet."""

    MERGE = "merge"  #: onto the same lane
    CROSS = "cross"  #: across each other inside a junction
    CROSSING = "crossing"  #: a pedestrian crossing
    CUT_IN = "cut-in"  #: a lane change into the ego's lane
    PREDICTED = "predicted"  #: constant-velocity prediction where nothing else is known


class Conflict(BaseModel):
    """Where and when the ego and an object would meet, each along its own path."""

    kind: ConflictKind
    ego_distance: float = Field(description="from the ego's front to the conflict area [m]")
    ego_exit: float = Field(description="from the ego's front to where it has left the area [m]")
    other_distance: float = Field(description="from the object to the area along its path; <= 0: in it [m]")
    other_exit: float = Field(description="from the object to where it has left the area [m]")
    ego_time: float | None = Field(None, description="until the ego reaches the area at its speed; None if standing [s]")
    other_time: float | None = Field(
        None, description="until the object reaches the area at its speed; None if standing or moving away [s]"
    )
    right_of_way: RightOfWay = RightOfWay.NONE
    ego_link: str = Field("", description="SUMO state of the ego's link there")
    other_link: str = Field("", description="SUMO state of the object's link there ('' inside the junction)")
