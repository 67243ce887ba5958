"""The episode's parts that need no SUMO: the frame a decision leaves, one decision step (noise, tracker, timing,
history, fallback reports), how the ego left, the events infractions and failed endings leave, the counts."""

import logging
from pathlib import Path

import pytest
from observations import observation
from synthetic import sample

from leapad_service.config import PerceptionSettings, ScoringSettings
from leapad_service.schemas import (
    CaseSpec,
    CaseStatus,
    Decision,
    EndReason,
    Frame,
    Infraction,
    InfractionType,
    MetaAction,
    MotionMetrics,
)
from leapad_service.sim.episode_steps import (
    DecisionStep,
    EgoGone,
    case_result,
    decision_counts,
    ego_gone,
    ending_events,
    frame_record,
    infraction_events,
)
from leapad_service.sim.history import HistoryQueue
from leapad_service.sim.scoring import ScoreKeeper, StepFacts

SPEC = CaseSpec(path=Path("cases/x.sumocfg"), case_id="cases/x", case_hash="h", net_file=Path("n.net.xml"),
                route_files=[])
SCENE = sample(1, 0, 6.0, 2.0).scene


def facts(t=1.0, speed=4.0, progress=20.0):
    return StepFacts(time=t, speed=speed, lane_id="e_0", progress_m=progress)


class Scripted:
    """An agent that answers with the given decisions in turn and keeps what it was shown."""

    name = "scripted"
    native_driver = False
    perceives = True

    def __init__(self, *decisions):
        self.decisions = list(decisions)
        self.seen = []

    def reset(self, case):
        pass

    def decide(self, obs):
        self.seen.append(obs)
        return self.decisions.pop(0)

    def close(self):
        pass


def frame(t=0.0, speed=4.0, **kw):
    return Frame(time=t, speed=speed, target_speed=speed, progress_m=t, action=MetaAction.IDLE, latency_ms=1.0, **kw)


def test_a_frame_records_the_ego_as_it_was_asked_and_the_decision_with_its_scene():
    d = Decision(action=MetaAction.STOP, reasoning="why", objects=["car1x0"], memories=[4], backend="rules",
                 fallback="timeout", cache_hit=True, scene=SCENE, escalated=True, proposal=MetaAction.AC)
    f = frame_record(facts(2.5, 3.0, 40.0), 5.0, d, 1.234567)
    assert (f.time, f.speed, f.target_speed, f.progress_m, f.latency_ms) == (2.5, 3.0, 5.0, 40.0, 1.2346)
    assert (f.action, f.reasoning, f.objects, f.memories, f.backend) == (MetaAction.STOP, "why", ["car1x0"], [4], "rules")
    assert (f.fallback, f.cache_hit, f.escalated, f.proposal) == ("timeout", True, True, MetaAction.AC)
    assert f.scene == SCENE.text and f.caption == SCENE.caption and f.scene_data is SCENE
    bare = frame_record(facts(), 5.0, Decision(action=MetaAction.AC), 0.0)
    assert (bare.scene, bare.caption, bare.scene_data) == ("", "", None)


def test_a_decision_step_tracks_what_the_agent_sees_and_keeps_its_frames():
    agent = Scripted(Decision(action=MetaAction.AC, scene=SCENE), Decision(action=MetaAction.IDLE, scene=SCENE),
                     Decision(action=MetaAction.DC))
    step = DecisionStep(agent, PerceptionSettings(), seed=1)
    first = observation()
    assert step(first, facts(1.0), 6.0).action is MetaAction.AC
    gap = observation()
    gap.perception.objects = [o for o in gap.perception.objects if o.id != "lead"]  # the detector missed it
    step(gap, facts(1.5), 6.0)
    assert "lead" in {o.id for o in agent.seen[1].perception.objects}  # the tracker coasts it
    step(observation(), facts(2.0), 6.0)
    assert [f.action for f in step.frames] == [MetaAction.AC, MetaAction.IDLE, MetaAction.DC]
    assert [f.time for f in step.frames] == [1.0, 1.5, 2.0] and len(step.latencies) == 3
    assert [h.time for h in step.history.snapshot()] == [1.0]  # 1 Hz, and only frames that describe a scene


def test_noise_comes_before_the_tracker():
    agent = Scripted(Decision(action=MetaAction.AC))
    cfg = PerceptionSettings(noise={"enabled": True, "miss_rate": 1.0, "distance_std_m": 0, "speed_std": 0})
    DecisionStep(agent, cfg, seed=1)(observation(), facts(), 6.0)
    assert agent.seen[0].perception.objects == []


def test_only_an_episodes_first_fallback_is_a_warning(caplog):
    agent = Scripted(*(Decision(action=MetaAction.IDLE, fallback="no answer") for _ in range(3)))
    step = DecisionStep(agent, PerceptionSettings(), seed=1)
    with caplog.at_level(logging.DEBUG, logger="leapad_service.sim.episode"):
        for i in range(3):
            step(observation(), facts(float(i)), 6.0)
    levels = [r.levelno for r in caplog.records if r.getMessage().startswith("fallback at t=")]
    assert levels == [logging.WARNING, logging.DEBUG, logging.DEBUG] and step.fallbacks == 3


class World:
    def __init__(self, teleported=False, present=True, arrived=False):
        self.flags = {"ego_teleported": teleported, "ego_present": present, "ego_arrived": arrived}
        self.asked = []

    def __getattr__(self, name):
        return lambda: self.asked.append(name) or self.flags[name]


@pytest.mark.parametrize(("flags", "gone", "asked"), [
    ({}, None, ["ego_teleported", "ego_present"]),
    ({"teleported": True, "present": True}, EgoGone.TELEPORTED, ["ego_teleported"]),
    ({"present": False, "arrived": True}, EgoGone.ARRIVED, ["ego_teleported", "ego_present", "ego_arrived"]),
    ({"present": False}, EgoGone.LOST, ["ego_teleported", "ego_present", "ego_arrived"]),
])
def test_how_the_ego_left(flags, gone, asked):
    world = World(**flags)
    assert ego_gone(world) is gone and world.asked == asked


def crash(t=3.0):
    return Infraction(type=InfractionType.COLLISION_VEHICLE, time=t, penalty=0.6, other_id="car9")


def test_each_infraction_leaves_an_event_with_its_history_where_scenes_were_described():
    history = HistoryQueue()
    assert infraction_events(SPEC, [crash()], 30.0, history) == []  # nothing to reflect on
    history.offer(frame(1.0, scene="D", scene_data=SCENE))
    events = infraction_events(SPEC, [crash(3.0), crash(3.1)], 30.0, history)
    assert [e.infraction.time for e in events] == [3.0, 3.1]
    assert all(e.case_id == "cases/x" and e.progress_m == 30.0 and [h.time for h in e.history] == [1.0]
               for e in events)


def scorer(end=None, infractions=()):
    s = ScoreKeeper(cfg=ScoringSettings(), route_length_m=100.0, start_time=0.0, timeout_s=60.0)
    s.end_reason, s.infractions, s.rc = end, list(infractions), 40.0
    return s


def test_a_failure_without_an_infraction_leaves_its_wait_to_reflect_on():
    frames = [frame(t * 0.5, speed=0.0, scene="D", scene_data=SCENE) for t in range(6)]
    for end in (EndReason.BLOCKED, EndReason.TIMEOUT, EndReason.EGO_LOST):
        (event,) = ending_events(SPEC, frames, scorer(end))
        assert event.ending is end and event.case_id == "cases/x"
    assert ending_events(SPEC, frames, scorer(EndReason.BLOCKED, [crash()])) == []  # the crash's own event teaches
    assert ending_events(SPEC, frames, scorer(EndReason.COMPLETED)) == []
    assert ending_events(SPEC, [frame()], scorer(EndReason.BLOCKED)) == []  # no scene was described


def test_the_counts_of_an_episodes_decisions():
    frames = [frame(fallback="x"), frame(escalated=True, cache_hit=False), frame(cache_hit=True), frame()]
    c = decision_counts(frames, [1.0, 2.0, 3.0, 10.0])
    assert (c["decisions"], c["fallbacks"], c["escalations"], c["cache_lookups"], c["cache_hits"]) == (4, 1, 1, 2, 1)
    assert (c["decision_latency_ms_mean"], c["decision_latency_ms_p50"]) == (4.0, 2.5)
    assert c["decision_latency_ms_p99"] == pytest.approx(9.79)
    none = decision_counts([], [])
    assert none["decisions"] == 0 and none["decision_latency_ms_mean"] == none["decision_latency_ms_p99"] == 0.0


def test_the_result_carries_the_score_rounded_and_the_counts():
    s = scorer(EndReason.BLOCKED, [crash()])
    s.rc = 40.123456
    motion = MotionMetrics()
    r = case_result(SPEC, "scripted", 3, s, decision_counts([frame()], [1.0]), route_length_m=100.123,
                    sim_time_s=12.345, wall_time_s=0.12345, ssm=None, motion=motion)
    assert (r.status, r.end_reason, r.agent, r.seed, r.case, r.case_hash) == (
        CaseStatus.SCORED, EndReason.BLOCKED, "scripted", 3, str(SPEC.path), "h")
    assert (r.rc, r.ds, r.is_) == (40.1235, round(40.123456 * 0.6, 4), 60.0)
    assert (r.route_length_m, r.sim_time_s, r.wall_time_s, r.decisions) == (100.12, 12.35, 0.123, 1)
    assert r.infractions == [crash()] and r.motion == motion
