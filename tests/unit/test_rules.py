"""The rules backend of the Analytic Process on hand-built scenes."""

import pytest
from scenes import describe, obj

from leapad_service.chat_format.prompt import format_reply, parse_reply
from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.bounds import Bound
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.schemas import (
    JunctionFoe,
    LaneKind,
    MetaAction,
    Motion,
    ObjectCategory,
    PathCrossing,
    PathRelation,
    PerceivedLight,
    PerceivedStopSign,
    RightOfWay,
    RouteContext,
)


def reasoner():
    return RuleReasoner(RulesSettings(), v_max=8.3, stop_zone_m=4.0)


def decide(scene, r=None):
    return (r or reasoner()).decide(scene)


def light(state, distance):
    return PerceivedLight(id="tl", state=state, distance=distance)


def test_clear_road_accelerates_to_the_cap_then_holds():
    assert decide(describe(speed=5.0)).action is MetaAction.AC
    scene = describe(speed=8.3)
    scene.ego.target_speed = 8.3
    assert decide(scene).action is MetaAction.IDLE


def test_red_light_close_means_stop_far_means_go_on():
    near = decide(describe(lights=[light("r", 12.0)], speed=8.0))
    assert near.action is MetaAction.STOP and "red light" in near.reasoning and near.objects == ["tl"]
    assert decide(describe(lights=[light("r", 59.0)], speed=5.0)).action is MetaAction.AC


def test_yellow_dilemma():
    assert decide(describe(lights=[light("y", 40.0)], speed=8.0)).action is MetaAction.IDLE  # not binding yet
    can_stop = decide(describe(lights=[light("y", 15.0)], speed=8.0))
    assert can_stop.action in (MetaAction.DC, MetaAction.STOP)
    too_close = decide(describe(lights=[light("y", 4.0)], speed=8.0))
    assert too_close.action in (MetaAction.AC, MetaAction.IDLE)
    assert "too close to stop comfortably" in too_close.reasoning


def test_stop_sign_full_stop_then_go_when_clear():
    route = RouteContext(junction_distance=3.0, link_state="s")
    sign = [PerceivedStopSign(id="stop@x", distance=3.0)]
    assert decide(describe(stops=sign, route=route, speed=3.0)).action is MetaAction.STOP
    served = [PerceivedStopSign(id="stop@x", distance=3.0, stopped=True)]  # the sensors saw the full stop
    assert decide(describe(stops=served, route=route, speed=0.05)).action is MetaAction.AC
    assert decide(describe(stops=served, route=route, speed=1.0)).action is MetaAction.AC
    far = [PerceivedStopSign(id="stop@x", distance=9.0)]  # stopped 9 m before the line: creep up
    assert decide(describe(stops=far, route=route, speed=0.0)).action is MetaAction.AC
    near = [PerceivedStopSign(id="stop@x", distance=2.5)]
    assert decide(describe(stops=near, route=route, speed=3.0)).action is MetaAction.STOP
    # stopped, but a vehicle with the right of way reaches the conflict area while the ego would be in it
    cross = obj("x", 20.0, lateral=18.0, angle=180.0, speed=10.0, lane="h_0")
    foe = JunctionFoe(foe_id="x", ego_lane=":J_0_0", foe_lane=":J_4_0", ego_distance=6.0, ego_exit=9.0,
                      foe_distance=18.0, foe_exit=21.0, ego_yields=True, foe_yields=False, ego_link="s", foe_link="M")
    waiting = decide(describe(cross, stops=served, route=route, speed=0.0, foes=[foe]))
    assert waiting.action is MetaAction.STOP and "has the right of way" in waiting.reasoning


def test_stopped_leader_and_following():
    stop = decide(describe(obj("c", 10.0, lane="e_0", speed=0.0), speed=6.0))
    assert stop.action is MetaAction.STOP and stop.objects == ["c"]
    follow = describe(obj("c", 45.0, lane="e_0", speed=8.0), speed=5.0)
    assert decide(follow).action is MetaAction.AC
    close = describe(obj("c", 12.0, lane="e_0", speed=6.0), speed=6.0)
    assert decide(close).action in (MetaAction.DC, MetaAction.STOP)  # 7.5 m gap < two seconds at 6 m/s


CROSSING = PathCrossing(lane_id=":J_c0_0", distance=16.0, position=3.0, length=8.0, width=4.0, angle=0.0,
                        start=(14.0, -3.0), end=(14.0, 5.0), ego_link="m")


def ped(lateral, speed=1.2, angle=0.0, waiting=0.0, ego_speed=6.0, at_line=False):
    """A pedestrian on a crossing 16 m ahead (or, ``at_line``, 4 m ahead with the ego waiting at the line)."""
    ahead = 4.0 if at_line else 16.0
    crossing = CROSSING.model_copy(update={"distance": ahead, "start": (ahead - 2.0, -3.0), "end": (ahead - 2.0, 5.0)})
    p = obj("p", ahead + 0.5, lateral=lateral, category=ObjectCategory.PEDESTRIAN, kind=LaneKind.CROSSING,
            speed=speed, angle=angle, lane=":J_c0_0")
    return describe(p, route=RouteContext(junction_distance=ahead - 4.0 + 1.5 if at_line else 12.0),
                    speed=ego_speed, crossings=[crossing], waiting=waiting)


def test_pedestrians_walking_into_the_path_on_the_crossing_are_given_way():
    d = decide(ped(lateral=-3.0, angle=0.0))  # 3 m to the right, walking left towards the path
    assert d.action in (MetaAction.STOP, MetaAction.DC) and "walking into my path" in d.reasoning
    assert decide(ped(lateral=-3.0, angle=180.0)).action is MetaAction.AC  # walking away from it


def test_pedestrians_waiting_at_a_zebra_are_given_way_and_crept_past_only_after_the_patience():
    d = decide(ped(lateral=2.5, speed=0.0))  # the ego's link over the crossing is minor: theirs to cross
    assert d.action in (MetaAction.DC, MetaAction.STOP) and "where they have the right of way: give way" in d.reasoning
    at_line = ped(lateral=2.5, speed=0.0, ego_speed=0.0, at_line=True)
    assert decide(at_line).action is MetaAction.STOP
    waited = decide(ped(lateral=2.5, speed=0.0, ego_speed=0.0, waiting=9.0, at_line=True))
    assert waited.action is MetaAction.AC and "creep past" in waited.reasoning


def test_pedestrians_standing_beside_the_path_at_a_signal_are_passed_slowly_not_waited_for():
    beside = ped(lateral=2.5, speed=0.0)
    beside.objects[0].conflict.ego_link = "G"  # their red: they wait for their own green
    beside.objects[0].conflict.right_of_way = RightOfWay.EGO
    d = decide(beside)
    assert d.action is not MetaAction.STOP and "pass slowly" in d.reasoning
    fast = ped(lateral=2.5, speed=0.0, ego_speed=7.0)
    fast.objects[0].conflict.ego_link = "G"
    fast.objects[0].conflict.right_of_way = RightOfWay.EGO
    fast.ego.target_speed = 7.0
    assert decide(fast).action is MetaAction.DC


def test_bounded_waiting_creeps_past_a_standing_pedestrian_clear_of_the_footprint():
    # 1.5 m beside the path centre: inside the safety margin but 0.35 m clear of the car's side
    assert decide(ped(lateral=1.5, speed=0.0, ego_speed=0.0, at_line=True)).action is MetaAction.STOP
    waited = decide(ped(lateral=1.5, speed=0.0, ego_speed=0.0, waiting=9.0, at_line=True))
    assert waited.action is MetaAction.AC and "creep past" in waited.reasoning
    # right in front of the car: never crept past, however long the wait
    assert decide(ped(lateral=0.3, speed=0.0, ego_speed=0.0, waiting=60.0, at_line=True)).action is MetaAction.STOP
    # once they move, the wait is over
    moving = ped(lateral=1.5, speed=1.0, angle=180.0, ego_speed=0.0, waiting=60.0, at_line=True)
    assert decide(moving).action is MetaAction.STOP


def conflict_scene(right_of_way_links, foe_distance=14.0, foe_speed=7.0, merge=False, ego_speed=6.0, waiting=0.0):
    ego_link, foe_link = right_of_way_links
    foe = JunctionFoe(foe_id="x", ego_lane=":J_0_0", foe_lane=":J_4_0", ego_distance=14.0, ego_exit=17.0,
                      foe_distance=foe_distance, foe_exit=foe_distance + 3.0, ego_yields=ego_link in "mg",
                      foe_yields=foe_link in "mg", merge=merge, ego_link=ego_link, foe_link=foe_link)
    car = obj("x", 18.0, lateral=10.0, angle=180.0, speed=foe_speed, lane="n_0")
    return describe(car, foes=[foe], route=RouteContext(junction_distance=12.0, link_state=ego_link),
                    speed=ego_speed, waiting=waiting)


def test_conflict_points_follow_the_right_of_way_and_both_arrival_times():
    give_way = decide(conflict_scene(("m", "M")))
    assert give_way.action in (MetaAction.STOP, MetaAction.DC) and "has the right of way" in give_way.reasoning
    assert decide(conflict_scene(("M", "m"))).action is MetaAction.AC  # it has to give way to the ego
    assert decide(conflict_scene(("m", "M"), foe_distance=80.0)).action is MetaAction.AC  # far away: go first
    assert decide(conflict_scene(("m", "M"), foe_speed=0.0)).action is MetaAction.AC  # standing before the area
    inside = decide(conflict_scene(("M", ""), foe_distance=-1.5, foe_speed=0.0))
    assert inside.action in (MetaAction.STOP, MetaAction.DC) and "inside the conflict area" in inside.reasoning
    # a vehicle with the right of way against the ego that cannot stop any more is braked for
    late = decide(conflict_scene(("G", "r"), foe_distance=6.0, foe_speed=9.0))
    assert late.action in (MetaAction.STOP, MetaAction.DC) and "cannot stop" in late.reasoning


def test_a_car_merging_ahead_becomes_the_leader():
    scene = conflict_scene(("G", ""), foe_distance=4.0, foe_speed=3.0, merge=True, ego_speed=7.0)
    d = decide(scene)
    assert d.action in (MetaAction.STOP, MetaAction.DC) and "gap 5.5 m" in d.reasoning  # 14 - 4 - 4.5


def test_a_vehicle_that_must_give_way_before_a_merge_is_not_waited_for_unless_it_can_no_longer_stop():
    """A vehicle on a link that must give way to the ego's (its red light, a green without priority, a minor road)
    and that has not entered the junction waits for the ego, standing or still rolling up to its line: the ego
    with the green goes. Waiting for it handed it the merge, and SUMO's driver then waited for the ego (a
    deadlock in a junction), or a stream of them took the merge one after another while the ego stood."""
    for links in (("G", "r"), ("G", "g"), ("M", "m")):
        for speed in (0.0, 3.0):  # 3 m/s stops within 2.6 m at 4 m/s^2 after half a second: it can stop
            assert decide(conflict_scene(links, foe_distance=4.0, foe_speed=speed, merge=True)).action is MetaAction.AC
    # one that can no longer stop before the merge gets onto the lane first: it becomes the leader
    committed = decide(conflict_scene(("G", "g"), foe_distance=4.0, foe_speed=8.0, merge=True))
    assert committed.action in (MetaAction.STOP, MetaAction.DC) and "car x" in committed.reasoning
    # with the right of way (its priority link, or already inside the junction) it gets the merge first
    for links in (("r", "G"), ("g", "G"), ("G", "")):
        theirs = decide(conflict_scene(links, foe_distance=4.0, foe_speed=3.0, merge=True))
        assert theirs.action in (MetaAction.STOP, MetaAction.DC)


def test_the_ego_slows_before_a_tight_turn_to_its_speed_through_the_junction():
    uturn = RouteContext(junction_distance=5.0, link_state="M", manoeuvre="u-turn", turn_speed=3.0)
    d = decide(describe(route=uturn, speed=8.0))
    assert d.action in (MetaAction.DC, MetaAction.STOP) and "slow to 5.8 m/s" in d.reasoning  # sqrt(9 + 2*2.5*5)
    assert "u-turn at most 3.0 m/s" in describe(route=uturn, speed=8.0).text
    # far from the turn, or a straight link as fast as the road: no bound
    far = uturn.model_copy(update={"junction_distance": 60.0})
    assert "slow to" not in decide(describe(route=far, speed=8.0)).reasoning
    fast = uturn.model_copy(update={"turn_speed": 13.9})
    assert "slow to" not in decide(describe(route=fast, speed=8.0)).reasoning


def test_a_vehicle_standing_with_room_ahead_of_it_is_passed_by_the_free_lane():
    parked = obj("parked", 7.0, lane="e_0", speed=0.0)
    route = RouteContext(junction_distance=80.0, link_state="M", lanes_left=1)
    assert decide(describe(parked, route=route, speed=0.0, waiting=5.0)).action is MetaAction.STOP
    d = decide(describe(parked, route=route, speed=0.0, waiting=20.0))
    assert d.action is MetaAction.LCL and "to pass it" in d.reasoning
    # not at a red light (a queue), not with the other lane taken, not without another lane
    red = [PerceivedLight(id="tl", state="r", distance=12.0)]
    assert decide(describe(parked, route=route, lights=red, speed=0.0, waiting=20.0)).action is MetaAction.STOP
    beside = obj("b", 8.0, lateral=3.2, lane="e_1", speed=0.0)
    assert decide(describe(parked, beside, route=route, speed=0.0, waiting=20.0)).action is MetaAction.STOP
    single = RouteContext(junction_distance=80.0, link_state="M")
    assert decide(describe(parked, route=single, speed=0.0, waiting=20.0)).action is MetaAction.STOP


def test_a_road_user_standing_face_to_face_on_a_two_way_lane_is_passed_by_the_free_lane():
    """On a lane shared by both directions (SUMO bidi) a cyclist waiting for the ego to clear its way faces it
    across a small junction: the two would wait for each other until the blocked limit."""
    def cyclist(angle):
        # driving along its own (reverse) lane: not against its lane, as the sensors report a bidi occupant
        bike = obj("bike", 5.5, lane="f_0", category=ObjectCategory.BICYCLE, angle=angle, speed=0.0)
        return bike.model_copy(update={"against_lane": False, "length": 1.6, "width": 0.7})

    route = RouteContext(junction_distance=2.4, link_state="g", lanes_right=1, future_lanes=["f_0"])
    facing = describe(cyclist(270.0), route=route, speed=0.0, waiting=20.0)
    assert next(o for o in facing.objects if o.id == "bike").path is PathRelation.LEADER
    d = decide(facing)
    assert d.action is MetaAction.LCR and "facing me (deadlock rule)" in d.reasoning and "bike" in d.objects
    # not before the patience is used up; and one heading the ego's way is a queue at the junction: wait
    assert decide(describe(cyclist(270.0), route=route, speed=0.0, waiting=5.0)).action is MetaAction.STOP
    assert decide(describe(cyclist(90.0), route=route, speed=0.0, waiting=20.0)).action is MetaAction.STOP
    # with no lane beside the ego's there is nowhere to go
    single = route.model_copy(update={"lanes_right": 0})
    assert decide(describe(cyclist(270.0), route=single, speed=0.0, waiting=20.0)).action is MetaAction.STOP


def test_reasoning_round_trips_through_the_paper_format():
    d = decide(describe(obj("c", 10.0, lane="e_0", speed=0.0), speed=6.0))
    reasoning, action = parse_reply(format_reply(d.reasoning, d.action))
    assert action is d.action and reasoning == d.reasoning.strip()
    assert d.backend == "rules"


@pytest.mark.parametrize("distance", [0.5, 2.0, 10.0, 50.0])
def test_stop_speed_is_consistent(distance):
    r = reasoner()
    v = r.kinematics.stop_speed(distance)
    cfg = r.cfg
    assert v * cfg.reaction_s + v * v / (2 * cfg.comfort_decel) == pytest.approx(distance, rel=1e-6)



def test_stopping_gap_keeps_a_margin_above_sumos_collision_gap():
    cfg = RulesSettings()
    assert cfg.standstill_gap_m >= cfg.collision_gap_m + 0.5  # range noise must not carry the ego below minGap
    # a standing leader 3.3 m ahead at walking pace: the ego stops here rather than creeping into the 2.5 m band
    scene = describe(obj("c", 3.3 + 2.25 + 2.25, lane="e_0", speed=0.0), speed=1.0)
    leader = next(o for o in scene.objects if o.id == "c")
    assert leader.gap == pytest.approx(3.3, abs=0.3)
    assert decide(scene).action is MetaAction.STOP


def test_a_hard_bound_slightly_below_the_speed_is_honoured_at_walking_pace():
    r = reasoner()
    hard = Bound(1.0, True, "a stop point a few metres ahead")
    action, _ = r.choose([Bound(8.3, False, "cruise"), hard], speed=1.5, target=1.5)
    assert action is MetaAction.DC
    # at speed the wider tolerance stays (no DC/AC chatter around a bound with seconds of room)
    action, _ = r.choose([Bound(8.3, False, "cruise"), Bound(7.6, True, "far stop point")], speed=8.0, target=7.9)
    assert action is MetaAction.IDLE
    # the target already at the bound: no further braking while the speed follows it down
    action, _ = r.choose([Bound(8.3, False, "cruise"), hard], speed=1.5, target=1.0)
    assert action is MetaAction.IDLE


def test_yellow_with_the_ego_nearly_standing_inside_the_line_margin_means_stop():
    standing = decide(describe(lights=[light("y", 0.6)], speed=0.05))
    assert standing.action is MetaAction.STOP and "too close" not in standing.reasoning
    slow = decide(describe(lights=[light("y", 2.0)], speed=1.0))  # 1 m/s stops in 0.2 m: stop, not continue
    assert slow.action is not MetaAction.AC and "comfortable stop is possible" in slow.reasoning


def test_a_road_user_coming_towards_the_ego_on_its_path_is_oncoming_not_a_leader_driving_away():
    scene = describe(obj("o", 30.0, lane="e_0", angle=270.0, speed=8.0), speed=6.0)
    oncoming = next(o for o in scene.objects if o.id == "o")
    assert oncoming.closing_speed == pytest.approx(14.0) and oncoming.ttc is not None and oncoming.ttc < 3.0
    assert "Coming towards you" in oncoming.reasoning
    d = decide(scene)
    assert d.action is MetaAction.STOP and "comes towards me on my path" in d.reasoning and d.objects == ["o"]
    # standing still does not open the gap to it: the ego stays stopped while it keeps coming
    still = decide(describe(obj("o", 17.0, lane="e_0", angle=270.0, speed=4.5), speed=0.1))
    assert still.action is MetaAction.STOP
    # the same road user driving away along the path is followed as before
    assert decide(describe(obj("o", 30.0, lane="e_0", angle=90.0, speed=8.0), speed=6.0)).action is MetaAction.AC


def test_traffic_on_the_lane_after_a_u_turn_heads_towards_the_ego_but_drives_away_along_its_path():
    # hamburg crossings_016: before a U-turn, cars on the lane the ego turns onto head towards it (178 deg) on
    # the ego's path lanes; taken as oncoming ("TTC 1.8 s: stop before it"), System I stood until blocked
    after_turn = obj("u", 28.0, lateral=7.7, lane="f_0", angle=270.0, speed=11.5)
    after_turn.against_lane = False  # the sensors: it heads the way its lane (the path after the U-turn) runs
    after_turn.route_distance = 46.0
    scene = describe(after_turn, speed=1.0)
    u = next(o for o in scene.objects if o.id == "u")
    assert u.ttc is None and u.motion is not Motion.APPROACHING and "Coming towards you" not in u.reasoning
    assert decide(scene).action is MetaAction.AC


def test_a_vehicle_facing_the_ego_in_its_straight_path_close_ahead_blocks_it_whatever_its_lane():
    # overlapping opposite lanes: SUMO puts it on a lane off the ego's path, but it stands in front of the ego
    scene = describe(obj("h", 12.0, lane="r_0", angle=270.0, speed=0.0), speed=5.0)
    head_on = next(o for o in scene.objects if o.id == "h")
    assert head_on.path.value == "leader" and head_on.gap == pytest.approx(7.5, abs=0.1)
    assert decide(scene).action in (MetaAction.DC, MetaAction.STOP)
    # oncoming traffic in its own lane beside the ego's path is not an obstacle
    beside = describe(obj("h", 12.0, lateral=3.2, lane="r_0", angle=270.0, speed=8.0), speed=5.0)
    assert next(o for o in beside.objects if o.id == "h").path.value == "no conflict"


def standing_in_the_area(lateral, waiting, manoeuvre="straight"):
    """A cyclist waiting to turn across the ego's path, standing 2 m inside the conflict area that SUMO's lanes
    give, ``lateral`` metres left of the ego's straight path; the ego stands at its hold point."""
    foe = JunctionFoe(foe_id="b", ego_lane=":J_0_0", foe_lane=":J_4_0", ego_distance=4.5, ego_exit=8.5,
                      foe_distance=-2.0, foe_exit=2.0, ego_yields=False, foe_yields=False, ego_link="m",
                      foe_link="m")
    bike = obj("b", 10.0, lateral=lateral, angle=270.0, speed=0.0, lane="w_0", category=ObjectCategory.BICYCLE)
    bike.length, bike.width = 1.6, 0.7
    route = RouteContext(in_junction=True, link_state="m", manoeuvre=manoeuvre)
    return describe(bike, foes=[foe], route=route, speed=0.0, waiting=waiting)


def test_a_road_user_standing_in_the_area_but_clear_of_a_straight_path_is_waited_out_then_crept_past():
    assert decide(standing_in_the_area(3.2, waiting=2.0)).action is MetaAction.STOP  # first, wait
    crept = decide(standing_in_the_area(3.2, waiting=60.0))
    assert crept.action is MetaAction.AC and "creep past" in crept.reasoning
    # in the ego's corridor, or with a turning path that the box cannot be checked against: never crept past
    assert decide(standing_in_the_area(0.8, waiting=60.0)).action is MetaAction.STOP
    assert decide(standing_in_the_area(3.2, waiting=60.0, manoeuvre="left")).action is MetaAction.STOP
