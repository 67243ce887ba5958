"""The diagnosis of the language-model System I: each decision unlike the teacher's is put down to the first
line of its compact reply that differs from the teacher's."""

import pytest
from scenes import describe, obj

from leapad_service.config import Settings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.evaluation.lm_diagnosis import (
    FALLBACK,
    INCONSISTENT,
    KEY_OBJECT,
    NUMBERS,
    RULE,
    Diagnosis,
    DiagnosisError,
    classify,
    coverage,
    diagnose_run,
    number_tokens,
    reply_lines,
    same_line,
    table,
)
from leapad_service.evaluation.results import ResultsStore, RunHeader
from leapad_service.learning.lm.reply import compact_reasoning
from leapad_service.schemas import CaseResult, CaseStatus, Frame, MetaAction

REF = ("Key object: car, ego lane, gap 9.0 m, stopped.\nRule: stop behind the standing leader.\n"
       "Ego: speed 6.0 m/s, target 6.0 m/s.")


def test_reply_lines_reads_the_three_lines_of_the_compact_reply():
    assert reply_lines(REF) == {"key": "car, ego lane, gap 9.0 m, stopped.", "rule": "stop behind the standing leader.",
                                "ego": "speed 6.0 m/s, target 6.0 m/s."}
    assert reply_lines("nothing of the format") == {}


@pytest.mark.parametrize("reply, action, fallback, cause, line", [
    (REF, MetaAction.STOP, False, None, None),  # decided as the teacher
    (REF, MetaAction.AC, True, FALLBACK, None),
    (REF.replace("car, ego lane", "pedestrian, sidewalk"), MetaAction.AC, False, KEY_OBJECT, "key"),
    # a wrong gap is a number, even when the rule after it is wrong too: the first wrong line decides
    (REF.replace("gap 9.0 m", "gap 29.0 m").replace("stop behind", "follow"), MetaAction.AC, False, NUMBERS, "key"),
    (REF.replace("stop behind the standing leader", "cruise at the speed limit 13.9 m/s"), MetaAction.AC, False,
     RULE, "rule"),
    (REF.replace("speed 6.0", "speed 8.0"), MetaAction.AC, False, NUMBERS, "ego"),
    (REF, MetaAction.IDLE, False, INCONSISTENT, None),
    ("## Reasoning\nno lines", MetaAction.AC, False, KEY_OBJECT, "key"),  # a missing line is a wrong one
])
def test_the_first_line_unlike_the_teachers_names_the_cause(reply, action, fallback, cause, line):
    verdict = classify(reply, action, fallback, REF, MetaAction.STOP)
    assert (verdict.cause, verdict.line) == (cause, line)
    # going on where the teacher stops is the unsafe direction
    assert verdict.bolder is (cause not in (None, FALLBACK))


def test_numbers_are_compared_at_the_coarser_precision():
    # a model trained on a format that rounded the gap to the metre wrote it right
    assert same_line("car, gap 15 m", "car, gap 14.8 m") and not same_line("car, gap 15 m", "car, gap 14.4 m")
    assert not same_line("car, gap 15.2 m", "car, gap 14.8 m") and not same_line("car", "pedestrian")
    assert same_line(None, None) and not same_line("car", None)
    assert classify(REF.replace("gap 9.0 m", "gap 9 m"), MetaAction.STOP, False, REF, MetaAction.STOP).cause is None


def test_a_more_careful_decision_is_not_bolder():
    assert not classify(REF, MetaAction.STOP, False, REF, MetaAction.AC).bolder


def _frame(t, scene, action, reasoning, **kw):
    return Frame(time=t, speed=scene.ego.speed, target_speed=scene.ego.target_speed, progress_m=t, action=action,
                 reasoning=reasoning, latency_ms=1.0, scene=scene.text, scene_data=scene, caption=scene.caption,
                 backend="heuristic-lm", model="lm", **kw)


def _run(tmp_path, agent="heuristic-lm"):
    """The LM wrote the teacher's reply but drove on behind a standing car, misread an empty road as one with
    a leader, fell back once and was overruled by the gate once."""
    rules = RuleReasoner(Settings().analytic.rules, Settings().v_max, Settings().scoring.stop_sign_zone_m)
    leader = describe(obj("c", 9.0, lane="e_0", speed=0.0), speed=6.0)
    free = describe(speed=6.0)
    teacher_leader = compact_reasoning(rules.decide(leader).reasoning, leader)
    teacher_free = compact_reasoning(rules.decide(free).reasoning, free)
    frames = [
        _frame(1.0, leader, MetaAction.AC, teacher_leader + "\nMemories: #4 (0.98)."),
        _frame(1.5, free, MetaAction.DC, teacher_free.replace("Key object: none", "Key object: car, ego lane")),
        _frame(2.0, free, MetaAction.AC, "rules", fallback="unparsable heuristic-lm reply: eos"),
        _frame(2.5, leader, MetaAction.STOP, "System II", escalated=True, proposal=MetaAction.AC),
        _frame(3.0, free, MetaAction.AC, teacher_free),
    ]
    result = CaseResult(case=str(tmp_path / "town" / "00.sumocfg"), case_id="town/00", case_hash="h" * 64,
                        agent=agent, seed=1, status=CaseStatus.SCORED, ds=40.0)
    store = ResultsStore(tmp_path / "run", RunHeader(agent=agent, seed=1), resume=False)
    store.add(result, frames)
    store.write()
    return tmp_path / "run", rules


def test_a_run_is_diagnosed_frame_by_frame(tmp_path):
    run, rules = _run(tmp_path)
    d = diagnose_run(run, rules)
    assert (d.frames, d.escalated, d.diagnosed, d.agreed) == (5, 1, 4, 1)
    assert d.causes == {INCONSISTENT: 1, KEY_OBJECT: 1, FALLBACK: 1}
    assert d.bolder[INCONSISTENT] == 1 and d.bolder[KEY_OBJECT] == 0
    assert d.summary()["line_wrong_rate"]["key"] == 0.25
    text = table(d)
    assert "| decision inconsistent with its own reasoning | 1 | 33.3% | 1 |" in text
    assert "of 4 decisions (75.0%)" in text
    held = {(c, t) for c, t, _ in d.situations[:1]}
    cov = coverage(d, held)
    assert cov["disagreed_frames"] == 3 and cov["agreed_frames"] == 1 and cov["agreed_covered"] == 0.0


def test_a_run_of_another_agent_or_no_run_is_refused(tmp_path):
    rules = RuleReasoner(Settings().analytic.rules, Settings().v_max, Settings().scoring.stop_sign_zone_m)
    with pytest.raises(DiagnosisError, match="no results.json"):
        diagnose_run(tmp_path / "nothing", rules)
    run, _ = _run(tmp_path, agent="heuristic")
    with pytest.raises(DiagnosisError, match="heuristic-lm"):
        diagnose_run(run, rules)


@pytest.mark.parametrize("damage, message", [
    (lambda line: line.replace('"time":', '"tyme":', 1), "frame 2"),
    # json.loads reads NaN; a scene holding it would reach the teacher's arithmetic
    (lambda line: line.replace('"ego":{"speed":6.0', '"ego":{"speed":NaN', 1), "frame 2.*finite"),
])
def test_a_damaged_frame_is_named(tmp_path, damage, message):
    run, rules = _run(tmp_path)
    log = next((run / "frames").glob("*.jsonl"))
    lines = log.read_text().split("\n")
    lines[1] = damage(lines[1])
    log.write_text("\n".join(lines))
    with pytest.raises(DiagnosisError, match=message):
        diagnose_run(run, rules, Diagnosis())


def test_number_tokens_counts_how_a_tokenizer_splits_numbers():
    digits = number_tokens(["speed 6.0 m/s, gap 12 m"], lambda s: list(s))  # one token per character
    assert digits == {"numbers": 2, "one_token": 0.0, "tokens_per_number": 2.5}
    whole = number_tokens(["speed 6.0 m/s"], lambda s: s.split())
    assert whole["one_token"] == 1.0
