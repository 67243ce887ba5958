"""The teacher (the Analytic Process, rules backend) without deadlocks, closed loop on real geometry: each
failure kind on a junction or road cut from a development network, where SUMO's own driver completes the
route. Before the deadlock rules, the teacher stood at its green light while yielding cyclists took the merge
one after another, and stood face to face in a junction with oncoming cars in a lane both directions share
until the blocked limit."""

import pytest
import realworld_cuts  # the test helper module next to conftest.py

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.schemas import EndReason
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode

pytestmark = pytest.mark.sumo

SEED = 42


def drive(cfg, agent):
    s = Settings()
    return run_episode(load_case(cfg), make_agent(agent, s), s, seed=SEED)


def longest_wait_on_green(frames, after: float) -> float:
    """The longest time the ego stood before its junction with its own link green with priority (G) [s]."""
    longest = run = 0.0
    for prev, frame in zip(frames, frames[1:]):
        route = frame.scene_data.route
        standing = frame.speed < 0.1 and not route.in_junction and route.link_state == "G"
        run = run + (frame.time - prev.time) if standing and frame.time > after else 0.0
        longest = max(longest, run)
    return longest


def test_a_stream_of_yielding_cyclists_merging_after_a_green_junction_does_not_hold_the_teacher(tmp_path):
    cfg = realworld_cuts.green_merge_stream(tmp_path)
    expert = drive(cfg, "sumo").result
    assert expert.end_reason is EndReason.COMPLETED and expert.infractions == []
    out = drive(cfg, "analytic")
    r = out.result
    assert r.end_reason is EndReason.COMPLETED and r.infractions == [] and r.ds == 100.0
    # the cyclists' link must give way to the ego's: only those already inside the junction go first
    assert longest_wait_on_green(out.frames, realworld_cuts.GREEN_AT) <= 3.0
    assert r.sim_time_s <= expert.sim_time_s + 10.0


def test_oncoming_cars_in_a_shared_lane_do_not_hold_the_teacher_face_to_face(tmp_path):
    cfg = realworld_cuts.shared_lane_standoff(tmp_path)
    expert = drive(cfg, "sumo").result
    assert expert.end_reason is EndReason.COMPLETED and expert.infractions == []
    out = drive(cfg, "analytic")
    r = out.result
    assert r.end_reason is EndReason.COMPLETED and r.infractions == [] and r.ds == 100.0
    # it left the shared lane for its own lane beside it, and said why
    assert any(f.action.value == "LCR" and "comes towards me in my lane" in f.reasoning for f in out.frames)
    assert r.sim_time_s <= expert.sim_time_s + 20.0
