"""Reflection without the queue: the 1 Hz history, the event an accident produces, hindsight corrections."""

import pytest
from events import event, hist

from leapad_service.agents.registry import make_agent
from leapad_service.config import MemorySettings, RulesSettings, Settings
from leapad_service.learning.reflection import correction_samples, hindsight
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.schemas import Frame, InfractionType, MetaAction, SampleSource
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode
from leapad_service.sim.history import HistoryQueue


def frame(t, speed=8.0, progress=0.0, action=MetaAction.IDLE):
    return Frame(time=t, speed=speed, target_speed=speed, progress_m=progress, action=action, latency_ms=0.1,
                 scene="Critical objects:\n- none", caption="no critical objects", reasoning="clear")


def test_history_keeps_ten_frames_at_one_hertz():
    q = HistoryQueue()
    for i in range(40):  # decisions at 2 Hz
        q.offer(frame(i * 0.5))
    times = [f.time for f in q.snapshot()]
    assert times == [float(t) for t in range(10, 20)]
    q.offer(Frame(time=30.0, speed=1, target_speed=1, progress_m=0, action=MetaAction.AC, latency_ms=0.1))
    assert len(q.snapshot()) == 10 and q.snapshot()[-1].time == 19.0  # no scene: nothing to reflect on


def test_hindsight_finds_the_latest_avoidable_frame():
    cfg = RulesSettings()
    frames = hist([(8.0, 100.0 - 8.0 * (9 - i)) for i in range(10)])  # 8 m/s straight into the event
    corr = hindsight(event(frames), cfg)
    assert corr and corr[0].key_frame and all(c.decision is MetaAction.STOP for c in corr)
    key = corr[0].frame
    needed = 8.0 * (0.5 + cfg.reaction_s) + 64 / (2 * cfg.max_decel)
    assert 100.0 - key.progress_m > needed >= 100.0 - key.progress_m - 8.0  # the latest one that had room
    assert [c.frame.time for c in corr] == [f.time for f in frames if f.time >= key.time]
    assert "went wrong" in corr[0].reasoning and "collision with lead" in corr[0].reasoning
    assert hindsight(event(hist([(8.0, 99.0)])), cfg) == []  # nothing could have avoided it


def test_an_accident_yields_one_event_with_its_history_and_idempotent_corrections(constructed_cases, tmp_path):
    # An Analytic Process with a 6 m sensor range sees the standing car too late: a real rear-end.
    settings = Settings(perception={"range_m": 6.0}, scoring={"blocked_time_s": 20.0})
    out = run_episode(load_case(constructed_cases["rear_end"]), make_agent("analytic", settings), settings, seed=1)
    assert [i.type for i in out.result.infractions] == [InfractionType.COLLISION_VEHICLE]
    assert len(out.events) == 1
    ev = out.events[0]
    assert ev.infraction.other_id == "lead" and len(ev.history) == 10
    times = [f.time for f in ev.history]
    assert all(b - a == pytest.approx(1.0) for a, b in zip(times, times[1:]))
    assert times[-1] <= ev.infraction.time and all(f.scene_text.startswith("Critical objects:") for f in ev.history)
    corrections = hindsight(ev, settings.analytic.rules)
    assert corrections and corrections[0].key_frame
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / 'b.db'}"))
    samples = correction_samples(ev, corrections, job_id="job-1")
    bank.add(samples)
    bank.add(correction_samples(ev, corrections, job_id="job-1"))  # the job ran again: nothing new
    stored = list(bank.iter_samples(SampleFilter(source=SampleSource.REFLECTION)))
    assert len(stored) == len(corrections)
    assert stored[0].corrects_time == corrections[0].frame.time and stored[0].job_id == "job-1"
    assert stored[0].event["type"] == "collision_vehicle" and stored[0].event["key_frame"] is True
