"""Teacher relabelling (DAgger): the Analytic Process decides again on the scenes of a System I run."""

import pytest
from scenes import describe, obj

from leapad_service.config import MemorySettings, Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.evaluation.relabel import RelabelError, relabel_run
from leapad_service.evaluation.results import ResultsStore, RunHeader
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.memory.encoders import WordLlamaEncoder
from leapad_service.schemas import CaseResult, CaseStatus, Frame, MetaAction, PerceivedLight, SampleSource


def _frame(t, scene, action):
    return Frame(time=t, speed=scene.ego.speed, target_speed=scene.ego.target_speed, progress_m=t, action=action,
                 reasoning="student", latency_ms=0.1, scene=scene.text, scene_data=scene, caption=scene.caption,
                 backend="heuristic", model="net@seed0")


def _run(tmp_path, agent="heuristic"):
    """A recorded run: the student drove on at a red light 6 m ahead, then met an empty road."""
    red = describe(lights=[PerceivedLight(id="tl", state="r", distance=6.0)], speed=6.0)
    free = describe(speed=6.0)
    leader = describe(obj("c", 9.0, lane="e_0", speed=0.0), speed=6.0)
    frames = [_frame(1.0, red, MetaAction.IDLE), _frame(1.5, free, MetaAction.AC),
              _frame(2.0, leader, MetaAction.AC), _frame(2.5, leader, MetaAction.AC)]
    result = CaseResult(case=str(tmp_path / "town" / "00.sumocfg"), case_id="town/00", case_hash="h" * 64,
                        agent=agent, seed=1, status=CaseStatus.SCORED, ds=40.0)
    store = ResultsStore(tmp_path / "run", RunHeader(agent=agent, seed=1), resume=False)
    store.add(result, frames)
    store.write()
    return tmp_path / "run"


def test_the_teacher_labels_the_students_scenes_and_a_second_pass_adds_nothing(tmp_path):
    run = _run(tmp_path)
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / 'bank.db'}"), WordLlamaEncoder())
    teacher = AnalyticAgent(Settings())
    s = relabel_run(run, bank, teacher, run_id="r1")
    # the teacher stops for the red light and behind the standing car, where the student went on
    assert (s.cases, s.frames, s.disagreements) == (1, 4, 3)
    assert s.samples == s.added == 3  # the repeated scene with the same teacher decision is stored once
    stored = list(bank.iter_samples(SampleFilter(source=SampleSource.RELABEL)))
    by_time = {round(x.sim_time, 1): x for x in stored}
    assert by_time[1.0].decision in (MetaAction.STOP, MetaAction.DC) and "red" in by_time[1.0].reasoning
    assert by_time[2.0].decision in (MetaAction.STOP, MetaAction.DC) and "car (c," in by_time[2.0].reasoning
    assert by_time[1.5].decision is MetaAction.AC
    assert all(x.run_id == "r1" and x.town == "town" and x.route_ds == 40.0 for x in stored)
    again = relabel_run(run, bank, teacher, run_id="r2")
    assert again.samples == 3 and again.added == 0
    bank.close()


def test_a_folder_without_a_run_or_with_the_teachers_own_run_is_refused(tmp_path):
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / 'bank.db'}"), WordLlamaEncoder())
    teacher = AnalyticAgent(Settings())
    with pytest.raises(RelabelError, match="no results.json"):
        relabel_run(tmp_path / "nothing", bank, teacher, run_id="r")
    with pytest.raises(RelabelError, match="Analytic Process"):
        relabel_run(_run(tmp_path, agent="analytic"), bank, teacher, run_id="r")
    assert bank.count() == 0
    bank.close()


@pytest.mark.parametrize("damage, message", [
    # json.loads reads NaN; in the scene it would reach the bank
    (lambda line: line.replace('"ego":{"speed":6.0', '"ego":{"speed":NaN', 1), "finite"),
    (lambda line: line.replace('"time":', '"tyme":', 1), "time"),
    (lambda line: "{not json\n", "not JSON"),
])
def test_a_damaged_frame_log_is_refused_naming_the_case_and_stores_nothing_of_it(tmp_path, damage, message):
    run = _run(tmp_path)
    log = next((run / "frames").glob("*.jsonl"))
    lines = log.read_text().split("\n")
    lines[2] = damage(lines[2])  # the third frame: the two before it are fine
    log.write_text("\n".join(lines))
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / 'bank.db'}"), WordLlamaEncoder())
    with pytest.raises(RelabelError, match=message) as caught:
        relabel_run(run, bank, AnalyticAgent(Settings()), run_id="r")
    assert "town/00" in str(caught.value)
    assert bank.count() == 0
    bank.close()
