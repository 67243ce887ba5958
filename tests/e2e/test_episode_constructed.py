"""Closed-loop episodes on real SUMO: each constructed hazard produces exactly the expected infractions."""

import pytest

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.schemas import EndReason
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

pytestmark = pytest.mark.sumo


def drive(cfg, agent, **settings):
    s = Settings(**settings)
    return run_episode(load_case(cfg), make_agent(agent, s), s, seed=1).result


@pytest.mark.parametrize(
    "case, infractions, ds",
    [
        ("clean", [], 100.0),
        ("rear_end", [("collision_vehicle", "lead")], 60.0),
        ("pedestrian", [("collision_pedestrian", "ped")], 50.0),
        ("red_light", [("red_light", None)], 70.0),
        ("stop_sign", [("stop_sign", None)], 80.0),
    ],
)
def test_always_ac_gets_exactly_the_expected_infractions(constructed_cases, case, infractions, ds):
    r = drive(constructed_cases[case], "always-ac")
    assert [(i.type.value, i.other_id) for i in r.infractions] == infractions
    assert r.end_reason is EndReason.COMPLETED
    assert r.rc == 100.0
    assert r.ds == pytest.approx(ds)
    assert r.decisions > 0 and r.route_length_m > 350


@pytest.mark.parametrize("case", ["clean", "pedestrian", "stop_sign", "signalized"])
def test_sumo_expert_drives_them_cleanly(constructed_cases, case):
    r = drive(constructed_cases[case], "sumo")
    assert r.infractions == []
    assert r.ds == 100.0


def test_blocked_agent_ends_with_frozen_route_completion(constructed_cases):
    r = drive(constructed_cases["clean"], "idle", scoring={"blocked_time_s": 20.0})
    assert r.end_reason is EndReason.BLOCKED
    assert r.infractions == []
    assert r.rc < 5.0 and r.ds == pytest.approx(r.rc)
    assert 19.9 <= r.sim_time_s <= 21.0


def test_a_teleported_ego_ends_where_it_stood(constructed_cases):
    """Past SUMO's --time-to-teleport the standing ego is jumped ahead along its route: counted as driven, an
    ego idling at its start (or at a red light) would complete the route, or run the light, without moving."""
    r = drive(constructed_cases["clean"], "idle", scoring={"blocked_time_s": 100000.0}, time_to_teleport_s=30.0)
    assert r.end_reason is EndReason.EGO_LOST
    assert r.infractions == [] and r.rc < 5.0
    assert 29.0 <= r.sim_time_s <= 32.0


def test_expert_behind_a_standing_car_is_blocked_not_crashed(constructed_cases):
    r = drive(constructed_cases["rear_end"], "sumo", scoring={"blocked_time_s": 30.0})
    assert r.end_reason is EndReason.BLOCKED and r.infractions == []
    assert 20.0 < r.rc < 40.0


def test_decision_rate_follows_settings(constructed_cases):
    two_hz = drive(constructed_cases["clean"], "always-ac")
    five_hz = drive(constructed_cases["clean"], "always-ac", decision_hz=5.0)
    assert five_hz.decisions == pytest.approx(two_hz.decisions * 2.5, rel=0.1)
