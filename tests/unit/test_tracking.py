"""The tracker that coasts a road user the detector missed: one missed frame must not empty the lane ahead."""

import pytest
from scenes import EGO_LEN, ego, obj

from leapad_service.config import PerceptionSettings, RulesSettings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.perception.scene import SceneBuilder
from leapad_service.schemas import JunctionFoe, MetaAction, Observation, Perception, RouteContext
from leapad_service.sim.tracking import DetectionTracker


def frame(*objects, foes=()):
    return Perception(objects=list(objects), route=RouteContext(future_lanes=["f_0"]), ego_length=EGO_LEN,
                      junction_foes=list(foes))


def moved_ego(progress, speed=2.0):
    e = ego(speed)
    e.x, e.progress_m = progress, progress
    return e


def test_a_stopped_leader_missed_for_one_frame_is_still_stopped_for_after_the_miss():
    # the noise runs' collisions: the leader is missed once, the lane looks empty, the ego accelerates into it
    leader = obj("c", 9.0, lane="e_0", speed=0.0)
    tracker = DetectionTracker(coast_s=1.0, range_m=70.0)
    tracker.update(frame(leader), moved_ego(0.0), time=10.0)
    missed = tracker.update(frame(), moved_ego(1.0), time=10.5)
    assert [o.id for o in missed.objects] == ["c"]
    assert missed.objects[0].x == pytest.approx(leader.x)
    assert missed.objects[0].route_distance == pytest.approx(leader.route_distance - 1.0)
    scene = SceneBuilder(PerceptionSettings()).describe(Observation(time=10.5, step=0, ego=moved_ego(1.0),
                                                                    perception=missed))
    assert RuleReasoner(RulesSettings(), v_max=8.3).decide(scene).action is MetaAction.STOP
    without = SceneBuilder(PerceptionSettings()).describe(Observation(time=10.5, step=0, ego=moved_ego(1.0),
                                                                      perception=frame()))
    assert RuleReasoner(RulesSettings(), v_max=8.3).decide(without).action is MetaAction.AC


def test_a_moving_object_is_carried_on_along_its_heading_with_its_junction_conflict():
    mover = obj("m", 20.0, lane="e_0", speed=4.0)  # heading east like the ego
    foe = JunctionFoe(foe_id="m", ego_lane=":J_0_0", foe_lane=":J_1_0", ego_distance=30.0, ego_exit=34.0,
                      foe_distance=10.0, foe_exit=14.0, ego_yields=True, foe_yields=False)
    tracker = DetectionTracker(coast_s=1.0, range_m=70.0)
    tracker.update(frame(mover, foes=[foe]), moved_ego(0.0), time=0.0)
    coasted = tracker.update(frame(), moved_ego(3.0), time=0.5)
    (o,), (f,) = coasted.objects, coasted.junction_foes
    assert o.x == pytest.approx(mover.x + 2.0) and o.y == pytest.approx(mover.y)
    assert o.route_distance == pytest.approx(mover.route_distance + 2.0 - 3.0)
    assert (f.foe_distance, f.foe_exit) == pytest.approx((8.0, 12.0))
    assert (f.ego_distance, f.ego_exit) == pytest.approx((27.0, 31.0))


def test_coasting_ends_after_its_time_or_outside_the_sensor_range_and_a_new_detection_wins():
    tracker = DetectionTracker(coast_s=1.0, range_m=70.0)
    tracker.update(frame(obj("c", 9.0, lane="e_0", speed=0.0)), moved_ego(0.0), time=0.0)
    assert len(tracker.update(frame(), moved_ego(0.0), time=1.0).objects) == 1
    assert tracker.update(frame(), moved_ego(0.0), time=1.5).objects == []
    tracker = DetectionTracker(coast_s=1.0, range_m=70.0)
    tracker.update(frame(obj("far", 68.0, lane="e_0", speed=10.0)), moved_ego(0.0), time=0.0)
    assert tracker.update(frame(), moved_ego(0.0), time=0.5).objects == []  # 73 m away now: it left the range
    tracker = DetectionTracker(coast_s=1.0, range_m=70.0)
    tracker.update(frame(obj("c", 9.0, lane="e_0", speed=0.0)), moved_ego(0.0), time=0.0)
    seen_again = obj("c", 12.0, lane="e_0", speed=1.0)
    assert tracker.update(frame(seen_again), moved_ego(0.0), time=0.5).objects == [seen_again]


def test_coasting_off_passes_the_frame_through():
    tracker = DetectionTracker(coast_s=0.0, range_m=70.0)
    tracker.update(frame(obj("c", 9.0, lane="e_0", speed=0.0)), moved_ego(0.0), time=0.0)
    empty = frame()
    assert tracker.update(empty, moved_ego(0.0), time=0.5) is empty
