"""Junction conflicts from the lane topology (sim.conflicts), on a hand-made lane table."""

from leapad_service.schemas import LaneKind, ObjectCategory, PerceivedObject
from leapad_service.sim.conflicts import topology_foes


class Lanes:
    """Two U-turns from neighbouring lanes, each in two parts, onto the same lane; SUMO lists no foes."""

    nxt = {":j_2_0": ":j_4_0", ":j_4_0": "out_0", ":j_2_1": ":j_5_0", ":j_5_0": "out_0", ":j_9_0": "other_0"}
    foes: dict[str, frozenset[str]] = {}

    def length(self, lane):
        return 6.0

    def kind(self, lane):
        return LaneKind.ROAD

    def next_lane(self, lane):
        return self.nxt[lane]

    def exit_lane(self, lane):
        while lane.startswith(":"):
            lane = self.nxt[lane]
        return lane

    def chain(self, via):
        parts = []
        while via.startswith(":"):
            parts.append(via)
            via = self.nxt[via]
        return tuple(parts)

    def internal_foes(self, lane):
        return self.foes.get(lane, frozenset())

    def crossing_point(self, a, b):
        return None


def car(lane):
    return PerceivedObject(id="c", category=ObjectCategory.CAR, x=0.0, y=0.0, angle=0.0, speed=3.0, lane_id=lane)


def test_links_joining_the_same_lane_merge_even_without_sumo_foes():
    ego_parts = [(":j_2_0", 10.0, "M"), (":j_4_0", 16.0, "M")]
    [foe] = topology_foes([(car(":j_2_1"), 1.0)], ego_parts, Lanes(), reach=50.0)
    assert foe.merge and foe.foe_lane == ":j_5_0" and foe.ego_lane == ":j_4_0"
    assert foe.ego_distance == 16.0 + 6.0 - 2.0  # where the last parts join the lane, less half an area
    assert foe.foe_distance == 5.0 + 6.0 - 2.0 and foe.foe_link == ""  # inside its junction already


def test_a_link_onto_another_lane_is_no_conflict_without_sumo_foes():
    assert topology_foes([(car(":j_9_0"), 1.0)], [(":j_2_0", 10.0, "M"), (":j_4_0", 16.0, "M")], Lanes(), 50.0) == []


class CrossedLanes(Lanes):
    """The same table, but the other link's centre line is drawn across the ego's first part, 4 m into it."""

    def crossing_point(self, a, b):
        return (4.0, 3.0) if {a, b} == {":j_2_0", ":j_9_0"} else None


def test_a_link_drawn_across_the_path_is_a_conflict_without_sumo_foes():
    [foe] = topology_foes([(car(":j_9_0"), 1.0)], [(":j_2_0", 10.0, "M"), (":j_4_0", 16.0, "M")], CrossedLanes(), 50.0)
    assert not foe.merge and foe.ego_lane == ":j_2_0" and foe.foe_lane == ":j_9_0"
    assert foe.ego_distance == 10.0 + 4.0 - 2.0 and foe.foe_distance == -1.0 + 3.0 - 2.0
