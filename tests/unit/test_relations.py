"""Path relations on hand-built sensor reports: leaders, junction conflicts, cut-ins, pedestrians at crossings."""

import math

import pytest

from leapad_service.perception.relations import (
    CORRIDOR_MARGIN_M,
    RelationFinder,
    Relative,
    crossing_right_of_way,
    junction_right_of_way,
)
from leapad_service.schemas import (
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
from leapad_service.sim.geometry import polyline_intersection

EGO = EgoState(speed=5.0, x=0.0, y=0.0, angle=90.0, lane_id="e_0")


def foe(**kw):
    base = dict(foe_id="c", ego_lane=":J_1_0", foe_lane=":J_5_0", ego_distance=20.0, ego_exit=23.0,
                foe_distance=15.0, foe_exit=18.0, ego_yields=True, foe_yields=False, ego_link="m", foe_link="M")
    return JunctionFoe(**(base | kw))


def vehicle(oid="c", speed=6.0, **kw):
    return PerceivedObject(id=oid, category=ObjectCategory.CAR, x=20.0, y=5.0, angle=180.0, speed=speed,
                           lane_id=kw.pop("lane_id", "n_0"), **kw)


def still(forward=10.0, left=0.0, heading=0.0, speed=0.0):
    rad = math.radians(heading)
    return Relative(forward, left, heading, speed * math.cos(rad), -speed * math.sin(rad))


def test_polyline_intersection_gives_the_distance_along_both():
    a = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]
    b = [(5.0, -5.0), (5.0, 5.0)]
    assert polyline_intersection(a, b) == pytest.approx((5.0, 5.0))
    assert polyline_intersection([(0, 0), (1, 0)], [(0, 1), (1, 1)]) is None


def test_a_vehicle_on_the_path_ahead_is_a_leader_and_one_behind_is_not():
    finder = RelationFinder(Perception(), EGO)
    assert finder.relate(vehicle(route_distance=12.0), still())[0] is PathRelation.LEADER
    assert finder.relate(vehicle(route_distance=-3.0), still())[0] is PathRelation.NONE


def test_junction_foes_become_crossing_or_merging_conflicts_with_both_times():
    finder = RelationFinder(Perception(junction_foes=[foe()]), EGO)
    relation, c = finder.relate(vehicle(), still())
    assert relation is PathRelation.CROSSING and c.kind is ConflictKind.CROSS
    assert (c.ego_distance, c.other_distance) == (20.0, 15.0)
    assert c.ego_time == pytest.approx(4.0) and c.other_time == pytest.approx(2.5)
    assert c.right_of_way is RightOfWay.OTHER  # the ego's link is minor, the foe's major
    merging = RelationFinder(Perception(junction_foes=[foe(merge=True)]), EGO).relate(vehicle(), still())
    assert merging[0] is PathRelation.MERGING and merging[1].kind is ConflictKind.MERGE
    standing = RelationFinder(Perception(junction_foes=[foe()]), EGO).relate(vehicle(speed=0.0), still())[1]
    assert standing.other_time is None


def test_a_foe_that_follows_the_ego_in_sumo_gives_the_ego_the_right_of_way():
    # both links minor at a merge: by the links the ego yields, but the car waits behind the ego
    perception = Perception(junction_foes=[foe(merge=True, ego_link="m", foe_link="m", foe_yields=True)])
    led = RelationFinder(perception, EGO).relate(vehicle(follows_ego=True), still())[1]
    assert led.right_of_way is RightOfWay.EGO
    free = RelationFinder(perception, EGO).relate(vehicle(), still())[1]
    assert free.right_of_way is not RightOfWay.EGO


@pytest.mark.parametrize("ego_link,foe_link,ego_yields,foe_yields,expected", [
    ("G", "r", True, False, RightOfWay.EGO),  # the foe has red: signals beat the junction logic
    ("r", "G", False, True, RightOfWay.OTHER),
    ("G", "g", True, True, RightOfWay.EGO),  # a permissive green gives way to a protected one
    ("g", "G", False, False, RightOfWay.OTHER),  # left turn against oncoming traffic
    ("M", "m", False, True, RightOfWay.EGO),
    ("m", "M", True, False, RightOfWay.OTHER),
    ("w", "w", True, True, RightOfWay.EQUAL),  # all-way stop
    ("M", "", False, True, RightOfWay.OTHER),  # the foe is already inside the junction
    ("Z", "Z", False, True, RightOfWay.EQUAL),  # zipper merge: they take turns, the one nearer the merge first
    ("Z", "", False, True, RightOfWay.OTHER),  # one that has entered the zipper junction is let through
])
def test_right_of_way_at_a_junction(ego_link, foe_link, ego_yields, foe_yields, expected):
    f = foe(ego_link=ego_link, foe_link=foe_link, ego_yields=ego_yields, foe_yields=foe_yields)
    assert junction_right_of_way(f) is expected


def test_pedestrian_priority_at_a_crossing_follows_the_ego_link():
    assert crossing_right_of_way("m") is RightOfWay.OTHER  # zebra: the vehicle's link is minor
    assert crossing_right_of_way("g") is RightOfWay.OTHER  # turning on green while they have green
    assert crossing_right_of_way("M") is RightOfWay.EGO


def test_a_blinking_vehicle_beside_and_ahead_is_cutting_in():
    p = Perception()
    obj = vehicle(signals=1)  # right blinker, on the ego's left
    relation, c = RelationFinder(p, EGO).relate(obj, still(forward=10.0, left=3.2))
    assert relation is PathRelation.MERGING and c.kind is ConflictKind.CUT_IN
    assert c.ego_distance == pytest.approx(10.0 - 2.25 - 2.25)
    # no blinker and no lateral motion: it keeps its lane
    assert RelationFinder(p, EGO).relate(vehicle(), still(forward=10.0, left=3.2))[0] is PathRelation.NONE
    # drifting towards the ego's lane at 0.6 m/s counts too
    drifting = still(forward=10.0, left=3.2, heading=6.0, speed=6.0)
    assert RelationFinder(p, EGO).relate(vehicle(), drifting)[0] is PathRelation.MERGING


CROSSING = PathCrossing(lane_id=":J_c0_0", distance=12.0, position=3.0, length=8.0, width=4.0, angle=0.0,
                        start=(14.0, -3.0), end=(14.0, 5.0), ego_link="m")


def pedestrian(y, angle=0.0, speed=1.2, lane=":J_c0_0", kind=LaneKind.CROSSING, next_edge=""):
    return PerceivedObject(id="p", category=ObjectCategory.PEDESTRIAN, x=14.0, y=y, angle=angle, speed=speed,
                           lane_id=lane, lane_kind=kind, length=0.3, width=0.5, next_edge=next_edge)


def test_a_pedestrian_on_a_crossing_the_path_uses():
    finder = RelationFinder(Perception(crossings=[CROSSING]), EGO)
    half = 0.9 + CORRIDOR_MARGIN_M + 0.25
    # 3 m before the ego's path on the crossing, walking towards it
    relation, c = finder.relate(pedestrian(y=-3.0, angle=0.0), still())
    assert relation is PathRelation.ON_CROSSING and c.kind is ConflictKind.CROSSING
    assert c.other_distance == pytest.approx(3.0 - half) and c.other_time == pytest.approx((3.0 - half) / 1.2, abs=0.01)
    assert c.ego_distance == pytest.approx(12.0 - 2.0 - CORRIDOR_MARGIN_M) and c.right_of_way is RightOfWay.OTHER
    # the same place walking away: no arrival time
    assert finder.relate(pedestrian(y=-3.0, angle=180.0), still())[1].other_time is None
    # in the path: negative distance, by how deep inside the corridor
    inside = finder.relate(pedestrian(y=0.5, speed=0.0), still())[1]
    assert inside.other_distance == pytest.approx(0.5 - half) and inside.other_distance < 0


def test_a_pedestrian_beside_the_crossing_heading_onto_it_and_one_elsewhere():
    finder = RelationFinder(Perception(crossings=[CROSSING]), EGO)
    kerb = pedestrian(y=-4.0, lane=":J_w1_0", kind=LaneKind.WALKINGAREA, next_edge=":J_c0")
    relation, c = finder.relate(kerb, still())
    assert relation is PathRelation.TO_CROSSING and c.other_distance == pytest.approx(1.0 + 3.0 - 1.65)
    assert c.right_of_way is RightOfWay.OTHER
    away = pedestrian(y=-4.0, lane=":J_w1_0", kind=LaneKind.WALKINGAREA, next_edge="s_0")
    assert finder.relate(away, still()) == (PathRelation.NONE, None)
    sidewalk = pedestrian(y=-4.0, lane="s_0", kind=LaneKind.SIDEWALK)
    assert finder.relate(sidewalk, still()) == (PathRelation.NONE, None)


def test_constant_velocity_only_where_nothing_else_is_known():
    finder = RelationFinder(Perception(), EGO)
    # a pedestrian on the roadway walking into the ego's path
    jaywalker = pedestrian(y=3.0, angle=180.0, lane="r_1", kind=LaneKind.ROAD)
    relation, c = finder.relate(jaywalker, still(forward=15.0, left=3.0, heading=90.0, speed=1.2))
    assert relation is PathRelation.CROSSING and c.kind is ConflictKind.PREDICTED
    assert c.other_time == pytest.approx((3.0 - (0.9 + 0.25 + CORRIDOR_MARGIN_M)) / 1.2, abs=0.01)
    # a vehicle on a lane whose path does not meet the ego's is no conflict, whatever its heading
    assert finder.relate(vehicle(), still(forward=15.0, left=3.0, heading=90.0, speed=6.0))[0] is PathRelation.NONE
