"""scripts/escalation_breakdown.py: a gated run's escalated frames counted by the checks that failed and by
System II's answer against System I's proposal."""

import importlib.util
import json

from repo_paths import ROOT

spec = importlib.util.spec_from_file_location("escalation_breakdown", ROOT / "scripts/escalation_breakdown.py")
breakdown = importlib.util.module_from_spec(spec)
spec.loader.exec_module(breakdown)


def frame(action, escalation=None, proposal=None):
    return {"action": action, "escalated": escalation is not None, "escalation": escalation, "proposal": proposal}


def test_escalations_are_counted_by_check_and_by_answer(tmp_path):
    (tmp_path / "run" / "frames").mkdir(parents=True)
    frames = [frame("AC"), frame("IDLE"), frame("AC"),
              frame("STOP", "red light B 6.0 m ahead, inside the 9.0 m needed to stop from 6.0 m/s", "AC"),
              frame("IDLE", "System I's confidence that nothing more cautious than AC is called for, 0.41, is "
                            "under 0.6", "AC"),
              frame("AC", "System I's confidence 0.40 is under 0.6; car c1 ahead in my path, gap 3.0 m at 0.0 m/s: "
                          "inside my stopping distance from 6.0 m/s", "AC")]
    frames.append(frame("DC", "car c2 has the right of way where our paths meet 15.0 m ahead and gets there 0.0 s "
                              "from me at 8.0 m/s, inside the 1.5 m margin", "IDLE"))
    (tmp_path / "run" / "frames" / "case.jsonl").write_text("\n".join(json.dumps(f) for f in frames) + "\n")
    lines = breakdown.breakdown([tmp_path / "run"])
    assert lines[0] == "1 runs, 7 decisions, 4 escalated (57.1%)."
    assert "| red light | 1 | 14.3% |" in lines and "| confidence | 1 | 14.3% |" in lines
    assert "| confidence + leader | 1 | 14.3% |" in lines and "| junction right of way | 1 | 14.3% |" in lines
    assert "| more cautious | 3 | 42.9% |" in lines and "| the same | 1 | 14.3% |" in lines
    assert "| less cautious | 0 | 0.0% |" in lines


def test_every_sentence_of_the_gate_has_its_kind():
    sentences = {
        "I have waited 20 s with no red light, stop sign or standing queue ahead to explain it": "unexplained wait",
        "yellow light tl 30.0 m ahead, where a comfortable stop is still possible from 6.0 m/s: IDLE would not stop":
            "yellow light",
        "pedestrian p2 about to cross my path where they have the right of way, 9.0 m ahead, inside the 12.0 m "
        "needed to stop from 6.0 m/s": "pedestrian",
        "red light B 6.0 m ahead, inside the 9.0 m needed to stop from 6.0 m/s": "red light",
    }
    assert {s: breakdown.kind_of(s) for s in sentences} == sentences
