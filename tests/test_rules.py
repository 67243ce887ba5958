"""The rules backend of the Analytic Process on hand-built scenes."""

import pytest
from test_scene import describe, obj

from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.prompts import parse_reply
from leapad_service.decision.analytic.rules import RuleReasoner, format_reply
from leapad_service.schemas import LaneKind, MetaAction, ObjectCategory, PerceivedLight, PerceivedStopSign, RouteContext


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
    r = reasoner()
    sign = [PerceivedStopSign(id="stop@x", distance=3.0)]
    route = RouteContext(junction_distance=3.0, link_state="s")
    assert decide(describe(stops=sign, route=route, speed=3.0), r).action is MetaAction.STOP
    assert decide(describe(stops=sign, route=route, speed=0.05), r).action is MetaAction.AC  # stopped: go
    assert decide(describe(stops=sign, route=route, speed=1.0), r).action is MetaAction.AC  # remembered
    short = reasoner()  # stopped 9 m before the line: creep up instead of going
    far = [PerceivedStopSign(id="stop@x", distance=9.0)]
    assert decide(describe(stops=far, route=route, speed=0.0), short).action is MetaAction.AC
    near = [PerceivedStopSign(id="stop@x", distance=2.5)]
    assert decide(describe(stops=near, route=route, speed=3.0), short).action is MetaAction.STOP
    # stopped, but cross traffic with the right of way is arriving: keep waiting
    waiting = reasoner()
    decide(describe(stops=sign, route=route, speed=0.05), waiting)
    cross = obj("x", 20.0, lateral=18.0, angle=180.0, speed=10.0, lane="h_0")
    assert decide(describe(cross, stops=sign, route=route, speed=0.0), waiting).action is MetaAction.STOP


def test_stopped_leader_and_following():
    stop = decide(describe(obj("c", 10.0, lane="e_0", speed=0.0), speed=6.0))
    assert stop.action is MetaAction.STOP and stop.objects == ["c"]
    follow = describe(obj("c", 45.0, lane="e_0", speed=8.0), speed=5.0)
    assert decide(follow).action is MetaAction.AC
    close = describe(obj("c", 12.0, lane="e_0", speed=6.0), speed=6.0)
    assert decide(close).action in (MetaAction.DC, MetaAction.STOP)  # 7.5 m gap < two seconds at 6 m/s


def test_pedestrian_on_crossing_ahead():
    ped = obj("p", 14.0, lateral=1.0, category=ObjectCategory.PEDESTRIAN, kind=LaneKind.CROSSING, speed=1.0,
              angle=0.0)
    d = decide(describe(ped, route=RouteContext(junction_distance=12.0), speed=6.0))
    assert d.action in (MetaAction.STOP, MetaAction.DC) and "pedestrian" in d.reasoning


def test_reasoning_round_trips_through_the_paper_format():
    d = decide(describe(obj("c", 10.0, lane="e_0", speed=0.0), speed=6.0))
    reasoning, action = parse_reply(format_reply(d.reasoning, d.action))
    assert action is d.action and reasoning == d.reasoning.strip()
    assert d.backend == "rules"


@pytest.mark.parametrize("distance", [0.5, 2.0, 10.0, 50.0])
def test_stop_speed_is_consistent(distance):
    r = reasoner()
    v = r.stop_speed(distance)
    cfg = r.cfg
    assert v * cfg.reaction_s + v * v / (2 * cfg.comfort_decel) == pytest.approx(distance, rel=1e-6)

