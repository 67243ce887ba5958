"""A lane's heading at a lane position, as the sensors read it to tell a vehicle heading against its lane."""

from leapad_service.sim.lanes import LaneCache


def test_heading_at_a_lane_position_follows_the_segment_it_falls_on_scaled_to_the_lane_length():
    lanes = LaneCache()
    # east 10 m, north 10 m, west 10 m; SUMO's length 60 m (twice the drawn 30 m) scales the positions
    lanes._shape["l"] = ((0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0))
    lanes._length["l"] = 60.0
    assert [round(lanes.angle_at("l", p)) for p in (0.0, 19.0, 21.0, 39.0, 41.0, 60.0, 75.0, -1.0)] == \
        [90, 90, 0, 0, 270, 270, 270, 90]
