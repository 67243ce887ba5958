"""The rules backend without deadlocks: who yields at a merge follows SUMO's junction model, a face-to-face
standoff in a lane both directions share ends by a lane change or is not started inside a junction, and a wait
for a road user that waits for the ego ends with a checked creep whose reason the reasoning records."""

import pytest
from scenes import describe, obj

from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.bounds import Bound, Kinematics
from leapad_service.decision.analytic.deadlock import RELEASED, release
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.schemas import JunctionFoe, MetaAction, PerceivedLight, RouteContext


def decide(scene):
    return RuleReasoner(RulesSettings(), v_max=8.3, stop_zone_m=4.0).decide(scene)


def oncoming(distance, speed=7.7, ego_speed=8.0, **route):
    """A car coming towards the ego in the ego's own lane (a lane both directions share), ``distance`` from
    its centre: the gap is ``distance`` - 4.5 m."""
    car = obj("o", distance, lane="e_0", angle=270.0, speed=speed)
    return describe(car, route=RouteContext(future_lanes=["f_0"], **route), speed=ego_speed)


def test_inside_a_junction_the_ego_clears_it_before_stopping_for_an_oncoming_car_where_the_gap_allows():
    # gap 45.5 m: both stop within it (the car's 7.7 m/s take 15.1 m, the gap kept 3.5 m) with the ego out
    d = decide(oncoming(50.0, in_junction=True, junction_exit=10.0))
    assert d.action is not MetaAction.STOP and "clear the junction 10.0 m ahead" in d.reasoning
    # too little room to get out first: stop where it is
    close = decide(oncoming(25.0, in_junction=True, junction_exit=10.0))
    assert close.action is MetaAction.STOP and "stop and let it stop or pass" in close.reasoning
    # outside a junction there is nothing to clear: stop at once, as before
    assert decide(oncoming(50.0)).action is MetaAction.STOP


def test_an_oncoming_car_in_the_ego_lane_is_left_to_the_free_lane_beside_at_once_while_the_ego_can_still_stop():
    d = decide(oncoming(50.0, lanes_right=1, junction_distance=80.0))
    assert d.action is MetaAction.LCR and "comes towards me in my lane" in d.reasoning and d.objects == ["o"]
    # too close to change at 8 m/s and still stop should the change not happen: stop first
    assert decide(oncoming(25.0, lanes_right=1, junction_distance=80.0)).action is MetaAction.STOP
    standing_ego = decide(oncoming(25.0, ego_speed=0.0, lanes_right=1, junction_distance=80.0))
    assert standing_ego.action is MetaAction.LCR
    # no lane beside, or inside a junction (SUMO changes no lanes there): no change
    assert decide(oncoming(50.0, junction_distance=80.0)).action is MetaAction.STOP
    inside = decide(oncoming(50.0, lanes_right=1, in_junction=True, junction_exit=10.0))
    assert inside.action not in (MetaAction.LCR, MetaAction.LCL)


def test_a_lane_change_past_an_oncoming_car_waits_for_a_red_light_that_stops_the_ego_too():
    car = obj("o", 50.0, lane="e_0", angle=270.0, speed=7.7)
    route = RouteContext(future_lanes=["f_0"], lanes_right=1, junction_distance=1.5)
    at_green = decide(describe(car, route=route, speed=0.0))
    assert at_green.action is MetaAction.LCR
    # standing at the stop line of a red light: the lane change would keep the ego rolling over it
    at_red = decide(describe(car, route=route, speed=0.0, lights=[PerceivedLight(id="tl", state="r", distance=1.5)]))
    assert at_red.action is MetaAction.STOP and "change to the right lane" not in at_red.reasoning


def alongside(foe_speed, waiting, ego_link="G", foe_link=""):
    """A car beside the ego merging into its lane 14 m ahead, 11 m from the merge itself (so alongside: its
    4.5 m do not fit in the 3 m between), with the ego standing at its line."""
    foe = JunctionFoe(foe_id="x", ego_lane=":J_0_0", foe_lane=":J_4_0", ego_distance=14.0, ego_exit=19.0,
                      foe_distance=11.0, foe_exit=16.0, ego_yields=False, foe_yields=False, merge=True,
                      ego_link=ego_link, foe_link=foe_link)
    car = obj("x", 6.0, lateral=3.2, speed=foe_speed, lane="n_0")
    route = RouteContext(junction_distance=1.0, link_state=ego_link, future_lanes=["f_0"])
    return describe(car, foes=[foe], route=route, speed=0.0, waiting=waiting)


def test_a_car_standing_alongside_before_a_merge_waits_for_the_ego_and_the_deadlock_rule_ends_the_wait():
    first = decide(alongside(foe_speed=0.0, waiting=2.0))
    assert first.action is MetaAction.STOP and "alongside and merging" in first.reasoning
    waited = decide(alongside(foe_speed=0.0, waiting=9.0))
    assert waited.action is MetaAction.AC
    assert f"{RELEASED}: it stands beside me before the merge" in waited.reasoning and "creep on" in waited.reasoning
    # one that moves is getting ahead: followed, never crept past
    moving = decide(alongside(foe_speed=2.0, waiting=9.0))
    assert RELEASED not in moving.reasoning


def test_a_vehicle_that_must_give_way_alongside_is_not_waited_for_at_all():
    # its link yields to the ego's (g against G) and it has not entered the junction: SUMO's driver waits
    d = decide(alongside(foe_speed=1.0, waiting=0.0, foe_link="g"))
    assert d.action is MetaAction.AC and "alongside" not in d.reasoning.split("Constraints")[1]


@pytest.mark.parametrize("bound, waiting, released", [
    (Bound(0.0, True, "r", waits_for_me="it waits"), 9.0, True),
    (Bound(0.0, True, "r", waits_for_me="it waits"), 7.0, False),  # not before the patience is used up
    (Bound(0.0, True, "r"), 60.0, False),  # a road user that does not wait for the ego
    (Bound(0.0, True, "r", waits_for_me="it waits", creep_room=2.0), 60.0, False),  # no room to creep into
    (Bound(0.0, False, "r", waits_for_me="it waits"), 60.0, False),  # a soft bound binds nothing
])
def test_the_deadlock_rule_creeps_only_after_the_patience_with_room_and_says_why(bound, waiting, released):
    cfg = RulesSettings()
    scene = describe(waiting=waiting, speed=0.0)
    out = release(bound, scene, Kinematics(cfg, 8.3))
    assert (out.speed == cfg.creep_speed and RELEASED in out.reason and "it waits" in out.reason) is released
    if not released:
        assert out == bound
