"""The executor's lane change on a two-way lane (SUMO bidi edges), on a built network: SUMO's own neighbour
query does not report the oncoming car in the shared lane, so the world refuses the change itself while
that car would meet the ego within the closing horizon."""

import constructed  # the test helper module next to conftest.py
import libsumo
import pytest
import realworld_cuts  # the test helper module next to conftest.py

from leapad_service.config import Settings
from leapad_service.sim.case import load_case
from leapad_service.sim.world import SumoWorld

pytestmark = pytest.mark.sumo


def _ask_left(tmp_path, oncoming_pos, oncoming_speed=0.0) -> tuple[bool, bool]:
    """(whether SUMO alone would let the ego change left now, whether the world asked for it)."""
    world = SumoWorld(Settings())
    world.start(load_case(constructed.two_way_road(tmp_path, oncoming_pos, oncoming_speed)), seed=1)
    try:
        world.wait_for_ego()
        world.take_control(native=False)
        world.step()
        assert world.ego_present()
        assert libsumo.lane.getBidiLane("AB_1") == "BA_0"  # the network is what the test is about
        return libsumo.vehicle.couldChangeLane("ego", 1), world.change_lane(1)
    finally:
        libsumo.close()


def test_an_oncoming_car_inside_the_closing_horizon_blocks_the_change_sumo_would_allow(tmp_path):
    # about 50 m ahead, closing at 5 + 10 m/s: they meet in about 3.3 s, inside the 4 s horizon
    sumo_allows, asked = _ask_left(tmp_path, oncoming_pos=200, oncoming_speed=10)
    assert sumo_allows and not asked


@pytest.mark.parametrize("pos, speed", [
    (None, 0.0),    # nobody in the shared lane
    (180, 10.0),    # about 70 m ahead at the same closing speed: 4.7 s away
    (200, 0.0),     # standing about 50 m ahead: the ego at 5 m/s needs 10 s to reach it
    (270, 0.0),     # already behind the ego
])
def test_the_change_is_asked_for_when_no_oncoming_car_is_close(tmp_path, pos, speed):
    sumo_allows, asked = _ask_left(tmp_path, pos, speed)
    assert sumo_allows and asked


def test_an_oncoming_car_past_the_junction_in_the_shared_lane_blocks_the_change_back_into_it(tmp_path):
    """On a real street whose directions share the inner lane: the lanes ahead are measured once each (SUMO's
    lane continuation starts with the lane itself; counted twice, the car seemed a lane's length farther
    away, and the ego changed back into the shared lane in front of it)."""
    world = SumoWorld(Settings())
    world.start(load_case(realworld_cuts.shared_lane_return(tmp_path)), seed=1)
    try:
        world.wait_for_ego()
        world.take_control(native=False)
        world.step()
        assert world.ego_present() and "oncoming" in libsumo.vehicle.getIDList()
        assert libsumo.lane.getBidiLane(libsumo.vehicle.getLaneID("oncoming"))  # it drives in the shared lane
        assert libsumo.vehicle.couldChangeLane("ego", 1) and not world.change_lane(1)
    finally:
        libsumo.close()
