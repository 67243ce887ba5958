"""Road users in the ego's path off its lanes (sim.path_overlap), on hand-made paths."""

import pytest

from leapad_service.sim.path_overlap import PathLine, footprint, in_path

# SUMO headings: 0 north, 90 east; the path runs east from the ego's front at x = 0, then turns north at x = 30
BENT = PathLine([(((-5.0, 0.0), (30.0, 0.0)), -5.0), (((30.0, 0.0), (30.0, 40.0)), 30.0)], reach=60.0)


def test_the_path_is_measured_from_the_ego_front_round_its_bend():
    assert BENT.locate((10.0, 0.5)) == pytest.approx((10.0, 0.5, 90.0))
    along, lateral, heading = BENT.locate((30.4, 12.0))
    assert (along, lateral, heading) == pytest.approx((42.0, 0.4, 0.0))


def test_a_footprint_is_front_centre_and_rear_behind_the_front_bumper():
    points = footprint((10.0, 0.0), 90.0, 4.0)
    assert [p[0] for p in points] == pytest.approx([10.0, 8.0, 6.0]) and [p[1] for p in points] == pytest.approx([0.0] * 3)


def test_a_cyclist_stopped_across_the_path_is_found_at_its_nearest_part():
    # heading north across the path at x = 12: its front at y = 0.5, its rear at y = -1.1
    found = in_path(BENT, (12.0, 0.5), 0.0, 1.6, 0.65, 0.0, ego_half_width=0.9)
    assert found == pytest.approx((12.0, False))


def test_a_vehicle_standing_after_the_bend_facing_the_ego_is_oncoming():
    along, against = in_path(BENT, (30.5, 20.0), 180.0, 5.0, 1.8, 0.2, ego_half_width=0.9)
    assert against and along == pytest.approx(50.0)  # its front bumper, 20 m up the leg that starts 30 m ahead


@pytest.mark.parametrize(("front", "angle", "speed"), [
    ((12.0, 2.5), 90.0, 0.0),    # standing in the next lane: 2.5 m off the centre line, the half widths are 1.2 m
    ((12.0, 0.5), 90.0, 3.0),    # driving along the path: a leader is SUMO's to find on the path's lanes
    ((12.0, 0.5), 0.0, 3.0),     # crossing it: the junction rules judge it
    ((-1.0, 0.3), 90.0, 0.0),    # beside the ego, behind its front
    ((25.0, 0.5), 230.0, 4.6),   # coming towards the ego, but farther than the range of the close check
])
def test_clear_of_the_path_crossing_it_or_behind_is_not_in_it(front, angle, speed):
    assert in_path(BENT, front, angle, 1.6, 0.65, speed, ego_half_width=0.9) is None


def test_a_long_vehicle_finishing_its_turn_towards_the_ego_is_in_its_path_while_it_moves():
    # a 12 m bus, its front 8 m ahead and 0.7 m off the centre line, heading 140 deg off the path (south-west)
    along, against = in_path(BENT, (8.0, -0.7), 230.0, 12.0, 2.5, 4.6, ego_half_width=0.9)
    assert against and along == pytest.approx(8.0)


def test_the_path_ends_at_its_reach():
    short = PathLine([(((-5.0, 0.0), (30.0, 0.0)), -5.0), (((30.0, 0.0), (30.0, 40.0)), 30.0)], reach=20.0)
    assert short.along[-1] == 30.0  # the first vertex past the reach closes the last segment
    assert in_path(short, (30.5, 20.0), 180.0, 5.0, 1.8, 0.0, ego_half_width=0.9) is None
