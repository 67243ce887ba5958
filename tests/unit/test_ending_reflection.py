"""Reflection on every failure: an episode that ended blocked teaches where its wait was a deadlock (the road
user it waited for was itself waiting and never entered the conflict area), and nothing where the future says
the wait was needed."""

from leapad_service.config import RulesSettings
from leapad_service.learning.reflection import correction_samples, hindsight, reflection_message
from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    EgoState,
    EndReason,
    Frame,
    LaneRelation,
    MetaAction,
    Motion,
    ObjectCategory,
    PathRelation,
    SceneDescription,
)
from leapad_service.sim.history import ReflectionEvent, ending_event

RULES = RulesSettings()


def merging_car(speed=0.0, other_distance=3.0):
    conflict = Conflict(kind=ConflictKind.MERGE, ego_distance=2.0, ego_exit=8.0, other_distance=other_distance,
                        other_exit=other_distance + 6.0)
    return CriticalObject(id="m1", category=ObjectCategory.CAR, lane=LaneRelation.RIGHT, distance=6.0,
                          motion=Motion.STOPPED if speed == 0 else Motion.APPROACHING, speed=speed,
                          path=PathRelation.MERGING, conflict=conflict)


def frame(t, speed, objects, action=MetaAction.STOP, progress=50.0):
    scene = SceneDescription(ego=EgoState(speed=speed, target_speed=speed), objects=objects,
                             text=f"scene at {t}", caption="car, right lane, 5-10m")
    return Frame(time=t, speed=speed, target_speed=speed, progress_m=progress, action=action, latency_ms=1.0,
                 scene=scene.text, scene_data=scene, caption=scene.caption, reasoning="waiting for m1")


def blocked_drive(car=merging_car):
    """Approach at 5 m/s, then 180 s standing beside a car that also stands (by default)."""
    frames = [frame(t * 0.5, 5.0, [], MetaAction.IDLE, progress=t * 2.5) for t in range(10)]
    frames += [frame(5.0 + t * 0.5, 0.0, [car()], progress=25.0) for t in range(360)]
    return ending_event(frames, EndReason.BLOCKED, case="c.sumocfg", case_id="c", case_hash="h", standing_speed=1.0)


def test_a_blocked_ending_is_an_event_with_the_wait_and_the_future():
    event = blocked_drive()
    assert event.ending is EndReason.BLOCKED and event.infraction is None
    assert len(event.history) == 10 and event.history[0].speed == 5.0  # from the last moving frame on
    assert event.waited_s > 170
    (fut,) = event.future[event.history[1].time]
    assert fut.id == "m1" and fut.max_speed == 0.0 and not fut.entered and fut.seen_s > 170
    again = ReflectionEvent.model_validate_json(event.model_dump_json())  # as a queued job carries it
    assert again.future == event.future and again.key == event.key and "agent_blocked" in event.key


def test_a_deadlock_wait_is_corrected_to_proceed_with_the_evidence():
    corrections = hindsight(blocked_drive(), RULES)
    assert 1 <= len(corrections) <= 3 and all(c.decision is MetaAction.AC for c in corrections)
    assert corrections[0].key_frame and not any(c.key_frame for c in corrections[1:])
    assert corrections[0].frame.speed == 0.0
    assert "never entered the conflict area" in corrections[0].reasoning
    assert "were waiting for me" in corrections[0].reasoning and "proceeding was safe" in corrections[0].reasoning
    (sample, *_) = correction_samples(blocked_drive(), corrections, "job1")
    assert sample.event["ending"] == "agent_blocked" and sample.event["key_frame"] is True


def test_no_correction_where_the_awaited_road_user_moved_through_or_a_light_held_the_ego():
    moving = hindsight(blocked_drive(lambda: merging_car(speed=4.0, other_distance=-1.0)), RULES)
    assert moving == []
    red = CriticalObject(id="tl", category=ObjectCategory.TRAFFIC_LIGHT, lane=LaneRelation.EGO_LANE, distance=3.0,
                         motion=Motion.STOPPED, state="red")
    frames = [frame(5.0 + t * 0.5, 0.0, [merging_car(), red], progress=25.0) for t in range(360)]
    event = ending_event(frames, EndReason.BLOCKED, case="c", case_id="c", case_hash="h", standing_speed=1.0)
    assert hindsight(event, RULES) == []


def test_the_llm_reflection_gets_the_same_evidence():
    text = reflection_message(blocked_drive())
    assert "ended without arriving (agent_blocked)" in text
    assert "m1 stayed in view" in text and "never entered the conflict area" in text


def test_an_event_is_an_infraction_or_an_ending():
    import pytest
    from pydantic import ValidationError

    with pytest.raises(ValidationError, match="exactly one"):
        ReflectionEvent(case="c", progress_m=0.0, history=[])


def test_waiting_with_nobody_to_wait_for_is_corrected_where_the_rules_go():
    sign = CriticalObject(id="stop@x", category=ObjectCategory.STOP_SIGN, lane=LaneRelation.EGO_LANE, distance=1.5,
                          gap=1.5, motion=Motion.STOPPED, state="stopped")
    frames = [frame(5.0 + t * 0.5, 0.0, [sign], MetaAction.DC, progress=25.0) for t in range(360)]
    event = ending_event(frames, EndReason.BLOCKED, case="c", case_id="c", case_hash="h", standing_speed=1.0)
    (first, *_) = hindsight(event, RULES)
    assert first.decision is MetaAction.AC and "no road user's path met mine" in first.reasoning
