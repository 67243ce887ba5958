"""Efficiency and comfort on built motion series whose values are known: braking at a constant rate, a jerk step,
a circle at constant speed, route-completion milestones; and the measures against the expert."""

import math

import pytest

from leapad_service.evaluation.metrics import km_driven, speed_vs_expert, success, time_lost
from leapad_service.schemas import CaseResult, CaseStatus, EndReason, Infraction, InfractionType, MotionMetrics
from leapad_service.sim.motion import HARD_BRAKE, MotionRecorder, motion_metrics

DT = 0.1


def _series(speeds, angles=None):
    rec = MotionRecorder(start_time=10.0)
    for i, v in enumerate(speeds):
        rec.add(10.0 + (i + 1) * DT, v, 90.0 if angles is None else angles[i])
    return rec


def _metrics(rec, distance=100.0, duration=20.0, limit=10.0):
    return motion_metrics(rec, distance_m=distance, duration_s=duration, speed_limit=limit)


def test_mean_speed_is_distance_over_time_and_its_ratio_to_the_limit():
    m = _metrics(_series([5.0] * 30), distance=100.0, duration=20.0, limit=12.5)
    assert (m.mean_speed, m.speed_limit, m.speed_limit_ratio) == (5.0, 12.5, 0.4)
    assert _metrics(_series([0.0] * 5), distance=0.0, duration=0.0).mean_speed == 0.0


def test_braking_at_a_constant_rate_is_one_hard_brake_at_that_deceleration():
    # 10 m/s down to 0 at 5 m/s^2 (2 s), cruising before and standing after
    speeds = [10.0] * 10 + [10.0 - 5.0 * DT * k for k in range(1, 21)] + [0.0] * 10
    m = _metrics(_series(speeds))
    assert m.decel_max == pytest.approx(5.0)
    assert m.hard_brakes == 1
    # two separate hard stops are two events; braking at the threshold is none
    twice = speeds + [2.0 * k for k in range(1, 6)] + [10.0 - 5.0 * DT * k for k in range(1, 21)]
    assert _metrics(_series(twice)).hard_brakes == 2
    gentle = [10.0 - HARD_BRAKE * DT * k for k in range(1, 21)]
    assert _metrics(_series(gentle)).hard_brakes == 0


def test_jerk_is_the_change_of_acceleration_per_second():
    # acceleration steps from 0 to 2 m/s^2 once: one jerk of 2 / 0.1 = 20 m/s^3 among n - 2 values
    speeds = [5.0] * 10 + [5.0 + 2.0 * DT * k for k in range(1, 11)]
    m = _metrics(_series(speeds))
    assert m.jerk_max == pytest.approx(20.0)
    jerks = len(speeds) - 2
    assert m.jerk_rms == pytest.approx(math.sqrt(20.0**2 / jerks), rel=1e-3)
    assert _metrics(_series([3.0] * 20)).jerk_rms == 0.0


def test_lateral_acceleration_on_a_circle_is_speed_squared_over_radius():
    # 5 m/s around a 10 m radius: yaw rate 0.5 rad/s, 2.5 m/s^2; SUMO's heading grows clockwise
    steps = 80
    angles = [(math.degrees(0.5 * DT * k)) % 360.0 for k in range(steps)]  # wraps past 360 after 12.6 s: not here
    m = _metrics(_series([5.0] * steps, angles))
    assert m.lat_acc_max == pytest.approx(2.5, abs=1e-4)  # the record keeps 4 decimals
    straight = _metrics(_series([5.0] * steps))
    assert straight.lat_acc_max == 0.0


def test_a_heading_through_north_does_not_read_as_a_turn():
    angles = [(359.0 + 0.2 * k) % 360.0 for k in range(40)]  # 2 deg/s through 0
    m = _metrics(_series([5.0] * 40, angles))
    assert m.lat_acc_max == pytest.approx(5.0 * math.radians(2.0), abs=1e-4)


def test_milestones_time_each_five_percent_of_route_completion():
    rec = MotionRecorder(start_time=100.0)
    rec.reached(101.0, 4.0)
    rec.reached(102.0, 12.0)  # passes 5 and 10 at once
    rec.reached(150.0, 100.0)
    assert rec.milestones[:2] == [2.0, 2.0] and rec.milestones[-1] == 50.0 and len(rec.milestones) == 20
    rec.reached(160.0, 100.0)
    assert len(rec.milestones) == 20


def _record(ds=100.0, rc=100.0, end=EndReason.COMPLETED, infractions=(), speed=5.0, milestones=(), length=1000.0):
    return CaseResult(case="c", case_id="c", agent="x", seed=1, status=CaseStatus.SCORED, end_reason=end, ds=ds,
                      rc=rc, infractions=list(infractions), route_length_m=length,
                      motion=MotionMetrics(mean_speed=speed, milestones_s=list(milestones)))


def test_success_is_a_completed_route_without_infraction():
    red = Infraction(type=InfractionType.RED_LIGHT, time=3.0, penalty=0.7)
    assert success(_record())
    assert not success(_record(ds=70.0, infractions=[red]))
    assert not success(_record(rc=40.0, ds=40.0, end=EndReason.BLOCKED))


def test_time_lost_is_at_the_furthest_milestone_both_reached():
    expert = _record(milestones=[2.0 * k for k in range(1, 21)])  # 40 s for the route
    ego = _record(milestones=[3.0 * k for k in range(1, 21)])  # 60 s
    assert time_lost(ego, expert) == (20.0, 100.0)
    stuck = _record(rc=50.0, milestones=[3.0 * k for k in range(1, 11)])
    assert time_lost(stuck, expert) == (10.0, 50.0)  # 30 s against the expert's 20 s to half the route
    assert time_lost(_record(), expert) is None
    assert speed_vs_expert(_record(speed=4.0), _record(speed=8.0)) == 0.5
    assert speed_vs_expert(_record(), _record(speed=0.0)) is None
    assert km_driven(_record(rc=50.0, length=2000.0)) == 1.0
